#include "mrp/team/world_model.hpp"

#include <algorithm>

#include "mrp/explore/line_of_sight.hpp"

namespace mrp::team {

std::vector<Cell> visibleCells(const Grid& grid, Cell from, int range) {
  std::vector<Cell> out;
  explore::forEachVisible(
      grid.width(), grid.height(), grid.pointOf(from), explore::SensorModel{range},
      [&](Point p) { return !grid.passable(p); }, [&](Cell c) { out.push_back(c); });
  return out;  // in increasing order
}

Perception perceive(const Grid& grid, const std::vector<Body>& bodies, std::size_t observer,
                    int range, int tick) {
  const std::vector<Cell> view = visibleCells(grid, bodies[observer].cells.front(), range);
  Perception p;
  p.tick = tick;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (i == observer) continue;
    SeenRobot r{bodies[i].id, {}, bodies[i].alive, bodies[i].follows_rule};
    for (const Cell c : bodies[i].cells)
      if (std::binary_search(view.begin(), view.end(), c)) r.cells.push_back(c);
    if (!r.cells.empty()) p.robots.push_back(std::move(r));
  }
  return p;
}

}  // namespace mrp::team
