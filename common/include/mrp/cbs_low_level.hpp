// The low level of CBS and ECBS: space-time A* (focal search when w > 1) for one agent under a
// ConstraintTable, breaking ties towards fewer conflicts with the other agents' paths.
#pragma once

#include <cstdint>
#include <vector>

#include "mrp/cbs_constraints.hpp"
#include "mrp/deadline.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/plan_result.hpp"

namespace mrp::cbs {

/// Where the other agents are: counts the conflicts a move would cause (vertex, swap, and
/// entering a cell where an agent sits at its goal for ever). Sparse: per cell, the ticks at
/// which paths are there, so a table costs only the cells of the paths it holds (a dense
/// (tick, cell) table cost a fixed ~150 ms on large maps, mostly zeroing memory) and is
/// cleared in time proportional to them.
class ConflictAvoidanceTable {
 public:
  /// Forgets every path; `cells` is the grid's size.
  void reset(int cells);
  void addPath(const Path& path);
  /// Takes back an addPath of the same path.
  void removePath(const Path& path);
  /// Conflicts of moving (or waiting) from `from` at tick t to `to` at tick t+1.
  int conflicts(Cell from, Cell to, int t) const;
  bool empty() const { return paths_ == 0; }

 private:
  struct Visit {
    int t;      // an agent is in the cell at tick t (before it parks there)
    Cell next;  // and in this cell at tick t+1
    auto operator<=>(const Visit&) const = default;
  };
  std::vector<Visit>& visitsForWrite(Cell c);

  int paths_ = 0;
  std::vector<std::vector<Visit>> visits_;
  /// Per cell, the ticks from which agents sit there at their goal for good.
  std::vector<std::vector<int>> parked_;
  std::vector<Cell> touched_;  // cells whose lists may be non-empty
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
