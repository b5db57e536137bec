#include "mrp/reservation_table.hpp"

#include <algorithm>
#include <stdexcept>

namespace mrp {

ReservationTable::ReservationTable(const Grid& grid)
    : grid_(&grid),
      vertex_(static_cast<std::size_t>(grid.size())),
      moves_(static_cast<std::size_t>(grid.size())) {}

void ReservationTable::reserveVertexRange(Cell c, int lo, int hi) {
  if (!grid_->inBounds(c)) throw std::out_of_range("reservation outside the map");
  if (lo < 0) lo = 0;
  if (hi < lo) return;
  auto& list = vertex_[static_cast<std::size_t>(c)];
  // Find the first interval that could touch [lo, hi] (its end reaches lo - 1), merge all that do.
  auto first = std::lower_bound(list.begin(), list.end(), lo, [](const Interval& iv, int t) {
    return iv.hi != kForever && iv.hi + 1 < t;
  });
  auto last = first;
  Interval merged{lo, hi};
  while (last != list.end() && (merged.hi == kForever || last->lo <= merged.hi + 1)) {
    merged.lo = std::min(merged.lo, last->lo);
    merged.hi = std::max(merged.hi, last->hi);
    ++last;
  }
  if (first == last) {
    list.insert(first, merged);
  } else {
    *first = merged;
    list.erase(first + 1, last);
  }
  if (hi != kForever)
    last_finite_tick_ = std::max(last_finite_tick_, hi);
  else
    last_finite_tick_ = std::max(last_finite_tick_, lo);
}

void ReservationTable::reserveMove(Cell from, Cell to, int tick) {
  if (from == to) return;
  if (!grid_->inBounds(from) || !grid_->inBounds(to))
    throw std::out_of_range("reservation outside the map");
  auto& list = moves_[static_cast<std::size_t>(from)];
  const auto at = std::upper_bound(list.begin(), list.end(), tick,
                                   [](int t, const Move& m) { return t < m.tick; });
  list.insert(at, Move{tick, to});
  ++move_count_;
  last_finite_tick_ = std::max(last_finite_tick_, tick + 1);
}

bool ReservationTable::moveFree(Cell from, Cell to, int tick) const {
  // Free unless someone moves to -> from at the same time (a swap).
  if (move_count_ == 0) return true;
  const auto& list = moves_[static_cast<std::size_t>(to)];
  auto it = std::lower_bound(list.begin(), list.end(), tick,
                             [](const Move& m, int t) { return m.tick < t; });
  for (; it != list.end() && it->tick == tick; ++it)
    if (it->to == from) return false;
  return true;
}

void ReservationTable::reservePath(const Path& path, int first_tick, int from_tick) {
  if (path.empty()) return;
  const auto n = static_cast<std::int64_t>(path.size());
  // The step at from_tick (the last one for ever after); the ones before are skipped.
  std::size_t k = static_cast<std::size_t>(
      std::clamp<std::int64_t>(static_cast<std::int64_t>(from_tick) - first_tick, 0, n - 1));
  while (k < path.size()) {
    // Consecutive waits in one cell become one interval.
    std::size_t end = k;
    while (end + 1 < path.size() && path[end + 1] == path[k])
      ++end;
    const int lo = first_tick + static_cast<int>(k);
    const int hi = end + 1 == path.size() ? kForever : first_tick + static_cast<int>(end);
    reserveVertexRange(path[k], lo, hi);
    if (end + 1 < path.size())
      reserveMove(path[end], path[end + 1], first_tick + static_cast<int>(end));
    k = end + 1;
  }
}

void ReservationTable::releaseCell(Cell c) {
  vertex_[static_cast<std::size_t>(c)].clear();
}

void ReservationTable::clear() {
  for (auto& list : vertex_)
    list.clear();
  for (auto& list : moves_)
    list.clear();
  move_count_ = 0;
  last_finite_tick_ = -1;
}

bool ReservationTable::vertexFree(Cell c, int tick) const {
  const auto& list = vertex_[static_cast<std::size_t>(c)];
  auto it = std::upper_bound(list.begin(), list.end(), tick,
                             [](int t, const Interval& iv) { return t < iv.lo; });
  return it == list.begin() || !std::prev(it)->contains(tick);
}

bool ReservationTable::freeFrom(Cell c, int tick) const {
  const auto& list = vertex_[static_cast<std::size_t>(c)];
  return list.empty() || (list.back().hi != kForever && list.back().hi < tick);
}

Interval safeInterval(const std::vector<Interval>& reserved, std::size_t i) {
  Interval safe{0, kForever};
  if (i > 0) {
    const int prev_end = reserved[i - 1].hi;
    safe.lo = prev_end == kForever ? kForever : prev_end + 1;
  }
  if (i < reserved.size()) safe.hi = reserved[i].lo - 1;
  return safe;
}

}  // namespace mrp
