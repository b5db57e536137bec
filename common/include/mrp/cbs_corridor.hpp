// Corridor reasoning (after Li et al., "Pairwise symmetry reasoning for multi-agent path
// finding search", AIJ 2021): two agents that must pass each other in opposite directions through
// a corridor (a chain of cells with exactly two neighbours each) cannot both get through early;
// one branch point with range constraints on the corridor's exits replaces the many symmetric
// vertex and swap conflicts that plain CBS would split on one tick at a time.
#pragma once

#include <vector>

#include "mrp/cbs_conflicts.hpp"
#include "mrp/cbs_constraints.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/grid.hpp"

namespace mrp::cbs {

/// A maximal chain of degree-2 cells (the interior) between two distinct end cells: end[i] is
/// next to interior.front() for i == 0 and to interior.back() for i == 1.
struct Corridor {
  std::vector<Cell> interior;
  Cell end[2] = {kNoCell, kNoCell};
  /// The interior cell next to end[i].
  Cell inner(int i) const { return i == 0 ? interior.front() : interior.back(); }
};

/// The corridor through `c`; false if c does not have exactly two neighbours, or the chain is a
/// cycle or returns to the same end cell.
bool findCorridor(const Grid& grid, Cell c, Corridor& out);

/// The earliest tick at which an agent at `start` at tick 0 can be in `target` under
/// `constraints`, never moving from `banned_from` into `target` (kNoCell: no such ban);
/// `bound` + 1 if that is later than `bound`. `h` holds the distances to `target`.
int earliestVisit(const Grid& grid, const DistanceTable& h, Cell start,
                  const ConstraintTable& constraints, Cell banned_from, int bound);

/// Whether a vertex or swap conflict touches a cell with exactly two neighbours (a cheap test
/// before findCorridorConflict, which needs the agents' constraint tables).
bool mayBeCorridorConflict(const Grid& grid, const AgentConflict& conflict);

/// The inputs about one agent of the conflict.
struct CorridorAgent {
  int agent;
  Cell start;
  const Path* path;
  const ConstraintTable* constraints;
};

/// For a vertex or swap conflict inside a corridor: fills `out` (kind Corridor) and returns true
/// if both current paths break the constraints of their branch.
///
/// Soundness: let a leave the corridor at exit e (first visit T_a) and b at the other exit e'
/// (T_b); k interior cells. If T_a < t_a' (t_a': earliest visit of e not entering it from the
/// corridor), a's last move before T_a enters e from the corridor, so a was in the corridor
/// since it was last at e' (a starts outside the interior); likewise b. The two traversals
/// cannot overlap in time (they would meet: vertex or swap conflict), so one agent enters the
/// corridor at its far end after the other has left it: e.g. T_b >= T_a + 1 + (k + 1) >=
/// t_a + k + 2, t_a the earliest visit of e. Hence every solution has
/// T_a > min(t_a' - 1, t_b + k + 1) or T_b > min(t_b' - 1, t_a + k + 1): the two branches keep
/// a off e during [0, t1], or b off e' during [0, t2].
bool findCorridorConflict(const Grid& grid, const AgentConflict& conflict, DistanceCache& distances,
                          const CorridorAgent& a, const CorridorAgent& b, AgentConflict& out);

/// Pseudo-corridor reasoning (CBSH2-RTC's generalisation of the corridor): two agents that pass
/// each other over one edge {v, w}, a from v to w and b from w to v (a swap conflict, or a vertex
/// conflict at v with a coming from b's next cell and going to b's previous one), are split
/// like a corridor whose two ends are v and w with nothing between them: a is kept off w during
/// [0, t1] or b off v during [0, t2], t1 = min(t_a' - 1, t_b + 1), t2 = min(t_b' - 1, t_a + 1)
/// (t_a: a's earliest visit of w; t_a': of w not entering it from v; likewise b and v).
///
/// Soundness: let T_a, T_b be the first visits of w by a and of v by b in a solution, and
/// suppose T_a <= t1 and T_b <= t2. As T_a < t_a', a enters w from v at T_a (before T_a it was
/// never at w, so it never left w for v either); likewise b is at w at T_b - 1. T_a == T_b is
/// a swap. If T_a < T_b, T_b <= t_a + 1 <= T_a + 1 puts b at w at T_a, with a: a vertex
/// conflict; T_b < T_a likewise. So every solution is in one branch.
///
/// Fills `out` and returns true if both current paths break their branch; the caller checks
/// that the passage is worth it (CBSH2-RTC: the agents' MDDs are single cells there).
bool findPseudoCorridorConflict(const Grid& grid, const AgentConflict& conflict,
                                DistanceCache& distances, const CorridorAgent& a,
                                const CorridorAgent& b, AgentConflict& out);

/// The ends of the edge over which a and b pass each other in a swap conflict, or in a vertex
/// conflict at v where a goes from u to w and b from w to u: exit_a = w, exit_b = v.
bool pseudoCorridorPassage(const Path& pa, const Path& pb, const AgentConflict& conflict,
                           Cell& exit_a, Cell& exit_b);

}  // namespace mrp::cbs
