// Rectangle reasoning (after Li et al., AAAI 2019 and AIJ 2021): two agents whose paths cross a
// rectangle in perpendicular directions, on time, must collide inside it. Splitting on barrier
// constraints at the far borders resolves all those symmetric collisions in one branch point.
#pragma once

#include "mrp/cbs_conflicts.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/grid.hpp"
#include "mrp/mdd.hpp"

namespace mrp::cbs {

/// One agent of a conflict as rectangle reasoning needs it.
struct RectangleAgent {
  int agent;
  const Path* path;                 // from tick 0 at its start
  const DistanceTable* from_start;  // static distances from its start cell
  const Mdd* mdd = nullptr;         // its MDD at the node (optional: more barrier cells kept)
};

/// For a vertex conflict between agents a and b: if it is a rectangle conflict whose barriers
/// both current paths cross, fills `out` (kind Rectangle, the barrier constraints in first and
/// second) and returns true.
///
/// The rectangle is spanned by an entry cell e (at tick te) and an exit cell of each current
/// path, between which the path moves monotonically; the entry need not be the start.
///
/// Soundness. In coordinates where both move right/down, let p enter at (x0, yp), yp <= y0, and
/// q at (xq, y0), xq <= x0, with te_p - x0 - yp == te_q - xq - y0 (true of any two entries on
/// monotone runs through one conflict). p's barrier is the bottom row y1 of [x0, x1] x [y0, y1],
/// cell c at tick t(c) = te_p + |c - e_p|; q's is the right column x1, likewise. A barrier cell
/// is kept only if every path of p that is at c at t(c) passes e_p at te_p: t(c) equals the
/// static distance from p's start to c (so such a path is a shortest path, without waits) and
/// every shortest path from the start to c passes e_p (checked on the shortest-path DAG; always
/// true when e_p is the start). Or, given p's MDD at the node: (c, t(c)) is a node of it, t(c)
/// is at most its cost and every MDD path to (c, t(c)) passes (e_p, te_p). Then any path of
/// the node's subtree at c at t(c) passes e_p at te_p too: its prefix up to t(c), followed by
/// an MDD path from (c, t(c)) to the goal, is a path of the MDD's cost under the node's
/// constraints (the subtree's include them), so every cell of the prefix is an MDD node.
/// Dropping a cell only weakens a child, so it keeps soundness.
/// Any path violating p's barrier then runs monotonically from e_p at te_p to the bottom row
/// inside columns [x0, x1], and any path violating q's runs from e_q to the right column inside
/// rows [y0, y1]. The two runs share a cell, which both reach at the same tick (the offsets
/// above are equal). So every solution keeps p off its barrier or q off its barrier.
bool findRectangleConflict(const Grid& grid, const AgentConflict& vertex, const RectangleAgent& a,
                           const RectangleAgent& b, AgentConflict& out);

}  // namespace mrp::cbs
