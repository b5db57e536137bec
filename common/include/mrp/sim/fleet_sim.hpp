// The fleet in one process: N agent cores (mrp/agent/agent_core.hpp), the same code the
// robot_agent processes run, exchanging the same messages over a simulated network
// (mrp/sim/sim_network.hpp) on a virtual clock, with a virtual runner that starts the run when
// every robot holds an acknowledged conflict-free plan (as mrp-run does), kills robots, cuts
// links and stops the run. The executed paths go through the validator. A run is a pure
// function of the scenario and the options (planning has no wall-clock limit here), so a seed
// replays exactly.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mrp/agent/agent_core.hpp"
#include "mrp/run_verdict.hpp"
#include "mrp/scenario.hpp"
#include "mrp/sim/sim_network.hpp"

namespace mrp::sim {

/// How far a simulation has got, for a progress line.
struct SimProgress {
  double virtual_s = 0.0;  // since the launch
  int tick = -1;           // -1: before GO
  int arrived = 0;         // robots at their goal with nothing left to do
  int robots = 0;
  std::int64_t deliveries = 0;
  double wall_s = 0.0;
};

struct SimOptions {
  /// Delays, loss and the seed of the network (loss: every robot's outgoing samples).
  NetworkOptions network;
  /// Per robot, the loss of its outgoing samples instead of network.loss.
  std::map<RobotId, double> robot_loss;
  /// Robots killed when a tick starts (robot -> tick).
  std::map<RobotId, int> kills;
  /// Partitions (in addition to the scenario's faults.partitions).
  std::vector<PartitionFault> partitions;
  int patience_ticks = 8;
  /// Tick limit of the run (0: derived from the plans, as mrp-run does).
  int max_ticks = 0;
  /// Virtual time allowed for discovery and planning.
  Duration start_timeout = std::chrono::seconds(600);
  /// The processes start within this spread of each other (seeded).
  Duration launch_spread = std::chrono::milliseconds(50);
  /// How often the virtual runner looks at the fleet (mrp-run polls every 20 ms).
  Duration runner_poll = std::chrono::milliseconds(20);
  /// Called with the progress about every `progress_every` of wall time (output only: the
  /// run does not depend on it).
  std::function<void(const SimProgress&)> progress;
  double progress_every_s = 2.0;
};

struct SimRobotResult {
  RobotId id = 0;
  std::string status;  // arrived, killed, goal_unreachable, not_arrived
  int kill_tick = -1;
  /// Plans published before the start: the rounds of prioritized planning it took part in.
  std::uint32_t plans_before_start = 0;
  nlohmann::json summary;  // the core's summary at the end
};

struct SimResult {
  /// Who arrived, costs, collisions, tasks and success: mrp-run's judgement (mrp::judgeRun).
  RunVerdict verdict;
  /// Virtual seconds from launch until every robot had an acknowledged plan (GO).
  double planned_s = -1.0;
  int final_tick = -1;
  std::vector<Path> executed;  // per robot of the scenario, ticks 0..final
  std::int64_t planned_sum_of_costs = 0;
  NetworkStats network;
  std::vector<SimRobotResult> robots;
  /// Wall-clock seconds: the agents' planning, and the whole simulation.
  double planning_time_s = 0.0;
  double wall_s = 0.0;
  std::int64_t core_steps = 0;
  /// Exploration runs: every survivor's belief is correct and complete, and the evidence
  /// (reachable cells, the tick the fleet knew them all, coverage per tick, each survivor).
  bool exploration_ok = true;
  nlohmann::json exploration;

  bool success() const { return verdict.success && exploration_ok; }
  nlohmann::json toJson(const Scenario& scenario) const;
};

/// Runs the scenario's fleet to the end (every robot arrived, or the tick limit).
SimResult simulateFleet(const Scenario& scenario, const SimOptions& options);

}  // namespace mrp::sim
