// The low level of CBS and ECBS: space-time A* (focal search when w > 1) for one agent under a
// ConstraintTable, breaking ties towards fewer conflicts with the other agents' paths.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "mrp/cbs_constraints.hpp"
#include "mrp/deadline.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/plan_result.hpp"

namespace mrp::cbs {

/// Where the other agents are: counts the conflicts a move would cause (vertex, swap, and
/// entering a cell where an agent sits at its goal for ever). Dense tables indexed by (tick,
/// cell) with a generation stamp, so that rebuilding one for every low-level search costs only
/// the cells of the paths added (no allocation once it has grown).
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
  struct Slot {
    std::uint32_t stamp = 0;
    std::uint16_t agents = 0;             // agents in the cell at the tick (before parking)
    std::array<std::uint8_t, 4> moves{};  // of those, how many leave by each direction
  };
  static int direction(int delta) { return delta == 1 ? 0 : delta == -1 ? 1 : delta > 0 ? 2 : 3; }
  const Slot* slot(Cell c, int t) const {
    const std::size_t i = static_cast<std::size_t>(t) * static_cast<std::size_t>(cells_) +
                          static_cast<std::size_t>(c);
    if (i >= slots_.size() || slots_[i].stamp != generation_) return nullptr;
    return &slots_[i];
  }
  Slot& slotForWrite(Cell c, int t);

  int cells_ = 0;
  int paths_ = 0;
  std::uint32_t generation_ = 0;
  std::vector<Slot> slots_;
  /// Per cell, the ticks from which agents sit there at their goal for good.
  std::vector<std::vector<int>> parked_;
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
