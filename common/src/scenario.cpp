// Loader of the YAML scenario format (docs/scenario-format.md). Strict on purpose: a typo in a key
// or a robot placed on a wall must stop the run with a message naming the file, the line and the
// key, rather than start N processes that then fail in confusing ways.
#include "mrp/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>

#include "mrp/input_error.hpp"
#include "mrp/movingai.hpp"
#include "scenario_reader.hpp"
#include "scenario_teams.hpp"

namespace mrp {
namespace {

using namespace scenario_yaml;  // the reader's vocabulary (scenario_reader.hpp)

std::filesystem::path resolve(const std::filesystem::path& origin, const std::string& relative) {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return p.lexically_normal();
  return (origin.parent_path() / p).lexically_normal();
}

// Connected components of the free cells (4-connected, so reachability is symmetric). One pass
// labels the whole map, which is cheaper than a BFS per robot for scen imports of hundreds of
// robots on large maps; a blocked cell gets -1.
std::vector<int> components(const Grid& grid) {
  std::vector<int> label(static_cast<std::size_t>(grid.size()), -1);
  std::vector<Cell> queue;
  int next = 0;
  for (Cell c = 0; c < grid.size(); ++c) {
    if (!grid.passable(c) || label[static_cast<std::size_t>(c)] >= 0) continue;
    label[static_cast<std::size_t>(c)] = next;
    queue.assign(1, c);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      for (Cell v : grid.neighbours(queue[head])) {
        if (label[static_cast<std::size_t>(v)] < 0) {
          label[static_cast<std::size_t>(v)] = next;
          queue.push_back(v);
        }
      }
    }
    ++next;
  }
  return label;
}

Grid readMap(const Reader& r, const Value& map_value, const std::filesystem::path& origin,
             std::string& source) {
  const auto entries = r.fields(map_value, {"file", "rows"});
  const Value* file = find(entries, "file");
  const Value* rows = find(entries, "rows");
  if ((file == nullptr) == (rows == nullptr)) {
    r.fail(map_value, "give exactly one of 'file' (a MovingAI .map) or 'rows' (an inline map)");
  }
  if (file != nullptr) {
    const std::string name = r.string(*file);
    const std::filesystem::path path = resolve(origin, name);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      r.fail(*file, "map file '" + name + "' not found (looked for " + path.string() + ")");
    }
    source = path.string();
    return loadMovingAiMap(path);
  }
  const auto items = r.list(*rows);
  if (items.empty()) r.fail(*rows, "the map needs at least one row");
  std::vector<std::string> lines;
  for (const Value& item : items) {
    lines.push_back(r.string(item));
    if (lines.back().size() != lines.front().size()) {
      r.fail(item, "row has " + std::to_string(lines.back().size()) +
                       " characters, the first row has " + std::to_string(lines.front().size()));
    }
  }
  if (lines.front().empty()) r.fail(items.front(), "rows must not be empty");
  const auto width = static_cast<long long>(lines.front().size());
  const auto height = static_cast<long long>(lines.size());
  if (width * height > kMaxCells) r.fail(*rows, "the map is too large");
  std::vector<std::uint8_t> passable;
  passable.reserve(static_cast<std::size_t>(width * height));
  for (const std::string& line : lines) {
    for (char ch : line)
      passable.push_back(Grid::isPassableChar(ch) ? 1 : 0);
  }
  source = "inline";
  return Grid(static_cast<int>(width), static_cast<int>(height), std::move(passable));
}

// Where each robot's fields were written, as message prefixes "FILE:LINE: key", so the checks
// that span robots point at YAML lines or at .scen lines alike.
struct RobotOrigin {
  std::string start;
  std::string goal;
  bool goal_given = true;
};

/// `goal_optional` (tasks or exploration): a robot may leave out its goal; it then parks at its
/// start after its tasks, or goes back to it after exploring.
void readRobots(const Reader& r, const Value& robots_value, const Grid& grid, bool goal_optional,
                std::vector<RobotSpec>& robots, std::vector<RobotOrigin>& origins) {
  const auto items = r.list(robots_value);
  if (items.empty()) r.fail(robots_value, "the scenario needs at least one robot");
  std::map<RobotId, int> first_line;
  for (const Value& item : items) {
    const auto entries = r.fields(item, {"id", "start", "goal", "launch_tick"});
    const Value& id_value = r.required(entries, item, "id");
    const Value& start_value = r.required(entries, item, "start");
    const Value* goal_value =
        goal_optional ? find(entries, "goal") : &r.required(entries, item, "goal");
    RobotSpec robot;
    robot.id = static_cast<RobotId>(r.integer(id_value, 0, kRobotIdMax));
    if (const auto it = first_line.find(robot.id); it != first_line.end()) {
      r.fail(id_value, "duplicate robot id " + std::to_string(robot.id) + " (first at line " +
                           std::to_string(it->second) + ")");
    }
    first_line[robot.id] = id_value.line;
    robot.start = r.freeCell(start_value, grid);
    robot.goal = goal_value != nullptr ? r.freeCell(*goal_value, grid) : robot.start;
    if (const Value* v = find(entries, "launch_tick")) {
      robot.launch_tick = static_cast<int>(r.integer(*v, 0, kIntMax));
    }
    robots.push_back(robot);
    const std::string start_origin = r.where(start_value.line) + start_value.path;
    origins.push_back({start_origin,
                       goal_value != nullptr ? r.where(goal_value->line) + goal_value->path
                                             : start_origin + " (no goal: it parks at its start)",
                       goal_value != nullptr});
  }
}

void readScen(const Reader& r, const Value& scen_value, const std::filesystem::path& origin,
              const Grid& grid, std::vector<RobotSpec>& robots, std::vector<RobotOrigin>& origins) {
  const auto entries = r.fields(scen_value, {"file", "agents"});
  const Value& file = r.required(entries, scen_value, "file");
  const Value& agents = r.required(entries, scen_value, "agents");
  const std::string name = r.string(file);
  const auto count = static_cast<std::size_t>(r.integer(agents, 1, kMaxScenAgents));
  const std::filesystem::path path = resolve(origin, name);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    r.fail(file, "scen file '" + name + "' not found (looked for " + path.string() + ")");
  }
  std::vector<ScenEntry> scen;
  try {
    scen = loadMovingAiScen(path, count, grid);
  } catch (const ScenTooShortError& e) {
    // Too few agents is a problem of the YAML's K as much as of the file: name both.
    r.fail(agents, std::string(e.what()));
  }
  for (std::size_t i = 0; i < scen.size(); ++i) {
    const std::string prefix =
        path.string() + ":" + std::to_string(scen[i].line) + ": agent " + std::to_string(i);
    robots.push_back({static_cast<RobotId>(i), scen[i].start, scen[i].goal});
    origins.push_back({prefix + " start", prefix + " goal"});
  }
}

// Checks that need all robots at once: distinct starts and goals, goals reachable.
void checkRobots(const std::vector<RobotSpec>& robots, const std::vector<RobotOrigin>& origins,
                 const Grid& grid, const std::vector<int>& component) {
  std::map<Point, std::size_t> starts;
  std::map<Point, std::size_t> goals;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotSpec& robot = robots[i];
    const std::string id = "robot " + std::to_string(robot.id);
    if (const auto [it, fresh] = starts.emplace(robot.start, i); !fresh) {
      throw InputError(origins[i].start + ": " + id + " has the same start " +
                       cellText(robot.start) + " as robot " +
                       std::to_string(robots[it->second].id));
    }
    if (const auto [it, fresh] = goals.emplace(robot.goal, i); !fresh) {
      throw InputError(origins[i].goal + ": " + id + " has the same goal " + cellText(robot.goal) +
                       " as robot " + std::to_string(robots[it->second].id));
    }
    const auto start_cell = static_cast<std::size_t>(grid.cellOf(robot.start));
    const auto goal_cell = static_cast<std::size_t>(grid.cellOf(robot.goal));
    if (component[start_cell] != component[goal_cell]) {
      throw InputError(origins[i].goal + ": " + id + "'s goal " + cellText(robot.goal) +
                       " is not reachable from its start " + cellText(robot.start));
    }
  }
}

std::vector<TaskSpec> readTasks(const Reader& r, const Value& tasks_value, const Grid& grid,
                                const std::vector<int>& component,
                                const std::set<int>& start_components) {
  std::vector<TaskSpec> tasks;
  std::map<std::uint32_t, int> first_line;
  // A task nobody can reach would stay undone forever and break the "every task done once" check.
  auto reachable = [&](const Value& v, Point p) {
    if (start_components.count(component[static_cast<std::size_t>(grid.cellOf(p))]) == 0) {
      r.fail(v, cellText(p) + " is not reachable from any robot's start");
    }
  };
  for (const Value& item : r.list(tasks_value)) {
    const auto entries = r.fields(item, {"id", "goal", "pickup", "delivery", "release_tick"});
    const Value& id_value = r.required(entries, item, "id");
    TaskSpec task;
    task.id = static_cast<std::uint32_t>(r.integer(id_value, 0, kRobotIdMax));
    if (const auto it = first_line.find(task.id); it != first_line.end()) {
      r.fail(id_value, "duplicate task id " + std::to_string(task.id) + " (first at line " +
                           std::to_string(it->second) + ")");
    }
    first_line[task.id] = id_value.line;
    const Value* goal = find(entries, "goal");
    const Value* pickup = find(entries, "pickup");
    const Value* delivery = find(entries, "delivery");
    if (goal != nullptr) {
      if (pickup != nullptr || delivery != nullptr) {
        r.fail(item, "give either 'goal' or 'pickup' and 'delivery', not both");
      }
      task.goal = r.freeCell(*goal, grid);
      reachable(*goal, task.goal);
    } else {
      if (pickup == nullptr || delivery == nullptr) {
        r.fail(item, "a task needs 'goal', or both 'pickup' and 'delivery'");
      }
      task.pickup = r.freeCell(*pickup, grid);
      task.goal = r.freeCell(*delivery, grid);
      reachable(*pickup, *task.pickup);
      if (component[static_cast<std::size_t>(grid.cellOf(*task.pickup))] !=
          component[static_cast<std::size_t>(grid.cellOf(task.goal))]) {
        r.fail(*delivery,
               cellText(task.goal) + " is not reachable from the pickup " + cellText(*task.pickup));
      }
    }
    if (const Value* v = find(entries, "release_tick")) {
      task.release_tick = static_cast<int>(r.integer(*v, 0, kIntMax));
    }
    tasks.push_back(task);
  }
  return tasks;
}

FaultSpec readFaults(const Reader& r, const Value& faults_value,
                     const std::vector<RobotSpec>& robots) {
  FaultSpec faults;
  if (faults_value.node.IsNull()) return faults;
  std::set<RobotId> known;
  for (const RobotSpec& robot : robots)
    known.insert(robot.id);
  auto robotId = [&](const Value& v) {
    const auto id = static_cast<RobotId>(r.integer(v, 0, kRobotIdMax));
    if (known.count(id) == 0)
      r.fail(v, "no robot with id " + std::to_string(id) + " in the scenario");
    return id;
  };
  auto tick = [&](const Value& v) { return static_cast<int>(r.integer(v, 0, kIntMax)); };
  auto tickRange = [&](const std::map<std::string, Value>& entries, const Value& item, int& from,
                       int& to) {
    from = tick(r.required(entries, item, "from_tick"));
    const Value& to_value = r.required(entries, item, "to_tick");
    to = tick(to_value);
    if (from > to) {
      r.fail(to_value,
             "to_tick " + std::to_string(to) + " is before from_tick " + std::to_string(from));
    }
  };

  const auto entries = r.fields(faults_value, {"kill", "kill_random", "loss", "partition"});
  if (const Value* kill = find(entries, "kill")) {
    std::set<RobotId> killed;
    for (const Value& item : r.list(*kill)) {
      const auto e = r.fields(item, {"robot", "tick"});
      const Value& robot_value = r.required(e, item, "robot");
      KillFault fault;
      fault.robot = robotId(robot_value);
      fault.tick = tick(r.required(e, item, "tick"));
      if (!killed.insert(fault.robot).second) {
        r.fail(robot_value, "robot " + std::to_string(fault.robot) + " is killed twice");
      }
      faults.kills.push_back(fault);
    }
  }
  if (const Value* kill_random = find(entries, "kill_random")) {
    long long total = 0;
    for (const Value& item : r.list(*kill_random)) {
      const auto e = r.fields(item, {"count", "from_tick", "to_tick"});
      const Value& count_value = r.required(e, item, "count");
      RandomKillFault fault;
      fault.count = static_cast<int>(r.integer(count_value, 1, kIntMax));
      total += fault.count;
      // The draws are of distinct robots, so all entries together cannot ask for more than N.
      if (total > static_cast<long long>(robots.size())) {
        r.fail(count_value, "kills " + std::to_string(total) +
                                " robots in total but the scenario has " +
                                std::to_string(robots.size()));
      }
      tickRange(e, item, fault.from_tick, fault.to_tick);
      faults.random_kills.push_back(fault);
    }
  }
  if (const Value* loss = find(entries, "loss")) {
    for (const Value& item : r.list(*loss)) {
      const auto e = r.fields(item, {"probability", "robots"});
      const Value& p_value = r.required(e, item, "probability");
      LossFault fault;
      fault.probability = r.number(p_value);
      if (!(fault.probability >= 0.0 && fault.probability <= 1.0)) {
        r.fail(p_value, "probability must be in [0, 1], found " + p_value.node.Scalar());
      }
      if (const Value* list = find(e, "robots")) {
        std::set<RobotId> seen;
        for (const Value& id_value : r.list(*list)) {
          const RobotId id = robotId(id_value);
          if (!seen.insert(id).second)
            r.fail(id_value, "robot " + std::to_string(id) + " listed twice");
          fault.robots.push_back(id);
        }
      }
      faults.losses.push_back(fault);
    }
  }
  if (const Value* partition = find(entries, "partition")) {
    for (const Value& item : r.list(*partition)) {
      const auto e = r.fields(item, {"groups", "from_tick", "to_tick"});
      const Value& groups_value = r.required(e, item, "groups");
      PartitionFault fault;
      std::map<RobotId, std::size_t> group_of;
      const auto groups = r.list(groups_value);
      if (groups.size() < 2) r.fail(groups_value, "a partition needs at least two groups");
      for (std::size_t g = 0; g < groups.size(); ++g) {
        const auto members = r.list(groups[g]);
        if (members.empty()) r.fail(groups[g], "a group needs at least one robot");
        std::vector<RobotId> group;
        for (const Value& id_value : members) {
          const RobotId id = robotId(id_value);
          if (const auto [it, fresh] = group_of.emplace(id, g); !fresh) {
            r.fail(id_value, "robot " + std::to_string(id) + " is in group " +
                                 std::to_string(it->second) + " and in group " + std::to_string(g));
          }
          group.push_back(id);
        }
        fault.groups.push_back(std::move(group));
      }
      tickRange(e, item, fault.from_tick, fault.to_tick);
      faults.partitions.push_back(std::move(fault));
    }
  }
  return faults;
}

ExploreSpec readExplore(const Reader& r, const Value& v) {
  ExploreSpec spec;
  spec.enabled = true;
  if (v.node.IsNull()) return spec;
  const auto entries = r.fields(v, {"sensor_range", "coordination"});
  if (const Value* e = find(entries, "sensor_range")) {
    spec.sensor_range = static_cast<int>(r.integer(*e, 1, 64));
  }
  if (const Value* e = find(entries, "coordination")) {
    const std::string c = r.string(*e);
    if (c != "dgm" && c != "uncoordinated")
      r.fail(*e, "coordination must be 'dgm' or 'uncoordinated', not '" + c + "'");
    spec.distributed = c == "dgm";
  }
  return spec;
}

/// The `network` section (docs/networking.md); addresses are checked here, the choices fit
/// together once the command line is known (mrp::resolveNetwork).
NetworkSpec readNetwork(const Reader& r, const Value& v, const std::filesystem::path& origin) {
  NetworkSpec spec;
  if (v.node.IsNull()) return spec;
  const auto entries = r.fields(
      v, {"discovery", "interfaces", "peers", "servers", "profile", "hosts", "fleet_name"});
  const auto guarded = [&](const Value& e, const auto& read) {
    try {
      return read();
    } catch (const InputError& ex) {
      r.fail(e, ex.what());
    }
  };
  if (const Value* e = find(entries, "discovery")) {
    const std::string name = r.string(*e);
    spec.discovery = guarded(*e, [&] { return parseDiscovery(name, ""); });
  }
  if (const Value* e = find(entries, "fleet_name")) {
    const std::string name = r.string(*e);
    guarded(*e, [&] { checkFleetName(name, ""); });
    spec.fleet_name = name;
  }
  if (const Value* e = find(entries, "hosts")) {
    const std::string name = r.string(*e);
    spec.hosts = guarded(*e, [&] { return parseHosts(name, ""); });
  }
  const auto addresses = [&](const char* key, std::vector<std::string>& out, bool server) {
    const Value* e = find(entries, key);
    if (e == nullptr) return;
    for (const Value& item : r.list(*e)) {
      const std::string text = r.string(item);
      out.push_back(guarded(item, [&] {
        if (server) return serverAddress(text, "");
        checkIPv4(text, "");
        return text;
      }));
    }
  };
  addresses("interfaces", spec.interfaces, false);
  addresses("peers", spec.peers, false);
  addresses("servers", spec.servers, true);
  if (const Value* e = find(entries, "profile")) {
    spec.profile = origin.parent_path() / r.string(*e);
    if (!std::filesystem::is_regular_file(spec.profile))
      r.fail(*e, "no such Fast DDS XML profile: " + spec.profile.string());
    spec.profile = std::filesystem::absolute(spec.profile).lexically_normal();
  }
  return spec;
}

CoordinatorSpec readCoordinator(const Reader& r, const Value& v) {
  CoordinatorSpec spec;
  if (v.node.IsNull()) return spec;
  const auto entries = r.fields(v, {"enabled", "collect_ms", "deadline_ms"});
  if (const Value* e = find(entries, "enabled")) spec.enabled = r.boolean(*e);
  if (const Value* e = find(entries, "collect_ms")) {
    spec.collect_ms = static_cast<int>(r.integer(*e, 1, kIntMax));
  }
  if (const Value* e = find(entries, "deadline_ms")) {
    spec.deadline_ms = static_cast<int>(r.integer(*e, 1, kIntMax));
  }
  return spec;
}

PlannerSpec readPlanner(const Reader& r, const Value& v) {
  PlannerSpec spec;
  if (v.node.IsNull()) return spec;
  const auto entries = r.fields(v, {"order", "rpp"});
  if (const Value* e = find(entries, "order")) {
    try {
      spec.order = parsePriorityOrder(r.string(*e));
    } catch (const std::invalid_argument& ex) {
      r.fail(*e, ex.what());
    }
  }
  if (const Value* e = find(entries, "rpp")) spec.avoid_lower_priority_starts = r.boolean(*e);
  return spec;
}

Scenario parse(const Reader& r, const std::string& yaml_text, const std::filesystem::path& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    r.fail(e.mark.is_null() ? 0 : e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) r.fail(0, "the scenario is empty");
  const Value top{root, lineOf(root), ""};
  if (!root.IsMap()) r.fail(top.line, "expected a mapping of scenario keys at the top level");
  const auto entries =
      r.fields(top, {"name", "map", "robots", "scen", "step_ms", "seed", "max_ticks", "planner",
                     "tasks", "faults", "coordinator", "explore", "teams", "network"});

  Scenario s;
  s.file = origin;
  s.name = origin.stem().string();
  if (const Value* v = find(entries, "name")) s.name = r.string(*v);

  const Value* map = find(entries, "map");
  if (map == nullptr) r.fail(0, "missing key 'map'");
  s.grid = readMap(r, *map, origin, s.map_source);

  const Value* robots = find(entries, "robots");
  const Value* scen = find(entries, "scen");
  if (robots != nullptr && scen != nullptr) {
    r.fail(scen->line,
           "give either 'robots' (line " + std::to_string(robots->line) + ") or 'scen', not both");
  }
  if (robots == nullptr && scen == nullptr) r.fail(0, "missing key 'robots' (or 'scen')");
  std::vector<RobotOrigin> robot_origins;
  if (robots != nullptr) {
    const bool goal_optional = find(entries, "tasks") != nullptr ||
                               find(entries, "explore") != nullptr ||
                               find(entries, "teams") != nullptr;
    readRobots(r, *robots, s.grid, goal_optional, s.robots, robot_origins);
  } else {
    readScen(r, *scen, origin, s.grid, s.robots, robot_origins);
  }
  if (const Value* v = find(entries, "teams")) {
    if (find(entries, "coordinator") != nullptr) r.fail(*v, "teams do not mix with 'coordinator'");
    std::vector<bool> has_goal;
    for (const RobotOrigin& o : robot_origins)
      has_goal.push_back(o.goal_given);
    // With tasks or exploration, a planning robot may park where it starts, as without teams.
    s.teams = readTeams(r, *v, s.grid, s.robots, has_goal,
                        find(entries, "tasks") != nullptr || find(entries, "explore") != nullptr);
    for (std::size_t i = 0; i < s.robots.size(); ++i) {
      if (!has_goal[i] && s.teamOf(s.robots[i].id) != nullptr)
        robot_origins[i].goal =
            robot_origins[i].start + " (no goal: its slot at its leader's goal)";
    }
  }
  const std::vector<int> component = components(s.grid);
  checkRobots(s.robots, robot_origins, s.grid, component);

  if (const Value* v = find(entries, "step_ms"))
    s.step_ms = static_cast<int>(r.integer(*v, 1, kIntMax));
  if (const Value* v = find(entries, "seed")) s.seed = r.unsignedInteger(*v);
  if (const Value* v = find(entries, "max_ticks")) {
    s.max_ticks = static_cast<int>(r.integer(*v, 0, kIntMax));
  }
  if (const Value* v = find(entries, "planner")) s.planner = readPlanner(r, *v);
  if (const Value* v = find(entries, "tasks")) {
    std::set<int> start_components;
    for (const RobotSpec& robot : s.robots) {
      start_components.insert(component[static_cast<std::size_t>(s.grid.cellOf(robot.start))]);
    }
    s.tasks = readTasks(r, *v, s.grid, component, start_components);
  }
  if (const Value* v = find(entries, "faults")) s.faults = readFaults(r, *v, s.robots);
  if (const Value* v = find(entries, "coordinator")) s.coordinator = readCoordinator(r, *v);
  if (const Value* v = find(entries, "network")) s.network = readNetwork(r, *v, origin);
  if (const Value* v = find(entries, "explore")) {
    if (find(entries, "tasks") != nullptr) r.fail(*v, "give either 'explore' or 'tasks', not both");
    if (s.coordinator.enabled) r.fail(*v, "an exploration run has no coordinator");
    s.explore = readExplore(r, *v);
  }
  return s;
}

}  // namespace

Instance Scenario::instance() const {
  Instance result;
  result.grid = grid;
  result.agents.reserve(robots.size());
  for (const RobotSpec& robot : robots) {
    result.agents.push_back({robot.id, grid.cellOf(robot.start), grid.cellOf(robot.goal)});
  }
  return result;
}

const TeamSpec* Scenario::teamOf(RobotId id) const {
  for (const TeamSpec& t : teams)
    if (t.leader == id || std::find(t.members.begin(), t.members.end(), id) != t.members.end())
      return &t;
  return nullptr;
}

std::vector<RobotId> Scenario::robotIds() const {
  std::vector<RobotId> ids;
  for (const RobotSpec& r : robots)
    ids.push_back(r.id);
  return ids;
}

std::vector<RobotId> Scenario::planningRobotIds() const {
  std::vector<RobotId> ids;
  for (const RobotSpec& r : robots)
    if (teamOf(r.id) == nullptr) ids.push_back(r.id);
  return ids;
}

int Scenario::indexOf(RobotId id) const {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

std::vector<Task> scenarioTasks(const Scenario& scenario) {
  std::vector<Task> tasks;
  for (const TaskSpec& spec : scenario.tasks) {
    Task t;
    t.id = spec.id;
    if (spec.pickup) t.pickup = scenario.grid.cellOf(*spec.pickup);
    t.delivery = scenario.grid.cellOf(spec.goal);
    t.release_tick = spec.release_tick;
    tasks.push_back(t);
  }
  return tasks;
}

Scenario loadScenario(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(file, ec)) {
    throw InputError(file.string() + ": cannot open scenario file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parseScenario(text.str(), file);
}

Scenario parseScenario(const std::string& yaml_text, const std::filesystem::path& origin) {
  const Reader reader(origin.string());
  try {
    return parse(reader, yaml_text, origin);
  } catch (const YAML::Exception& e) {
    // Node access errors should not happen after the checks above; keep them one-line anyway.
    reader.fail(e.mark.is_null() ? 0 : e.mark.line + 1, "YAML error: " + e.msg);
  }
}

}  // namespace mrp
