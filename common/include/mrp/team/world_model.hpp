// The world model that plays the robots' sensors (docs/teams.md, "Perception"): it knows where
// every robot is and tells each one only what is in its field of view. Robots never read it
// directly; the simulator, and the runner for processes, hand each robot its Perception.
#pragma once

#include <vector>

#include "mrp/grid.hpp"
#include "mrp/instance.hpp"
#include "mrp/team/local_rule.hpp"

namespace mrp::team {

/// A robot as the world knows it: the cells it may stand in (one when its place is known),
/// whether it is alive, and whether it is a team robot (SeenRobot::follows_rule).
struct Body {
  RobotId id = 0;
  std::vector<Cell> cells;
  bool alive = true;
  bool follows_rule = true;
};

/// The cells a sensor of `range` cells sees from `from` (line of sight, walls opaque, robots not).
std::vector<Cell> visibleCells(const Grid& grid, Cell from, int range);

/// What robot `bodies[observer]` (at its first cell) perceives at `tick`: every other robot with
/// a cell in view, with those cells.
Perception perceive(const Grid& grid, const std::vector<Body>& bodies, std::size_t observer,
                    int range, int tick);

}  // namespace mrp::team
