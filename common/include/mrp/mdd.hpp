// Multi-valued decision diagram (Sharon et al. 2013): every cell an agent can occupy at each
// tick on some path of a given cost that satisfies its constraints. ICBS classifies conflicts
// with it: a level of width one is a cell every optimal path passes.
#pragma once

#include <algorithm>
#include <vector>

#include "mrp/cbs_constraints.hpp"
#include "mrp/distance_table.hpp"

namespace mrp::cbs {

class Mdd {
 public:
  /// All paths from `start` at tick 0 that reach the goal of `h` for the last time at tick
  /// `cost`. Empty levels if there is none.
  Mdd(const Grid& grid, const DistanceTable& h, Cell start, const ConstraintTable& constraints,
      int cost);

  int cost() const { return static_cast<int>(levels_.size()) - 1; }
  /// Sorted cells of level t; the goal alone for t >= cost.
  const std::vector<Cell>& level(int t) const {
    return levels_[static_cast<std::size_t>(std::min(t, cost()))];
  }
  bool contains(int t, Cell c) const {
    const auto& l = level(t);
    return std::binary_search(l.begin(), l.end(), c);
  }
  /// Every path of this cost is in `c` at tick t.
  bool singleton(int t, Cell c) const {
    const auto& l = level(t);
    return l.size() == 1 && l.front() == c;
  }
  /// Every path of this cost is in one of the (cell, tick) pairs of the vertex constraints
  /// `cells` (edge constraints are ignored, so a false answer may be pessimistic).
  bool everyPathMeets(const Grid& grid, const std::vector<Constraint>& cells) const;
  /// Levels 0..last of the nodes reachable from the start over the MDD's levels (a step joins
  /// equal or adjacent cells of consecutive levels; edge constraints are ignored, so the sets
  /// may be too large, never too small) without passing `avoid` at tick `avoid_t`. A node of
  /// the MDD missing from them is dominated by (avoid, avoid_t): every path of the MDD to it
  /// passes there. Sorted cells per level.
  std::vector<std::vector<Cell>> reachableAvoiding(const Grid& grid, Cell avoid, int avoid_t,
                                                   int last) const;

 private:
  std::vector<std::vector<Cell>> levels_;
};

}  // namespace mrp::cbs
