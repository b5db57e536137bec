// Space-time reservations of other robots: vertex (cell, tick), edge (move between ticks) and
// "occupied from tick t for ever" (an arrived or dead robot). Planners query it; it never plans.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "mrp/grid.hpp"
#include "mrp/path.hpp"

namespace mrp {

inline constexpr int kForever = std::numeric_limits<int>::max();

/// Closed tick interval [lo, hi]; hi == kForever means "from lo on, for ever".
struct Interval {
  int lo = 0;
  int hi = kForever;
  bool contains(int t) const { return lo <= t && t <= hi; }
  bool operator==(const Interval&) const = default;
};

class ReservationTable {
 public:
  explicit ReservationTable(const Grid& grid);

  const Grid& grid() const { return *grid_; }

  void reserveVertex(Cell c, int tick) { reserveVertexRange(c, tick, tick); }
  void reserveVertexRange(Cell c, int lo, int hi);
  void reserveForever(Cell c, int from_tick) { reserveVertexRange(c, from_tick, kForever); }
  /// Someone moves from -> to between ticks t and t+1, so nobody may move to -> from then.
  void reserveMove(Cell from, Cell to, int tick);
  /// Reserves every cell of a path starting at first_tick, its moves, and its last cell for
  /// ever from the end (robots stay at their goal); only from tick `from_tick` on, when the
  /// table is for plans that start no earlier (what a path did before then is never asked).
  void reservePath(const Path& path, int first_tick = 0,
                   int from_tick = std::numeric_limits<int>::min());
  /// Drops every vertex reservation of one cell (used to release a robot's own start cell).
  void releaseCell(Cell c);
  void clear();

  bool vertexFree(Cell c, int tick) const;
  /// May a robot move from -> to between ticks t and t+1 without swapping with someone?
  bool moveFree(Cell from, Cell to, int tick) const;

  /// Sorted, disjoint, non-adjacent reserved intervals of a cell.
  const std::vector<Interval>& reserved(Cell c) const {
    return vertex_[static_cast<std::size_t>(c)];
  }
  /// Largest finite reserved tick anywhere (-1 if none): after it the map is static.
  int lastFiniteTick() const { return last_finite_tick_; }
  /// True if no robot will ever be in c from tick t on.
  bool freeFrom(Cell c, int tick) const;
  /// True if someone occupies c from some tick on for ever (nobody can end there).
  bool blockedForever(Cell c) const {
    const auto& list = reserved(c);
    return !list.empty() && list.back().hi == kForever;
  }

 private:
  /// A reserved move out of a cell: where to, between ticks `tick` and `tick` + 1.
  struct Move {
    int tick;
    Cell to;
  };

  const Grid* grid_;
  std::vector<std::vector<Interval>> vertex_;
  // By the cell moved out of, sorted by tick: a few per cell, in storage that clear() keeps (a
  // hash set of moves allocated a node for each one, a table of a thousand paths at a time).
  std::vector<std::vector<Move>> moves_;
  std::size_t move_count_ = 0;
  int last_finite_tick_ = -1;
};

/// Safe intervals of a cell: the complement of its reserved intervals in [0, kForever].
/// Index i is the gap before reserved interval i; it may be empty (lo > hi).
Interval safeInterval(const std::vector<Interval>& reserved, std::size_t i);

}  // namespace mrp
