// The low level of CBS and ECBS: space-time A* (focal search when w > 1) for one agent under a
// ConstraintTable, breaking ties towards fewer conflicts with the other agents' paths.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "mrp/cbs_constraints.hpp"
#include "mrp/deadline.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/plan_result.hpp"

namespace mrp::cbs {

/// Where the other agents are: counts the conflicts a move would cause (vertex, swap, and
/// entering a cell where an agent sits at its goal for ever).
class ConflictAvoidanceTable {
 public:
  void addPath(const Path& path);
  /// Conflicts of moving (or waiting) from `from` at tick t to `to` at tick t+1.
  int conflicts(Cell from, Cell to, int t) const;
  bool empty() const { return vertex_.empty() && parked_.empty(); }

 private:
  static std::uint64_t key(Cell c, int t) {
    return (static_cast<std::uint64_t>(t) << 32) | static_cast<std::uint32_t>(c);
  }
  static std::uint64_t edgeKey(Cell from, Cell to, int t) {
    return (static_cast<std::uint64_t>(t) << 42) | (static_cast<std::uint64_t>(from) << 21) |
           static_cast<std::uint64_t>(to);
  }
  std::unordered_map<std::uint64_t, int> vertex_;
  std::unordered_map<std::uint64_t, int> edge_;  // keyed by the reverse move
  std::unordered_multimap<Cell, int> parked_;    // goal cell -> tick from which it is held
};

struct LowLevelResult {
  PlanStatus status = PlanStatus::NoPath;
  Path path;  // from tick 0, ends at the arrival (no trailing waits)
  /// A lower bound on the cost of any path satisfying the constraints (the minimum f in OPEN
  /// when the path was found); equals the path cost when w == 1.
  int lower_bound = 0;
  std::int64_t expansions = 0;
  bool solved() const { return status == PlanStatus::Solved; }
};

/// Shortest path (w == 1) or one with cost <= w * lower_bound (w > 1, focal search ordered by
/// conflicts with `cat`, which may be null).
LowLevelResult planAgent(const Grid& grid, const DistanceTable& h, Cell start,
                         const ConstraintTable& constraints, const ConflictAvoidanceTable* cat,
                         double w, const Deadline& deadline);

}  // namespace mrp::cbs
