// Which corpus instances a complete solver solves, so that a fleet is judged on those only.
// Goal instances: ECBS (Barer et al., SoCS 2014) looks for any plan, then CBS (mrp/cbs.hpp) for
// the optimal sum of costs and its makespan, both within a node budget. On maps of one-cell
// corridors CBS needs tens of thousands of nodes (issue 17's example: 20450 nodes, 10 s) where
// ECBS with w = 1.5 finds the same cost in 0.4 s; where both run out, a structural test of the
// map may still prove the instance solvable. Robots that join late (launch_tick > 0) are not
// modelled: they are planned as if they stood at their starts from tick 0. That plain instance
// is a sufficient test: if it is solvable, so is the instance with launch ticks (the robots on
// time wait at their starts until the last launch tick, then everyone follows the plain plan),
// but its optimum is then only a reference, not a bound. Task instances: see checkSolvable.
#pragma once

#include <cstdint>
#include <string>

#include "mrp/scenario.hpp"

namespace mrp::corpus {

enum class Solvability {
  Solvable,    // a complete solver found a plan (for tasks: the schedule below)
  Unsolvable,  // a search was exhausted (for tasks: the schedule below does not exist)
  Unknown,     // the node budgets or the deadlines ran out first
};
/// "solvable", "unsolvable", "unknown".
const char* toString(Solvability s);

struct SolvabilityOptions {
  /// High-level nodes per search: a budget, so the verdict is the same on every machine.
  std::int64_t max_hl_nodes = 5000;
  /// Wall-clock seconds per search, a safety net above the budget (<= 0: none).
  double max_seconds = 30.0;
  /// ECBS's bound w of the searches for solvability (the optimum is CBS's).
  double suboptimality = 1.5;
};

struct SolvabilityReport {
  Solvability verdict = Solvability::Unknown;
  /// Sum of costs and makespan of the best plan found for starts -> goals (for a task instance:
  /// starts -> parking cells); -1 when none was found.
  std::int64_t sum_of_costs = -1;
  int makespan = -1;
  /// CBS proved sum_of_costs optimal.
  bool optimal = false;
  /// A proven lower bound on the optimal sum of costs (-1: none).
  std::int64_t lower_bound = -1;
  /// What decided it, e.g. "CBS solved starts -> goals" or "task 4: no robot reaches (3,2)
  /// from the parked fleet".
  std::string reason;
  /// CBS and ECBS searches run.
  int searches = 0;
};

/// True if the free cells form a 2-connected graph that is not a cycle, with at least two cells
/// more than `robots`: then every arrangement of the robots on the free cells can reach every
/// other (Kornhauser, Miller and Spirakis, FOCS 1984; Surynek's BIBOX, ICRA 2009, builds such
/// plans). checkSolvable falls back on it where ECBS and CBS reach their budgets.
bool everyArrangementReachable(const Grid& grid, std::size_t robots);

/// Goal instances (no tasks): ECBS, then CBS, on starts -> goals; then the structural test.
/// Task instances are defined to be solvable by a schedule that exists if (1) starts -> parking
/// cells is solvable (a robot's goal, or its start if it has none; searched as for goals), and
/// (2) for every task some robot r can serve it from the parked fleet: for each of the task's
/// cells c, ECBS solves "every robot from its parking cell to its parking cell, but r to c". The
/// reverse of a conflict-free plan is conflict-free, so the fleet can park, then serve the tasks
/// one at a time (each after its release tick) going out and coming back, and end parked. The
/// schedule proves the instance solvable; its absence proves nothing more than that the
/// definition fails (a task on another robot's parking cell, say, which that robot could leave).
SolvabilityReport checkSolvable(const Scenario& scenario, const SolvabilityOptions& options = {});

}  // namespace mrp::corpus
