#include "mrp/team/local_rule.hpp"

#include <algorithm>

namespace mrp::team {

namespace {

bool mayStandIn(const SeenRobot& r, Cell c) {
  return std::find(r.cells.begin(), r.cells.end(), c) != r.cells.end();
}

}  // namespace

Direction directionOf(const Grid& grid, Cell from, Cell to) {
  const Point a = grid.pointOf(from);
  const Point b = grid.pointOf(to);
  if (b.x > a.x) return Direction::East;
  if (b.x < a.x) return Direction::West;
  return b.y < a.y ? Direction::North : Direction::South;
}

int priorityRank(Direction d, int tick) {
  return ((static_cast<int>(d) - tick) % 4 + 4) % 4;
}

Refusal refusal(const Grid& grid, RobotId self, Cell from, Cell to, int tick,
                const Perception& seen, const std::function<bool(Cell)>& visible) {
  if (!grid.passable(to)) return Refusal::Blocked;
  const auto near = grid.neighbours(from);
  if (std::find(near.begin(), near.end(), to) == near.end()) return Refusal::NotAdjacent;
  for (const SeenRobot& r : seen.robots)
    if (r.id != self && mayStandIn(r, to)) return Refusal::Occupied;
  const int ours = priorityRank(directionOf(grid, from, to), tick);
  for (const Cell n : grid.neighbours(to)) {
    if (n == from) continue;
    if (!visible(n)) return Refusal::NotInView;
    const bool ranks_after = priorityRank(directionOf(grid, n, to), tick) > ours;
    for (const SeenRobot& r : seen.robots) {
      if (r.id != self && r.alive && (!ranks_after || !r.follows_rule) && mayStandIn(r, n))
        return Refusal::Yield;
    }
  }
  return Refusal::None;
}

Cell localMove(const Grid& grid, RobotId self, Cell from, const std::vector<Cell>& wanted, int tick,
               const Perception& seen, const std::function<bool(Cell)>& visible) {
  if (seen.tick != tick - 1) return from;
  for (const Cell c : wanted) {
    if (c == from) return from;
    if (refusal(grid, self, from, c, tick, seen, visible) == Refusal::None) return c;
  }
  return from;
}

}  // namespace mrp::team
