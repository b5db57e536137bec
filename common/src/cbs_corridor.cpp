#include "mrp/cbs_corridor.hpp"

#include "state_table.hpp"

#include <algorithm>
#include <queue>
#include <tuple>

namespace mrp::cbs {
namespace {

int degree(const Grid& grid, Cell c) {
  return static_cast<int>(grid.neighbours(c).size());
}

/// Walks from `from` into `next` along degree-2 cells; appends the interior cells passed and
/// returns the first cell that does not have degree 2 (kNoCell if the walk returns to `origin`).
Cell walk(const Grid& grid, Cell origin, Cell from, Cell next, std::vector<Cell>& interior) {
  while (degree(grid, next) == 2) {
    if (next == origin) return kNoCell;  // a cycle of degree-2 cells
    interior.push_back(next);
    const auto nb = grid.neighbours(next);
    const Cell step = nb[0] == from ? nb[1] : nb[0];
    from = next;
    next = step;
  }
  return next;
}

int firstVisit(const Path& path, Cell c) {
  for (std::size_t t = 0; t < path.size(); ++t) {
    if (path[t] == c) return static_cast<int>(t);
  }
  return -1;
}

}  // namespace

bool findCorridor(const Grid& grid, Cell c, Corridor& out) {
  if (!grid.passable(c) || degree(grid, c) != 2) return false;
  const auto nb = grid.neighbours(c);
  std::vector<Cell> left;
  std::vector<Cell> right;
  const Cell end0 = walk(grid, c, c, nb[0], left);
  if (end0 == kNoCell) return false;
  const Cell end1 = walk(grid, c, c, nb[1], right);
  if (end1 == kNoCell || end0 == end1) return false;
  out.interior.assign(left.rbegin(), left.rend());
  out.interior.push_back(c);
  out.interior.insert(out.interior.end(), right.begin(), right.end());
  out.end[0] = end0;
  out.end[1] = end1;
  return true;
}

int earliestVisit(const Grid& grid, const DistanceTable& h, Cell start,
                  const ConstraintTable& constraints, Cell banned_from, int bound) {
  const Cell target = h.goal();
  if (!h.reachable(start) || constraints.vertexBlocked(start, 0)) return bound + 1;
  // After the last constrained tick the world is static: earlier is better, key by cell alone.
  const int static_from = constraints.lastConstrainedTick() + 1;
  const auto key = [&](Cell c, int t) {
    return static_cast<std::uint64_t>(std::min(t, static_from)) *
               static_cast<std::uint64_t>(grid.size()) +
           static_cast<std::uint64_t>(c);
  };
  using Entry = std::tuple<int, int, Cell>;  // f, -t, cell
  // Both reused across calls of a thread (earliestVisit never nests): no allocation per call.
  thread_local std::vector<Entry> open;
  thread_local StateTable seen;
  open.clear();
  seen.reset();
  if (h.at(start) > bound) return bound + 1;
  const auto push = [&](int f, int t, Cell c) {
    open.emplace_back(f, -t, c);
    std::push_heap(open.begin(), open.end(), std::greater<>{});
  };
  push(h.at(start), 0, start);
  seen.insert(key(start, 0));
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), std::greater<>{});
    const auto [f, neg_t, cell] = open.back();
    open.pop_back();
    const int t = -neg_t;
    if (cell == target) return t;
    const auto generate = [&](Cell next) {
      const int nt = t + 1;
      if (nt + h.at(next) > bound || !h.reachable(next)) return;
      if (next == target && cell == banned_from) return;
      if (constraints.vertexBlocked(next, nt) || constraints.edgeBlocked(cell, next, t)) return;
      if (!seen.insert(key(next, nt))) return;
      push(nt + h.at(next), nt, next);
    };
    generate(cell);
    for (const Cell n : grid.neighbours(cell))
      generate(n);
  }
  return bound + 1;
}

bool mayBeCorridorConflict(const Grid& grid, const AgentConflict& conflict) {
  if (conflict.kind == ConflictKind::Vertex) return degree(grid, conflict.cell) == 2;
  if (conflict.kind == ConflictKind::Edge) {
    return degree(grid, conflict.cell) == 2 || degree(grid, conflict.cell2) == 2;
  }
  return false;
}

namespace {

/// The ranges of a corridor conflict whose agent a leaves through exit_a, entered from
/// inner_a, and b through exit_b from inner_b, with k cells between inner_a and inner_b
/// (see findCorridorConflict); false if they would not both block the current paths.
bool corridorRanges(const Grid& grid, DistanceCache& distances, const CorridorAgent& a,
                    const CorridorAgent& b, Cell exit_a, Cell inner_a, Cell exit_b, Cell inner_b,
                    int k, AgentConflict& out) {
  const int now_a = firstVisit(*a.path, exit_a);
  const int now_b = firstVisit(*b.path, exit_b);
  if (now_a < 0 || now_b < 0) return false;
  const DistanceTable& ha = distances.get(exit_a);
  const DistanceTable& hb = distances.get(exit_b);
  // The current paths reach the exits, so these are found within their bounds.
  const int ta = earliestVisit(grid, ha, a.start, *a.constraints, kNoCell, now_a);
  const int tb = earliestVisit(grid, hb, b.start, *b.constraints, kNoCell, now_b);
  // Later than now + 1 makes no difference to whether the current paths break the ranges.
  const int ta_around = earliestVisit(grid, ha, a.start, *a.constraints, inner_a, now_a + 1);
  const int tb_around = earliestVisit(grid, hb, b.start, *b.constraints, inner_b, now_b + 1);
  const int t1 = std::min(ta_around - 1, tb + k + 1);
  const int t2 = std::min(tb_around - 1, ta + k + 1);
  if (now_a > t1 || now_b > t2) return false;
  out.kind = ConflictKind::Corridor;
  out.first = {Constraint::range(a.agent, exit_a, 0, t1)};
  out.second = {Constraint::range(b.agent, exit_b, 0, t2)};
  return true;
}

}  // namespace

bool findCorridorConflict(const Grid& grid, const AgentConflict& conflict, DistanceCache& distances,
                          const CorridorAgent& a, const CorridorAgent& b, AgentConflict& out) {
  Cell where = kNoCell;
  if (conflict.kind == ConflictKind::Vertex) {
    where = conflict.cell;
  } else if (conflict.kind == ConflictKind::Edge) {
    where = degree(grid, conflict.cell) == 2 ? conflict.cell : conflict.cell2;
  } else {
    return false;
  }
  Corridor corridor;
  if (!findCorridor(grid, where, corridor)) return false;
  const auto inside = [&](Cell c) {
    return std::find(corridor.interior.begin(), corridor.interior.end(), c) !=
           corridor.interior.end();
  };
  if (inside(a.start) || inside(b.start)) return false;
  const int k = static_cast<int>(corridor.interior.size());
  out = conflict;
  for (int side = 0; side < 2; ++side) {
    // a leaves through end[side], b through the other end.
    if (corridorRanges(grid, distances, a, b, corridor.end[side], corridor.inner(side),
                       corridor.end[1 - side], corridor.inner(1 - side), k, out)) {
      return true;
    }
  }
  return false;
}

bool pseudoCorridorPassage(const Path& pa, const Path& pb, const AgentConflict& conflict,
                           Cell& exit_a, Cell& exit_b) {
  if (conflict.kind == ConflictKind::Edge) {
    exit_a = conflict.cell2;
    exit_b = conflict.cell;
    return true;
  }
  if (conflict.kind != ConflictKind::Vertex || conflict.t < 1) return false;
  const int t = conflict.t;
  const Cell u = cellAt(pa, t - 1);
  const Cell w = cellAt(pa, t + 1);
  if (u == conflict.cell || w == conflict.cell || u == w) return false;
  if (cellAt(pb, t - 1) != w || cellAt(pb, t + 1) != u) return false;
  exit_a = w;
  exit_b = conflict.cell;
  return true;
}

bool findPseudoCorridorConflict(const Grid& grid, const AgentConflict& conflict,
                                DistanceCache& distances, const CorridorAgent& a,
                                const CorridorAgent& b, AgentConflict& out) {
  Cell exit_a = kNoCell;
  Cell exit_b = kNoCell;
  if (!pseudoCorridorPassage(*a.path, *b.path, conflict, exit_a, exit_b)) return false;
  out = conflict;
  out.pseudo_corridor = true;
  // The passage is the edge itself: no cells between its two ends.
  return corridorRanges(grid, distances, a, b, exit_a, exit_b, exit_b, exit_a, 0, out);
}

}  // namespace mrp::cbs
