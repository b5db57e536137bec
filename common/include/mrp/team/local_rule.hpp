// The move rule of robots that do not communicate (docs/teams.md, "The local rule"). On the
// shared tick clock, a robot decides its move of tick t from what its sensor saw of tick t - 1:
// it enters a cell only if no robot may be in it, and only if no robot that may stand next to
// it would enter it with a higher priority. Priority goes by the side a robot enters from, and
// the order of the sides turns by one every tick; a planning robot, which follows its reserved
// plan and not this rule, always comes first. Two robots therefore never end a tick in one
// cell, and never swap; docs/teams.md proves it and tests/test_team.cpp checks it exhaustively.
#pragma once

#include <functional>
#include <vector>

#include "mrp/grid.hpp"
#include "mrp/instance.hpp"

namespace mrp::team {

/// A robot the sensor sees: every cell in view it may stand in (one when its place is known; a
/// robot whose last report is late may have moved one cell per tick since).
struct SeenRobot {
  RobotId id = 0;
  std::vector<Cell> cells;
  bool alive = true;  // the sensor tells a stopped, dead robot from a live one
  /// A team robot, which moves by this rule; a planning robot (docs/teams.md, "Sharing the map
  /// with planning robots") does not, and yields only to robots standing in the cell it enters.
  bool follows_rule = true;
};

/// What a robot's sensor saw of the robots around it at `tick`: every robot that may stand in a
/// cell in view, with those of its cells that are in view. Not the observer itself.
struct Perception {
  int tick = -1;
  std::vector<SeenRobot> robots;
};

/// The four moves of a 4-connected grid, by the side of the target cell they enter from.
enum class Direction { East, North, West, South };

/// The direction of a move from `from` to an adjacent `to` (map x right, y down).
Direction directionOf(const Grid& grid, Cell from, Cell to);

/// Rank of a direction at `tick`: 0 goes first. The order turns by one every tick, so a robot
/// waits for the others at most three ticks in a row.
int priorityRank(Direction d, int tick);

/// Why the rule refuses a move into a cell.
enum class Refusal {
  None,         // allowed
  NotAdjacent,  // not a 4-neighbour of the robot's cell
  Blocked,      // an obstacle, or off the map
  Occupied,     // a robot may stand there
  NotInView,    // a free cell next to it is not in view: a robot there could enter too
  Yield,        // a live robot that may stand next to it would enter with a higher priority, or
                // is a planning robot
};

/// Whether a robot in `from` may enter `to` at `tick` (= seen.tick + 1), and if not, why.
/// `visible`: the cells in the robot's view.
Refusal refusal(const Grid& grid, RobotId self, Cell from, Cell to, int tick,
                const Perception& seen, const std::function<bool(Cell)>& visible);

/// The first cell of `wanted` (the robot's wishes, best first) the rule allows; `from` (stay)
/// if none is, or if `seen` is not of the tick before `tick` (a late sensor: waiting is safe).
Cell localMove(const Grid& grid, RobotId self, Cell from, const std::vector<Cell>& wanted, int tick,
               const Perception& seen, const std::function<bool(Cell)>& visible);

}  // namespace mrp::team
