// The exploration sensor (docs/design.md section 11): a robot sees the cells within a range, in
// cells of Euclidean distance, to which a straight line from its own cell passes no opaque cell.
#pragma once

#include <cstdlib>
#include <functional>
#include <vector>

#include "mrp/grid.hpp"

namespace mrp::explore {

struct SensorModel {
  int range = 4;  // cells; 0 sees only the robot's own cell
};

/// True if the line of sight from `a` to `b` crosses no cell for which `opaque` is true, except
/// `a` and `b` themselves (a wall is seen, what is behind it is not). The line is Bresenham's,
/// walked from `a`: the same cells whatever else is on the map.
template <class Opaque>
bool lineOfSight(Point a, Point b, Opaque&& opaque) {
  const int dx = std::abs(b.x - a.x);
  const int dy = -std::abs(b.y - a.y);
  const int sx = a.x < b.x ? 1 : -1;
  const int sy = a.y < b.y ? 1 : -1;
  int err = dx + dy;
  Point p = a;
  while (true) {
    if (p.x == b.x && p.y == b.y) return true;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      p.x += sx;
    }
    if (e2 <= dx) {
      err += dx;
      p.y += sy;
    }
    if ((p.x != b.x || p.y != b.y) && opaque(p)) return false;
  }
}

/// Calls `visit(cell)` for every cell of a `width` x `height` map that a sensor at `from` sees,
/// `from` included, in increasing cell order.
template <class Opaque, class Visit>
void forEachVisible(int width, int height, Point from, const SensorModel& sensor, Opaque&& opaque,
                    Visit&& visit) {
  const int r = sensor.range;
  for (int y = std::max(0, from.y - r); y <= std::min(height - 1, from.y + r); ++y) {
    for (int x = std::max(0, from.x - r); x <= std::min(width - 1, from.x + r); ++x) {
      const int ddx = x - from.x;
      const int ddy = y - from.y;
      if (ddx * ddx + ddy * ddy > r * r) continue;
      if (lineOfSight(from, Point{x, y}, opaque)) visit(Cell{y * width + x});
    }
  }
}

/// What the sensor sees on the true map from `from`: each visible cell and whether it is free.
struct Observation {
  Cell from = kNoCell;  // the viewpoint
  std::vector<Cell> free;
  std::vector<Cell> blocked;
};
Observation sense(const Grid& truth, Cell from, const SensorModel& sensor);

/// A robot's simulated sensor: sense() on `truth`, which must outlive it. The processes and the
/// simulator give one to each exploring robot; nothing else of the robot reads the true map.
std::function<Observation(Cell)> simulatedSensor(const Grid& truth, SensorModel sensor);

}  // namespace mrp::explore
