// Constraints that Conflict-Based Search imposes on single robots, and the per-robot table the
// low-level search and the MDD builder query.
#pragma once

#include <compare>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "mrp/grid.hpp"
#include "mrp/path.hpp"

namespace mrp::cbs {

inline constexpr int kForever = std::numeric_limits<int>::max() / 4;

enum class ConstraintKind : std::uint8_t {
  /// The agent is not in `cell` at any tick of [t, t_end] (one tick for plain vertex constraints).
  Vertex,
  /// The agent does not move from `cell` to `to` between ticks t and t+1.
  Edge,
  /// Target reasoning: the agent is at its goal for good by tick t, so every other agent keeps
  /// off that goal from tick t on.
  LengthAtMost,
  /// Target reasoning: the agent reaches its goal for the last time at tick t or later.
  LengthAtLeast,
  /// Disjoint splitting: the agent is in `cell` at tick t, so every other agent is not.
  Positive,
};

struct Constraint {
  ConstraintKind kind = ConstraintKind::Vertex;
  int agent = 0;
  Cell cell = kNoCell;
  Cell to = kNoCell;
  int t = 0;
  int t_end = 0;

  auto operator<=>(const Constraint&) const = default;

  static Constraint vertex(int agent, Cell c, int t) {
    return {ConstraintKind::Vertex, agent, c, kNoCell, t, t};
  }
  static Constraint range(int agent, Cell c, int t, int t_end) {
    return {ConstraintKind::Vertex, agent, c, kNoCell, t, t_end};
  }
  static Constraint edge(int agent, Cell from, Cell to, int t) {
    return {ConstraintKind::Edge, agent, from, to, t, t};
  }
  static Constraint lengthAtMost(int agent, Cell goal, int t) {
    return {ConstraintKind::LengthAtMost, agent, goal, kNoCell, t, t};
  }
  static Constraint lengthAtLeast(int agent, Cell goal, int t) {
    return {ConstraintKind::LengthAtLeast, agent, goal, kNoCell, t, t};
  }
  static Constraint positive(int agent, Cell c, int t) {
    return {ConstraintKind::Positive, agent, c, kNoCell, t, t};
  }
};

/// Whether `c` restricts `agent` (LengthAtMost and Positive constraints restrict every agent).
inline bool appliesTo(const Constraint& c, int agent) {
  return c.agent == agent || c.kind == ConstraintKind::LengthAtMost ||
         c.kind == ConstraintKind::Positive;
}

/// Everything one agent must respect, compiled for fast queries.
class ConstraintTable {
 public:
  ConstraintTable(int agent, Cell goal) : agent_(agent), goal_(goal) {}

  /// Adds `c` if it applies to this agent (others' LengthAtMost become a ban on their goal).
  void add(const Constraint& c);

  bool vertexBlocked(Cell c, int t) const;
  /// The agent's own Positive constraints as (tick, cell), by tick.
  const std::vector<std::pair<int, Cell>>& positives() const { return positives_; }
  bool edgeBlocked(Cell from, Cell to, int t) const;
  /// The earliest tick at which the agent may reach its goal for good (goal constraints and
  /// LengthAtLeast); kForever if the goal is banned for ever.
  int earliestArrival() const;
  /// The latest such tick (LengthAtMost), kForever if unbounded.
  int latestArrival() const { return latest_arrival_; }
  /// The last tick at which the agent's world changes (-1 if never): after it the world is
  /// static, so an optimal path needs at most one more visit per cell.
  int lastConstrainedTick() const { return last_tick_; }
  /// Whether a path starting at tick 0 (staying at its last cell after its end) respects the
  /// table and ends at the goal.
  bool satisfiedBy(const Path& path) const;
  bool empty() const {
    return ranges_.empty() && edges_.empty() && positives_.empty() && earliest_arrival_ == 0 &&
           latest_arrival_ == kForever;
  }

 private:
  static std::uint64_t edgeKey(Cell from, Cell to, int t) {
    return (static_cast<std::uint64_t>(t) << 42) | (static_cast<std::uint64_t>(from) << 21) |
           static_cast<std::uint64_t>(to);
  }

  int agent_;
  Cell goal_;
  std::unordered_map<Cell, std::vector<std::pair<int, int>>> ranges_;
  std::unordered_set<std::uint64_t> edges_;
  std::vector<std::pair<int, Cell>> positives_;
  int earliest_arrival_ = 0;
  int goal_free_from_ = 0;
  int latest_arrival_ = kForever;
  int last_tick_ = -1;
};

}  // namespace mrp::cbs
