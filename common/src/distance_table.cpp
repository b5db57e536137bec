#include "mrp/distance_table.hpp"

namespace mrp {

std::unordered_map<Cell, int> cellsWithin(const Grid& grid, Cell from, int steps) {
  std::unordered_map<Cell, int> dist{{from, 0}};
  std::vector<Cell> queue{from};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell c = queue[head];
    const int d = dist[c];
    if (d >= steps) continue;
    for (const Cell n : grid.neighbours(c))
      if (dist.try_emplace(n, d + 1).second) queue.push_back(n);
  }
  return dist;
}

DistanceTable::DistanceTable(const Grid& grid, Cell goal)
    : goal_(goal), dist_(static_cast<std::size_t>(grid.size()), kUnreachable) {
  if (!grid.passable(goal)) return;
  // Plain BFS: every move costs 1 and the grid is undirected, so distances to the goal equal
  // distances from it.
  std::vector<Cell> queue;
  queue.reserve(static_cast<std::size_t>(grid.passableCount()));
  dist_[static_cast<std::size_t>(goal)] = 0;
  queue.push_back(goal);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell c = queue[head];
    const int next = dist_[static_cast<std::size_t>(c)] + 1;
    for (const Cell n : grid.neighbours(c)) {
      auto& d = dist_[static_cast<std::size_t>(n)];
      if (d == kUnreachable) {
        d = next;
        queue.push_back(n);
      }
    }
  }
}

const DistanceTable& DistanceCache::get(Cell goal) {
  std::lock_guard lock(mutex_);
  auto& slot = tables_[goal];
  if (!slot) slot = std::make_unique<DistanceTable>(*grid_, goal);
  return *slot;
}

void DistanceCache::reset(const Grid& grid) {
  std::lock_guard lock(mutex_);
  grid_ = &grid;
  tables_.clear();
}

std::size_t DistanceCache::size() const {
  std::lock_guard lock(mutex_);
  return tables_.size();
}

}  // namespace mrp
