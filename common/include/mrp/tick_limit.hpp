// When a run stops without every robot done: the rule mrp-run and mrp-sim share. Two limits,
// both fixed at GO. A hard tick limit that leaves room for what the plans at GO do not hold
// (robots launched later, tasks released later and their routes); and an idle limit: a run in
// which no robot moved and no task was done for that many ticks, with nothing on the run's
// schedule left to change that (a launch, a release, a kill, a partition), is stuck, and
// waiting longer only delays the report of why.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "mrp/grid.hpp"
#include "mrp/scenario.hpp"

namespace mrp {

struct TickLimitInputs {
  /// The latest arrival tick of the plans acknowledged at GO.
  int planned_makespan = 0;
  /// The worst loss probability of any robot's messages.
  double link_loss = 0.0;
  int patience_ticks = 8;
  /// The run's partitions (the scenario's and the command line's).
  std::vector<PartitionFault> partitions;
  /// Robots killed by the fault schedule: robot -> tick.
  std::map<RobotId, int> kills;
};

struct TickLimit {
  int max_ticks = 0;
  int idle_ticks = 0;
};

/// The limits of a run of `scenario` (its robots as run). `fixed_max_ticks` > 0 (the scenario's
/// max_ticks or --max-ticks) is the hard limit as given; otherwise it is
///   (2 W + 40 + N) / (1 - p)^2 + the last tick of any partition,
/// where p is the link loss and W the work the fleet must do: the largest of the planned
/// makespan, each late robot's launch tick plus its distance to its goal, and with tasks the
/// last release tick plus the longest task route plus the fleet's share of all routes (a
/// task's route: the farthest any cell is from its first cell, plus pickup to delivery).
/// Every move waits for messages both ways, so loss slows execution.
/// The idle limit is (40 + 4 patience + 2 lease) / (1 - p)^2 ticks (lease: the state lease in
/// ticks), longer than the wait before a blocked robot replans, yields or a dead one is found.
TickLimit deriveTickLimit(const Scenario& scenario, const TickLimitInputs& inputs,
                          int fixed_max_ticks);

enum class StopCause { None, TickLimit, NoProgress };

/// Progress of a run as its runner sees it, look by look, and whether a limit is reached.
class ProgressWatch {
 public:
  ProgressWatch(const Scenario& scenario, const TickLimitInputs& inputs, TickLimit limit);

  /// One look at `tick`: each robot's cell in the scenario's order (kNoCell: not on the map or
  /// not heard of yet) and how many task completions there were so far.
  void observe(int tick, const std::vector<Cell>& cells, int tasks_done);
  /// The last tick at which a robot moved, a task was done or a scheduled event happened.
  int lastProgressTick() const { return last_progress_; }
  StopCause stopCause(int tick) const;
  /// "tick limit 412 reached", or "no robot moved and no task was done for 81 ticks (since
  /// tick 143)".
  std::string describe(StopCause cause, int tick) const;
  const TickLimit& limit() const { return limit_; }

 private:
  TickLimit limit_;
  /// Ticks at which the schedule changes the fleet: launches, releases, kills, partitions.
  std::vector<int> events_;
  /// Ticks inside a partition: robots cut off from the others may rightly stand still.
  std::vector<std::pair<int, int>> partitions_;
  std::vector<Cell> cells_;
  int tasks_done_ = 0;
  int last_progress_ = 0;
};

}  // namespace mrp
