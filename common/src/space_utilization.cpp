#include "mrp/space_utilization.hpp"

#include <algorithm>
#include <numeric>
#include <queue>
#include <random>
#include <tuple>

#include "mrp/cbs_low_level.hpp"

namespace mrp {
namespace {

/// Collisions of one path with the others in the table, move by move.
std::int64_t pathCollisions(const cbs::ConflictAvoidanceTable& table, const Path& p) {
  std::int64_t n = 0;
  for (std::size_t t = 0; t + 1 < p.size(); ++t)
    n += table.conflicts(p[t], p[t + 1], static_cast<int>(t));
  return n;
}

/// A path without waits from start to goal of length at most the distance plus `margin`,
/// fewest collisions first, then shortest (each cell is closed the first time it is taken, so
/// this is a greedy search, as in lacam3, not an exact one).
Path leastCollidingPath(const Grid& grid, const DistanceTable& h, Cell start,
                        const cbs::ConflictAvoidanceTable& table, int margin,
                        std::vector<Cell>& parent, std::vector<Cell>& touched) {
  using Entry = std::tuple<int, int, int, Cell, Cell>;  // collisions, f, g, cell, parent
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const int bound = h.at(start) + margin;
  open.emplace(0, h.at(start), 0, start, start);
  Path path;
  while (!open.empty()) {
    const auto [c, f, g, v, from] = open.top();
    open.pop();
    if (parent[static_cast<std::size_t>(v)] != kNoCell) continue;
    parent[static_cast<std::size_t>(v)] = from;
    touched.push_back(v);
    if (v == h.goal()) {
      for (Cell u = v;; u = parent[static_cast<std::size_t>(u)]) {
        path.push_back(u);
        if (u == start) break;
      }
      std::reverse(path.begin(), path.end());
      break;
    }
    for (const Cell u : grid.neighbours(v)) {
      if (u == start || parent[static_cast<std::size_t>(u)] != kNoCell) continue;
      if (g + 1 + h.at(u) > bound) continue;
      open.emplace(c + table.conflicts(v, u, g), g + 1 + h.at(u), g + 1, u, v);
    }
  }
  for (const Cell v : touched)
    parent[static_cast<std::size_t>(v)] = kNoCell;
  touched.clear();
  return path;
}

}  // namespace

SpaceUtilization::SpaceUtilization(const Instance& instance,
                                   const std::vector<const DistanceTable*>& to_goal, int margin,
                                   std::uint64_t seed, const Deadline& deadline)
    : next_(instance.agents.size()) {
  const std::size_t n = instance.agents.size();
  std::mt19937_64 rng(seed);
  cbs::ConflictAvoidanceTable table;
  table.reset(instance.grid.size());
  std::vector<Path> paths(n);
  std::vector<Cell> parent(static_cast<std::size_t>(instance.grid.size()), kNoCell);
  std::vector<Cell> touched;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<Path> best;
  std::int64_t best_collisions = -1;
  for (;;) {
    ++rounds_;
    std::shuffle(order.begin(), order.end(), rng);
    bool complete = true;
    for (const std::size_t i : order) {
      if (deadline.expired()) {
        complete = false;
        break;
      }
      if (!paths[i].empty()) table.removePath(paths[i]);
      Path p = leastCollidingPath(instance.grid, *to_goal[i], instance.agents[i].start, table,
                                  margin, parent, touched);
      if (!p.empty()) paths[i] = std::move(p);
      if (!paths[i].empty()) table.addPath(paths[i]);
    }
    if (!complete) break;
    std::int64_t collisions = 0;
    for (const Path& p : paths) {
      if (p.empty()) continue;
      table.removePath(p);
      collisions += pathCollisions(table, p);
      table.addPath(p);
    }
    // Keep going while the rounds help (always two, as lacam3).
    const bool better = best_collisions < 0 || collisions < best_collisions;
    if (better) {
      best = paths;
      best_collisions = collisions;
    }
    if (collisions == 0 || (!better && rounds_ >= 2)) break;
  }
  collisions_ = std::max<std::int64_t>(best_collisions, 0);
  for (std::size_t i = 0; i < best.size(); ++i) {
    for (std::size_t t = 0; t + 1 < best[i].size(); ++t)
      next_[i].emplace(best[i][t], best[i][t + 1]);
  }
}

}  // namespace mrp
