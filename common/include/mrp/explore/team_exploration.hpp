// A team exploring an unknown map in one process, on a shared belief (docs/design.md section 11):
// the baseline the robot processes are measured against, and the lecture's algorithm as stated.
// Every tick each robot senses and the team's belief takes it in; then, for i = 1..N, a robot
// whose target has nothing left to show (or that arrived) chooses the closest informative cell
// and plans to it by SIPP through known-free cells. With Distributed Greedy Mapping it leaves
// out the unknown cells that robots 1..i-1's paths will see; uncoordinated robots share the map
// but not their targets. Each new path is planned against every other robot's current path (and
// its last cell for ever), so the team's paths are collision-free at every tick.
#pragma once

#include <cstdint>
#include <vector>

#include "mrp/explore/line_of_sight.hpp"
#include "mrp/grid.hpp"
#include "mrp/path.hpp"

namespace mrp::explore {

enum class Coordination {
  Uncoordinated,  // shared map, own targets
  Distributed,    // Distributed Greedy Mapping
};

struct TeamExplorationSettings {
  SensorModel sensor;
  Coordination coordination = Coordination::Distributed;
  int max_ticks = 100000;
};

struct TeamExplorationResult {
  /// Every free cell reachable from a start was known by then (false: the tick limit came).
  bool complete = false;
  /// The first tick at which the team knew every reachable free cell.
  int exploration_ticks = 0;
  std::vector<Path> executed;  // per robot, one cell per tick from tick 0
  std::vector<int> distance;   // moves per robot
  /// Known cells (free or blocked) after each tick's sensing, from tick 0.
  std::vector<int> coverage;
  int cells_known = 0;
  /// Cells that more than one robot saw, and moves into a cell the robot had been in before.
  int cells_seen_by_several = 0;
  int repeated_visits = 0;
  int plans = 0;
};

/// Explores `truth` with one robot per start (distinct free cells).
TeamExplorationResult exploreAsTeam(const Grid& truth, const std::vector<Cell>& starts,
                                    const TeamExplorationSettings& settings);

/// The free cells reachable from any of `starts` on the true map (what a complete map covers).
std::vector<Cell> reachableCells(const Grid& truth, const std::vector<Cell>& starts);

}  // namespace mrp::explore
