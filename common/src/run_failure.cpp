#include "mrp/run_failure.hpp"

#include <algorithm>

namespace mrp {

namespace {

// Enough to act on; the report holds every robot and task.
constexpr std::size_t kRobotsNamed = 4;
constexpr std::size_t kTasksNamed = 10;

std::string cellText(const Grid& grid, Cell c) {
  return toString(grid.pointOf(c));
}

/// "waited 54 ticks (occupied 54, planned there before us 3)": the two largest reasons.
std::string waitText(const RobotWaits& w) {
  std::vector<std::pair<int, std::string>> reasons;
  int total = 0;
  for (const auto& [reason, ticks] : w.ticks_by_reason) {
    reasons.emplace_back(ticks, reason);
    total += ticks;
  }
  std::sort(reasons.begin(), reasons.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string out;
  if (!w.waiting_for.empty()) out += ", waits for " + w.waiting_for;
  if (total > 0) {
    out += ", waited " + std::to_string(total) + " ticks (";
    for (std::size_t i = 0; i < reasons.size() && i < 2; ++i)
      out += (i ? ", " : "") + reasons[i].second + " " + std::to_string(reasons[i].first);
    out += ")";
  }
  if (w.plan_failures > 0) out += ", " + std::to_string(w.plan_failures) + " planning failures";
  return out;
}

std::string robotsNotArrived(const Scenario& s, const RunEvidence& e, const RunVerdict& v) {
  std::vector<std::string> lines;
  std::size_t count = 0;
  for (std::size_t i = 0; i < v.robots.size(); ++i) {
    const RobotId id = v.robots[i].id;
    // A team robot ends beside its slot, not on a goal: its team's figures judge it.
    if (v.robots[i].outcome != RobotOutcome::NotArrived || s.teamOf(id) != nullptr) continue;
    if (++count > kRobotsNamed) continue;
    const Path& path = e.executed[i];
    const Cell at = path.empty() ? kNoCell : path.back();
    std::string line = "robot " + std::to_string(id) + " did not arrive: ";
    line += at == kNoCell
                ? "never entered the map at " + cellText(s.grid, s.grid.cellOf(s.robots[i].start))
                : "at " + cellText(s.grid, at);
    line += ", goal " + cellText(s.grid, s.grid.cellOf(s.robots[i].goal));
    if (const auto w = e.waits.find(id); w != e.waits.end()) line += waitText(w->second);
    lines.push_back(std::move(line));
  }
  if (count > kRobotsNamed)
    lines.push_back("and " + std::to_string(count - kRobotsNamed) + " more robots did not arrive");
  std::string out;
  for (const std::string& l : lines)
    out += (out.empty() ? "" : "; ") + l;
  return out;
}

std::string taskList(const std::string& what, const std::vector<std::uint32_t>& ids) {
  if (ids.empty()) return "";
  std::string out = what + ": ";
  for (std::size_t i = 0; i < ids.size() && i < kTasksNamed; ++i)
    out += (i ? ", " : "") + std::to_string(ids[i]);
  if (ids.size() > kTasksNamed) out += " and " + std::to_string(ids.size() - kTasksNamed) + " more";
  return out;
}

}  // namespace

RobotWaits robotWaits(const nlohmann::json& summary) {
  RobotWaits w;
  if (!summary.is_object()) return w;
  // Named: items() of a temporary would outlive it.
  const nlohmann::json reasons = summary.value("waiting_by_reason", nlohmann::json::object());
  for (const auto& [reason, ticks] : reasons.items())
    if (ticks.is_number_integer()) w.ticks_by_reason[reason] = ticks.get<int>();
  if (const auto f = summary.find("plan_failures"); f != summary.end() && f->is_number_integer())
    w.plan_failures = f->get<int>();
  // The agent's last wait: {"robot", "cell", "reason", "ticks"} (null when it waits for nothing).
  if (const auto f = summary.find("waiting_for"); f != summary.end() && f->is_object()) {
    const std::string reason = f->value("reason", std::string("?"));
    // The reasons that name the robot in the way (mrp::waitsOnARobot, as toString spells them).
    const bool names_robot = reason == "occupied" || reason == "planned there before us" ||
                             reason == "where a dead robot may be";
    w.waiting_for = names_robot
                        ? "robot " + std::to_string(f->value("robot", 0)) + " (" + reason + ")"
                        : "'" + reason + "'";
    if (reason == "new plan not yet acknowledged" && f->value("robot", 0) != 0)
      w.waiting_for += " by robot " + std::to_string(f->value("robot", 0));
    w.waiting_for += " for " + std::to_string(f->value("ticks", 0)) + " ticks";
  }
  return w;
}

std::string describeFailure(const Scenario& s, const RunEvidence& e, const RunVerdict& v) {
  std::vector<std::uint32_t> lost;
  std::vector<std::uint32_t> doubled;
  for (const TaskSpec& t : s.tasks) {
    const auto it = e.task_completions.find(t.id);
    const int times = it == e.task_completions.end() ? 0 : it->second;
    const bool impossible =
        std::count(v.tasks_impossible.begin(), v.tasks_impossible.end(), t.id) > 0;
    if (times == 0 && !impossible) lost.push_back(t.id);
    if (times > 1) doubled.push_back(t.id);
  }
  std::vector<std::string> parts{e.failure, robotsNotArrived(s, e, v), taskList("tasks lost", lost),
                                 taskList("tasks done twice", doubled)};
  if (!v.conflicts.empty())
    parts.push_back(std::to_string(v.conflicts.size()) +
                    " collisions, the first: " + describe(v.conflicts.front(), s.instance()));
  std::string out;
  for (const std::string& p : parts)
    if (!p.empty()) out += (out.empty() ? "" : "; ") + p;
  return out;
}

}  // namespace mrp
