#include "mrp/cbs_constraints.hpp"

#include <algorithm>

namespace mrp::cbs {

void ConstraintTable::add(const Constraint& c) {
  switch (c.kind) {
    case ConstraintKind::Vertex:
      if (c.agent != agent_) return;
      ranges_[c.cell].emplace_back(c.t, c.t_end);
      // A ban for ever still changes the world at its first tick.
      last_tick_ = std::max(last_tick_, c.t_end < kForever ? c.t_end : c.t);
      if (c.cell == goal_) {
        // Sitting at the goal from the arrival on would break the constraint.
        goal_free_from_ = c.t_end >= kForever ? kForever : std::max(goal_free_from_, c.t_end + 1);
      }
      return;
    case ConstraintKind::Edge:
      if (c.agent != agent_) return;
      edges_.insert(edgeKey(c.cell, c.to, c.t));
      last_tick_ = std::max(last_tick_, c.t + 1);
      return;
    case ConstraintKind::LengthAtMost:
      if (c.agent == agent_) {
        latest_arrival_ = std::min(latest_arrival_, c.t);
      } else {
        ranges_[c.cell].emplace_back(c.t, kForever);
        last_tick_ = std::max(last_tick_, c.t);
        if (c.cell == goal_) goal_free_from_ = kForever;
      }
      return;
    case ConstraintKind::LengthAtLeast:
      if (c.agent == agent_) earliest_arrival_ = std::max(earliest_arrival_, c.t);
      return;
    case ConstraintKind::Positive:
      last_tick_ = std::max(last_tick_, c.t);
      if (c.agent == agent_) {
        positives_.emplace_back(c.t, c.cell);
        std::sort(positives_.begin(), positives_.end());
        // Away from the goal at tick t: the final arrival comes later.
        if (c.cell != goal_) goal_free_from_ = std::max(goal_free_from_, c.t + 1);
      } else {
        ranges_[c.cell].emplace_back(c.t, c.t);
        if (c.cell == goal_) goal_free_from_ = std::max(goal_free_from_, c.t + 1);
      }
      return;
  }
}

bool ConstraintTable::vertexBlocked(Cell c, int t) const {
  for (const auto& [tick, cell] : positives_) {
    if (tick == t && cell != c) return true;
  }
  const auto it = ranges_.find(c);
  if (it == ranges_.end()) return false;
  for (const auto& [lo, hi] : it->second) {
    if (lo <= t && t <= hi) return true;
  }
  return false;
}

bool ConstraintTable::edgeBlocked(Cell from, Cell to, int t) const {
  return !edges_.empty() && edges_.contains(edgeKey(from, to, t));
}

int ConstraintTable::earliestArrival() const {
  return std::max(earliest_arrival_, goal_free_from_);
}

bool ConstraintTable::satisfiedBy(const Path& path) const {
  if (path.empty() || path.back() != goal_) return false;
  const int arrival = pathCost(path);
  if (arrival < earliestArrival() || arrival > latest_arrival_) return false;
  for (std::size_t t = 0; t < path.size(); ++t) {
    const int tick = static_cast<int>(t);
    if (vertexBlocked(path[t], tick)) return false;
    if (t + 1 < path.size() && edgeBlocked(path[t], path[t + 1], tick)) return false;
  }
  return true;
}

}  // namespace mrp::cbs
