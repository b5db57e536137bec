// Space-time paths: path[k] is the cell occupied at tick first_tick + k.
#pragma once

#include <span>
#include <vector>

#include "mrp/grid.hpp"

namespace mrp {

/// After its last entry a robot stays in that cell for ever (arrived at its goal, or dead).
using Path = std::vector<Cell>;

/// Cost convention of docs/design.md section 1 (the one public MAPF solvers use): the tick at which
/// the robot reaches its final cell for the last time. Trailing waits there do not count.
int pathCost(const Path& path);

/// Cell at tick t of a path that starts at tick 0; the last cell for ever after its end.
inline Cell cellAt(const Path& path, int t) {
  if (path.empty()) return kNoCell;
  if (t < 0) return path.front();
  return t < static_cast<int>(path.size()) ? path[static_cast<std::size_t>(t)] : path.back();
}

/// Drops the waits at the end of a path (they do not change where the robot is).
void trimTrailingWaits(Path& path);

/// True if path[from..] passes through `cells` in that order (other cells may come between).
bool visitsInOrder(const Path& path, std::size_t from, std::span<const Cell> cells);

}  // namespace mrp
