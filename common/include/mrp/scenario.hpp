// The YAML scenario format of docs/scenario-format.md: map, robots, clock, and the sections that
// the runner, the market and the coordinator read (tasks, faults, coordinator).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mrp/grid.hpp"
#include "mrp/instance.hpp"
#include "mrp/network_settings.hpp"
#include "mrp/prioritized_planner.hpp"
#include "mrp/task.hpp"

namespace mrp {

struct RobotSpec {
  RobotId id = 0;
  Point start;
  Point goal;
  /// The runner starts this robot's process when this tick begins (0: with the others, before
  /// the epoch). A late robot enters the map at its start cell once that is safe.
  int launch_tick = 0;
};

/// Kill robot `robot` (SIGKILL) when tick `tick` starts.
struct KillFault {
  RobotId robot = 0;
  int tick = 0;
};
/// Kill `count` robots drawn with the scenario seed, each at a random tick in [from_tick, to_tick].
struct RandomKillFault {
  int count = 0;
  int from_tick = 0;
  int to_tick = 0;
};
/// Drop each RTPS message with `probability`, for the listed robots (all robots if empty).
struct LossFault {
  double probability = 0.0;
  std::vector<RobotId> robots;
};
/// Robots in different groups cannot hear each other from tick `from_tick` to `to_tick`.
struct PartitionFault {
  std::vector<std::vector<RobotId>> groups;
  int from_tick = 0;
  int to_tick = 0;
};
struct FaultSpec {
  std::vector<KillFault> kills;
  std::vector<RandomKillFault> random_kills;
  std::vector<LossFault> losses;
  std::vector<PartitionFault> partitions;
  bool empty() const {
    return kills.empty() && random_kills.empty() && losses.empty() && partitions.empty();
  }
};

/// A task is a goal cell, or a pickup cell followed by a delivery cell, released at a tick.
struct TaskSpec {
  std::uint32_t id = 0;
  std::optional<Point> pickup;
  Point goal;  // the delivery cell when there is a pickup
  int release_tick = 0;
};

struct CoordinatorSpec {
  bool enabled = false;
  int collect_ms = 2000;   // how long it waits for plan requests before solving anyway
  int deadline_ms = 5000;  // solver deadline
};

/// An exploration run (docs/design.md section 11): the map is the true one, which only the
/// robots' simulated sensors read; the robots explore it and go back to their goals (by
/// default their starts) once they see nothing left to explore.
struct ExploreSpec {
  bool enabled = false;
  int sensor_range = 4;  // cells, line of sight
  /// Distributed Greedy Mapping (true), or robots that share the map but not their targets
  /// (the baseline it is measured against).
  bool distributed = true;
};

/// A team that follows a leader without communication (docs/teams.md): only the leader plans;
/// the members keep formation slots (follow_leader) or keep close to the members they see
/// (follow_neighbours), and every robot moves by the local rule on what its sensor sees.
struct TeamSpec {
  RobotId leader = 0;
  /// In slot order: the line of succession after the leader.
  std::vector<RobotId> members;
  /// The leader's waypoints before its goal.
  std::vector<Point> route;
  bool follow_neighbours = false;
  std::string formation = "wedge";  // a preset's name, or "custom"
  /// Each member's slot: (cells forward, cells to the left) of the leader, turned with its
  /// heading.
  std::vector<std::pair<int, int>> offsets;
  int spacing = 1;
  int sensor_range = 4;  // cells, line of sight; at least 2 (the local rule needs it)
  /// Ticks a leader waits for a member that fell out of its view (0: it never waits).
  int pace_ticks = 8;
};

struct PlannerSpec {
  PriorityOrder order = PriorityOrder::ById;
  bool avoid_lower_priority_starts = false;  // RPP
};

struct Scenario {
  std::string name;
  std::filesystem::path file;  // the YAML file it came from
  std::string map_source;      // the .map path as resolved, or "inline"
  Grid grid;
  std::vector<RobotSpec> robots;
  int step_ms = 200;
  std::uint64_t seed = 1;
  int max_ticks = 0;  // 0: the runner derives a limit from the map and the team size
  PlannerSpec planner;
  std::vector<TaskSpec> tasks;
  FaultSpec faults;
  CoordinatorSpec coordinator;
  ExploreSpec explore;
  /// Team robots move by perception alone; a robot in no team is a planning robot that shares
  /// the map with them (docs/teams.md).
  std::vector<TeamSpec> teams;
  /// How the run's processes find each other (docs/networking.md); unset: the defaults.
  NetworkSpec network;
  /// The team of robot `id` (nullptr: none).
  const TeamSpec* teamOf(RobotId id) const;

  Instance instance() const;
  /// Keeps only the first n robots (n = 0 keeps all).
  void keepFirstRobots(std::size_t n) {
    if (n > 0 && n < robots.size()) robots.resize(n);
  }
  /// The robots' ids, in the scenario's order.
  std::vector<RobotId> robotIds() const;
  /// The ids of the robots in no team (the planning robots), in the scenario's order.
  std::vector<RobotId> planningRobotIds() const;
  /// Index into robots of the robot with this id, or -1.
  int indexOf(RobotId id) const;
};

/// Loads and checks a scenario. Relative paths inside it are relative to the YAML file's folder.
/// Throws InputError with one line "FILE:LINE: what is wrong" (or "FILE: ..." where no line
/// applies) for: a missing or malformed file, unknown keys, wrong value types, a missing or
/// ragged map, starts or goals out of bounds or on obstacles, duplicate robot ids, two robots with
/// the same start or goal, an unreachable goal, a K larger than the scen file, bad fault or task
/// references.
Scenario loadScenario(const std::filesystem::path& file);
/// Same from text; `origin` names the file in messages and anchors relative paths.
Scenario parseScenario(const std::string& yaml_text, const std::filesystem::path& origin);
/// The scenario's tasks as the market sees them, in the order listed (every robot uses it).
std::vector<Task> scenarioTasks(const Scenario& scenario);

}  // namespace mrp
