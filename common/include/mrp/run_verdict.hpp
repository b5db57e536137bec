// The judgement of a multi-process run, beside the validator that checks its paths: from what
// the run left (executed paths, kills, where the dead may be, task completions) to who arrived,
// who was excused, the costs and whether the run succeeded. Pure: the runner gathers the
// evidence from the logs, this decides.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "mrp/path.hpp"
#include "mrp/scenario.hpp"
#include "mrp/validator.hpp"

namespace mrp {

/// Dead robots (in `dead`) leave no way from `from` to `goal`. The cell a robot stands in is not
/// in its way, even if a dead robot may be there.
bool cutOffByDead(const Grid& grid, std::vector<Cell> dead, Cell goal, Cell from);

/// A surviving robot at the end: its cell, and where it believes dead robots may be (the
/// plausible part of its own dead cells; they may be more than the runner heard of, from the
/// dead reports of others).
struct SurvivorView {
  Cell cell = kNoCell;
  std::vector<Cell> believed_dead;
};

/// Tasks not done that dead robots made impossible: no survivor can reach the task's cells
/// around the cells where a dead robot may be, `dead_cells` and those it believes itself. Such
/// a task is excused, like a survivor's goal held by a dead robot; it is not lost.
std::set<std::uint32_t> impossibleTasks(const Scenario& scenario,
                                        const std::map<std::uint32_t, int>& done,
                                        const std::vector<Cell>& dead_cells,
                                        const std::vector<SurvivorView>& survivors);

/// What is known of a robot that was killed.
struct KilledRobot {
  int tick = 0;  // when it was killed
  /// Where the runner's view of the fleet puts it (mrp::PeerView::deadCells).
  std::vector<Cell> dead_cells;
  /// Every cell of the plans it published: where a survivor may plausibly believe it.
  std::vector<Cell> planned_cells;
};

/// What a robot waited for during the run, from its summary (mrp::robotWaits): the failure
/// text of a run names it for each robot that did not arrive.
struct RobotWaits {
  /// Ticks it could not move, by reason ("occupied", "planned there before us", ...).
  std::map<std::string, int> ticks_by_reason;
  int plan_failures = 0;
  /// What it waits for at the end, e.g. "robot 3 at (4,1)", if its summary says.
  std::string waiting_for;
};

struct RunEvidence {
  /// Per robot of the scenario, in its order, from tick 0 (kNoCell: not on the map yet).
  std::vector<Path> executed;
  std::map<RobotId, KilledRobot> killed;
  /// Where each survivor believes dead robots may be (its summary's dead cells).
  std::map<RobotId, std::vector<Cell>> believed_dead;
  /// How often each task was done.
  std::map<std::uint32_t, int> task_completions;
  /// What each robot waited for (robots without a summary are left out).
  std::map<RobotId, RobotWaits> waits;
  /// Why watching the run ended early ("" if it ended with every robot done).
  std::string failure;
  /// The run was stopped at its tick limit or its idle limit (mrp/tick_limit.hpp), which alone
  /// is no failure.
  bool tick_limit_reached = false;
};

enum class RobotOutcome { Arrived, Killed, GoalUnreachable, NotArrived };
/// "arrived", "killed", "goal_unreachable", "not_arrived".
const char* toString(RobotOutcome outcome);

struct RobotVerdict {
  RobotId id = 0;
  RobotOutcome outcome = RobotOutcome::NotArrived;
  int arrival_tick = -1;  // its path's cost if it arrived
};

struct RunVerdict {
  std::vector<RobotVerdict> robots;  // in the scenario's order
  int arrived = 0;
  int killed = 0;
  int goal_unreachable = 0;
  std::int64_t sum_of_costs = 0;  // of the robots that arrived
  int makespan = 0;
  std::vector<Conflict> conflicts;  // between the executed paths
  int tasks_done = 0;
  int tasks_lost = 0;
  int tasks_doubled = 0;
  std::vector<std::uint32_t> tasks_impossible;  // in the scenario's order
  bool success = false;
  /// "" on success; otherwise why watching stopped and what was not done, in one line
  /// (mrp::describeFailure).
  std::string failure;
};

/// A run succeeds when every robot arrived, was killed, or was cut off from its goal by dead
/// robots (in the runner's view or its own plausible one), no two executed paths conflict,
/// no task was lost or done twice, and watching did not end early other than at the tick limit
/// (a survivor cut off in its own view of the dead, not ours, keeps a run going until then).
/// A robot killed on its goal counts as killed.
RunVerdict judgeRun(const Scenario& scenario, const RunEvidence& evidence);

}  // namespace mrp
