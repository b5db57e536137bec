// A task of the market (docs/design.md section 5): reach a goal cell, or pick up at one cell and
// deliver at another, not before a release tick.
#pragma once

#include <cstdint>

#include "mrp/grid.hpp"

namespace mrp {

using TaskId = std::uint32_t;

struct Task {
  TaskId id = 0;
  /// kNoCell for a plain goal task; otherwise the robot visits pickup first, then delivery.
  Cell pickup = kNoCell;
  /// The goal cell of a goal task, the drop-off cell of a pickup-and-delivery task.
  Cell delivery = kNoCell;
  /// The task's first cell (pickup, or the goal) may not be served before this tick.
  int release_tick = 0;

  bool hasPickup() const { return pickup != kNoCell; }
  /// The cell a robot must reach to start the task.
  Cell firstCell() const { return hasPickup() ? pickup : delivery; }
};

}  // namespace mrp
