// Rotations: robots that move round a cycle in one tick, each into the cell the next one
// leaves. MAPF allows them; precedence-based execution (docs/design.md section 4) does not: a
// robot enters a cell only once its occupant is reported gone, so no robot of the cycle ever
// goes first. A joint plan meant for execution must have none.
#pragma once

#include <cstddef>
#include <vector>

#include "mrp/path.hpp"

namespace mrp {

/// True if some robots move round a cycle from configuration `from` to `to` (one cell per robot;
/// kNoCell: not on the map).
bool hasRotation(const std::vector<Cell>& from, const std::vector<Cell>& to);

/// The robots (indices) of every cycle from `from` to `to`, in index order. If they all stay
/// where they are instead, the step is still free of vertex and swap conflicts when it was: the
/// cell each of them leaves is entered by the robot before it on its cycle only.
std::vector<std::size_t> rotatingRobots(const std::vector<Cell>& from, const std::vector<Cell>& to);

/// The first tick t of `paths` (each staying at its last cell) at which some robots rotate from
/// t to t + 1, or -1.
int firstRotation(const std::vector<Path>& paths);

}  // namespace mrp
