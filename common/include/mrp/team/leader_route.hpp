// A leader's plan when communication is on (docs/teams.md, "The behaviours"): its route
// planned by SIPP, leg by leg through its waypoints, against the plans the leaders before it
// (smaller ids) published on mrp/fleet. The plan's turns become the route the leader
// follows; it is not a schedule (the leader paces itself for its team), and safety stays with
// the local rule. Without communication a leader plans against nothing it could hear, and
// follows the scenario's route around what it sees.
#pragma once

#include <vector>

#include "mrp/grid.hpp"
#include "mrp/path.hpp"

namespace mrp::team {

struct LeaderPlan {
  Path path;                // cells[k] at tick k, from the start to the goal
  std::vector<Cell> route;  // its turning cells, the goal last (empty: no plan)
};

/// SIPP from `start` through `waypoints` (the goal last) against `above` (paths from tick 0,
/// each held at its last cell for ever); an empty plan if a leg has no path.
LeaderPlan planLeaderRoute(const Grid& grid, Cell start, const std::vector<Cell>& waypoints,
                           const std::vector<Path>& above);

}  // namespace mrp::team
