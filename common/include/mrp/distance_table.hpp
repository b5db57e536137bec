// Exact single-robot distances to one goal (BFS on the static map), the admissible heuristic of
// every planner here and the cost model of the task market.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "mrp/grid.hpp"

namespace mrp {

class DistanceTable {
 public:
  static constexpr int kUnreachable = std::numeric_limits<int>::max() / 4;

  DistanceTable(const Grid& grid, Cell goal);

  Cell goal() const { return goal_; }
  /// Number of moves from c to the goal, kUnreachable if there is no path (or c is blocked).
  int at(Cell c) const { return dist_[static_cast<std::size_t>(c)]; }
  bool reachable(Cell c) const { return at(c) < kUnreachable; }

 private:
  Cell goal_;
  std::vector<int> dist_;
};

/// The free cells within `steps` moves of `from` (itself included), with their move counts: a
/// breadth-first search that stops at that depth.
std::unordered_map<Cell, int> cellsWithin(const Grid& grid, Cell from, int steps);

/// Distance tables computed once per goal and shared; safe to use from several threads.
class DistanceCache {
 public:
  explicit DistanceCache(const Grid& grid) : grid_(&grid) {}
  const DistanceTable& get(Cell goal);
  std::size_t size() const;
  /// Forgets every table; later ones are computed on `grid` (which must outlive the cache).
  /// Tables handed out before are invalid afterwards.
  void reset(const Grid& grid);

 private:
  const Grid* grid_;
  mutable std::mutex mutex_;
  std::unordered_map<Cell, std::unique_ptr<DistanceTable>> tables_;
};

}  // namespace mrp
