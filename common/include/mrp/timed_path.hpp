// A plan in absolute ticks, as robots publish them: cells[k] at tick first_tick + k, the last
// cell for ever after. Conflicts between two such plans decide who must replan.
#pragma once

#include <cstdint>
#include <optional>

#include "mrp/path.hpp"

namespace mrp {

struct TimedPath {
  int first_tick = 0;
  Path cells;

  bool empty() const { return cells.empty(); }
  int lastTick() const { return first_tick + static_cast<int>(cells.size()) - 1; }
  /// Cell at tick t: the first cell before first_tick (the robot waits there), the last after.
  Cell at(int t) const { return cellAt(cells, t - first_tick); }
  /// Tick at which the robot reaches its last cell for the last time.
  int arrivalTick() const { return first_tick + pathCost(cells); }
};

struct PathConflict {
  int tick = 0;
  bool swap = false;
};

/// First vertex or swap conflict between two plans at or after tick `from`, if any. Both robots
/// wait at their first cell before their first tick and stay at their last cell after it.
std::optional<PathConflict> firstConflict(const TimedPath& a, const TimedPath& b, int from);

}  // namespace mrp
