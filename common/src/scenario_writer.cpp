#include "mrp/scenario_writer.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

namespace mrp {

namespace {

/// A YAML double-quoted scalar: JSON's escapes are valid there.
std::string quoted(const std::string& text) {
  return nlohmann::json(text).dump();
}

std::string cell(Point p) {
  std::string out = "[";  // appended: GCC 12 at -O3 warns falsely on "[" + std::string
  out += std::to_string(p.x);
  out += ", ";
  out += std::to_string(p.y);
  return out + "]";
}

std::string ids(const std::vector<RobotId>& robots) {
  std::string out = "[";
  for (std::size_t i = 0; i < robots.size(); ++i)
    out += (i ? ", " : "") + std::to_string(robots[i]);
  return out + "]";
}

void writeTasks(std::ostream& out, const std::vector<TaskSpec>& tasks) {
  out << "tasks:\n";
  for (const TaskSpec& t : tasks) {
    out << "  - {id: " << t.id;
    if (t.pickup)
      out << ", pickup: " << cell(*t.pickup) << ", delivery: " << cell(t.goal);
    else
      out << ", goal: " << cell(t.goal);
    if (t.release_tick > 0) out << ", release_tick: " << t.release_tick;
    out << "}\n";
  }
}

void writeFaults(std::ostream& out, const FaultSpec& f) {
  out << "faults:\n";
  if (!f.kills.empty()) out << "  kill:\n";
  for (const KillFault& k : f.kills)
    out << "    - {robot: " << k.robot << ", tick: " << k.tick << "}\n";
  if (!f.random_kills.empty()) out << "  kill_random:\n";
  for (const RandomKillFault& k : f.random_kills)
    out << "    - {count: " << k.count << ", from_tick: " << k.from_tick
        << ", to_tick: " << k.to_tick << "}\n";
  if (!f.losses.empty()) out << "  loss:\n";
  for (const LossFault& l : f.losses) {
    // Shortest text that reads back as the same double.
    out << "    - {probability: " << nlohmann::json(l.probability).dump();
    if (!l.robots.empty()) out << ", robots: " << ids(l.robots);
    out << "}\n";
  }
  if (!f.partitions.empty()) out << "  partition:\n";
  for (const PartitionFault& p : f.partitions) {
    out << "    - {groups: [";
    for (std::size_t g = 0; g < p.groups.size(); ++g)
      out << (g ? ", " : "") << ids(p.groups[g]);
    out << "], from_tick: " << p.from_tick << ", to_tick: " << p.to_tick << "}\n";
  }
}

}  // namespace

std::string scenarioYaml(const Scenario& s, const std::string& map_file) {
  std::ostringstream out;
  out << "name: " << quoted(s.name) << "\n";
  if (!map_file.empty()) {
    out << "map:\n  file: " << quoted(map_file) << "\n";
  } else {
    out << "map:\n  rows:\n";
    for (const std::string& row : s.grid.toRows())
      out << "    - " << quoted(row) << "\n";
  }
  out << "robots:\n";
  for (const RobotSpec& r : s.robots) {
    out << "  - {id: " << r.id << ", start: " << cell(r.start) << ", goal: " << cell(r.goal);
    if (r.launch_tick > 0) out << ", launch_tick: " << r.launch_tick;
    out << "}\n";
  }
  out << "step_ms: " << s.step_ms << "\nseed: " << s.seed << "\n";
  if (s.max_ticks > 0) out << "max_ticks: " << s.max_ticks << "\n";
  if (s.planner.order != PlannerSpec{}.order || s.planner.avoid_lower_priority_starts)
    out << "planner:\n  order: " << toString(s.planner.order)
        << "\n  rpp: " << (s.planner.avoid_lower_priority_starts ? "true" : "false") << "\n";
  if (!s.tasks.empty()) writeTasks(out, s.tasks);
  if (!s.faults.empty()) writeFaults(out, s.faults);
  if (s.coordinator.enabled || s.coordinator.collect_ms != CoordinatorSpec{}.collect_ms ||
      s.coordinator.deadline_ms != CoordinatorSpec{}.deadline_ms)
    out << "coordinator:\n  enabled: " << (s.coordinator.enabled ? "true" : "false")
        << "\n  collect_ms: " << s.coordinator.collect_ms
        << "\n  deadline_ms: " << s.coordinator.deadline_ms << "\n";
  return out.str();
}

namespace {

template <class T>
std::string differs(const std::string& what, const T& a, const T& b) {
  std::ostringstream out;
  out << what << ": " << a << " vs " << b;
  return out.str();
}

std::string robotDifference(const RobotSpec& a, const RobotSpec& b, const std::string& at) {
  if (a.id != b.id) return differs(at + ".id", a.id, b.id);
  if (a.start != b.start) return differs(at + ".start", cell(a.start), cell(b.start));
  if (a.goal != b.goal) return differs(at + ".goal", cell(a.goal), cell(b.goal));
  if (a.launch_tick != b.launch_tick)
    return differs(at + ".launch_tick", a.launch_tick, b.launch_tick);
  return "";
}

std::string taskDifference(const TaskSpec& a, const TaskSpec& b, const std::string& at) {
  if (a.id != b.id) return differs(at + ".id", a.id, b.id);
  if (a.pickup != b.pickup)
    return differs(at + ".pickup", a.pickup ? cell(*a.pickup) : "none",
                   b.pickup ? cell(*b.pickup) : "none");
  if (a.goal != b.goal) return differs(at + ".goal", cell(a.goal), cell(b.goal));
  if (a.release_tick != b.release_tick)
    return differs(at + ".release_tick", a.release_tick, b.release_tick);
  return "";
}

}  // namespace

std::string firstDifference(const Scenario& a, const Scenario& b) {
  if (a.name != b.name) return differs("name", a.name, b.name);
  if (a.grid.toRows() != b.grid.toRows()) return "map: the grids differ";
  if (a.robots.size() != b.robots.size())
    return differs("robots", a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i)
    if (auto d = robotDifference(a.robots[i], b.robots[i], "robots[" + std::to_string(i) + "]");
        !d.empty())
      return d;
  if (a.step_ms != b.step_ms) return differs("step_ms", a.step_ms, b.step_ms);
  if (a.seed != b.seed) return differs("seed", a.seed, b.seed);
  if (a.max_ticks != b.max_ticks) return differs("max_ticks", a.max_ticks, b.max_ticks);
  if (a.planner.order != b.planner.order ||
      a.planner.avoid_lower_priority_starts != b.planner.avoid_lower_priority_starts)
    return "planner differs";
  if (a.tasks.size() != b.tasks.size()) return differs("tasks", a.tasks.size(), b.tasks.size());
  for (std::size_t i = 0; i < a.tasks.size(); ++i)
    if (auto d = taskDifference(a.tasks[i], b.tasks[i], "tasks[" + std::to_string(i) + "]");
        !d.empty())
      return d;
  if (scenarioYaml(a) != scenarioYaml(b)) return "faults or coordinator differ";
  return "";
}

}  // namespace mrp
