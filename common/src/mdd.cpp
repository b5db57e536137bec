#include "mrp/mdd.hpp"

#include <algorithm>

namespace mrp::cbs {

Mdd::Mdd(const Grid& grid, const DistanceTable& h, Cell start, const ConstraintTable& constraints,
         int cost)
    : levels_(static_cast<std::size_t>(cost) + 1) {
  const Cell goal = h.goal();
  const auto n = static_cast<std::size_t>(cost) + 1;
  // Forward: cells reachable at tick t from which the goal is still reachable by tick `cost`.
  std::vector<std::vector<Cell>> forward(n);
  std::vector<int> stamp(static_cast<std::size_t>(grid.size()), -1);
  if (h.at(start) <= cost && !constraints.vertexBlocked(start, 0)) forward[0].push_back(start);
  for (std::size_t t = 0; t + 1 < n; ++t) {
    const int next_t = static_cast<int>(t) + 1;
    for (const Cell c : forward[t]) {
      auto visit = [&](Cell m) {
        if (stamp[static_cast<std::size_t>(m)] == next_t) return;
        if (next_t + h.at(m) > cost || constraints.vertexBlocked(m, next_t) ||
            constraints.edgeBlocked(c, m, static_cast<int>(t))) {
          return;
        }
        stamp[static_cast<std::size_t>(m)] = next_t;
        forward[t + 1].push_back(m);
      };
      visit(c);
      for (const Cell m : grid.neighbours(c))
        visit(m);
    }
  }
  // Backward: keep the cells with a kept successor; the last level is the goal entered by a
  // move (waiting into it would make the path cheaper than `cost`).
  std::vector<char> next_keep(static_cast<std::size_t>(grid.size()), 0);
  if (std::find(forward[n - 1].begin(), forward[n - 1].end(), goal) == forward[n - 1].end()) {
    levels_.assign(n, {});
    return;
  }
  levels_[n - 1] = {goal};
  next_keep[static_cast<std::size_t>(goal)] = 1;
  for (std::size_t t = n - 1; t-- > 0;) {
    for (const Cell c : forward[t]) {
      bool ok = false;
      auto check = [&](Cell m) {
        if (ok || !next_keep[static_cast<std::size_t>(m)]) return;
        if (constraints.edgeBlocked(c, m, static_cast<int>(t))) return;
        if (t + 2 == n && c == goal && m == goal) return;
        ok = true;
      };
      check(c);
      for (const Cell m : grid.neighbours(c))
        check(m);
      if (ok) levels_[t].push_back(c);
    }
    for (const Cell c : levels_[t + 1])
      next_keep[static_cast<std::size_t>(c)] = 0;
    for (const Cell c : levels_[t])
      next_keep[static_cast<std::size_t>(c)] = 1;
    std::sort(levels_[t].begin(), levels_[t].end());
  }
}

bool Mdd::everyPathMeets(const Grid& grid, const std::vector<Constraint>& cells) const {
  if (levels_.front().empty()) return true;
  int last = cost();
  for (const Constraint& c : cells)
    last = std::max(last, c.t);
  auto met = [&](Cell cell, int t) {
    return std::any_of(cells.begin(), cells.end(),
                       [&](const Constraint& c) { return c.t == t && c.cell == cell; });
  };
  // Forward over the levels through the cells not met: a path that gets past the last tick
  // avoids them all.
  std::vector<int> stamp(static_cast<std::size_t>(grid.size()), -1);
  std::vector<Cell> current;
  for (const Cell c : level(0)) {
    if (met(c, 0)) continue;
    current.push_back(c);
    stamp[static_cast<std::size_t>(c)] = 0;
  }
  for (int t = 1; t <= last && !current.empty(); ++t) {
    std::vector<Cell> next;
    for (const Cell c : level(t)) {
      if (met(c, t)) continue;
      bool reached = stamp[static_cast<std::size_t>(c)] == t - 1;
      for (const Cell m : grid.neighbours(c))
        reached = reached || stamp[static_cast<std::size_t>(m)] == t - 1;
      if (reached) next.push_back(c);
    }
    for (const Cell c : next)
      stamp[static_cast<std::size_t>(c)] = t;
    current = std::move(next);
  }
  return current.empty();
}

std::vector<std::vector<Cell>> Mdd::reachableAvoiding(const Grid& grid, Cell avoid, int avoid_t,
                                                      int last) const {
  std::vector<std::vector<Cell>> out(static_cast<std::size_t>(std::max(last, 0)) + 1);
  if (levels_.front().empty()) return out;
  for (const Cell c : level(0)) {
    if (!(avoid_t == 0 && c == avoid)) out[0].push_back(c);
  }
  for (int t = 1; t <= last; ++t) {
    const auto& previous = out[static_cast<std::size_t>(t - 1)];
    const auto reached = [&](Cell m) {
      return std::binary_search(previous.begin(), previous.end(), m);
    };
    for (const Cell c : level(t)) {
      if (t == avoid_t && c == avoid) continue;
      bool ok = reached(c);
      for (const Cell m : grid.neighbours(c))
        ok = ok || reached(m);
      if (ok) out[static_cast<std::size_t>(t)].push_back(c);
    }
  }
  return out;
}

}  // namespace mrp::cbs
