// Rectangle reasoning (after Li et al., AAAI 2019): two agents whose shortest paths cross a
// rectangle in perpendicular directions, on time, must collide inside it. Splitting on barrier
// constraints at the far borders resolves all those symmetric collisions in one branch point.
#pragma once

#include "mrp/cbs_conflicts.hpp"
#include "mrp/grid.hpp"

namespace mrp::cbs {

/// For a vertex conflict between agents a and b (paths from tick 0 at their starts): if it is a
/// rectangle conflict whose barriers both current paths cross, fills `out` (kind Rectangle, the
/// barrier constraints in first/second) and returns true.
///
/// Soundness: in coordinates where both move right/down, let agent p start at (x0, yp) with
/// yp <= y0 and agent q at (xq, y0) with xq <= x0, and x0 + yp == xq + y0. If p reaches the
/// bottom row y1 of [x0, x1] x [y0, y1] at its Manhattan time, its path so far crosses the
/// rectangle top to bottom without a wait; likewise q left to right. The two crossings share a
/// cell, and both reach it at the same tick. So every solution keeps p off its barrier (bottom
/// row, at Manhattan times) or q off its barrier (right column).
bool findRectangleConflict(const Grid& grid, const AgentConflict& vertex, Cell start_a, Cell goal_a,
                           const Path& path_a, Cell start_b, Cell goal_b, const Path& path_b,
                           AgentConflict& out);

}  // namespace mrp::cbs
