// Space-time states (cell, t) all have g = t, so duplicates are detected exactly at generation
// and nothing is ever reopened; the same holds under focal search.
#include "mrp/cbs_low_level.hpp"

#include "state_table.hpp"

#include <algorithm>
#include <cstdlib>
#include <queue>
#include <set>
#include <tuple>

namespace mrp::cbs {

void ConflictAvoidanceTable::reset(int cells) {
  if (static_cast<std::size_t>(cells) != visits_.size()) {
    visits_.assign(static_cast<std::size_t>(cells), {});
    parked_.assign(static_cast<std::size_t>(cells), {});
  } else {
    for (const Cell c : touched_) {
      visits_[static_cast<std::size_t>(c)].clear();
      parked_[static_cast<std::size_t>(c)].clear();
    }
  }
  touched_.clear();
  paths_ = 0;
}

std::vector<ConflictAvoidanceTable::Visit>& ConflictAvoidanceTable::visitsForWrite(Cell c) {
  auto& v = visits_[static_cast<std::size_t>(c)];
  if (v.empty() && parked_[static_cast<std::size_t>(c)].empty()) touched_.push_back(c);
  return v;
}

void ConflictAvoidanceTable::addPath(const Path& path) {
  if (path.empty()) return;
  ++paths_;
  const int last = static_cast<int>(path.size()) - 1;
  for (int t = 0; t < last; ++t) {
    const Cell a = path[static_cast<std::size_t>(t)];
    visitsForWrite(a).push_back({t, path[static_cast<std::size_t>(t + 1)]});
  }
  visitsForWrite(path.back());  // marks the cell touched
  parked_[static_cast<std::size_t>(path.back())].push_back(last);
}

void ConflictAvoidanceTable::removePath(const Path& path) {
  if (path.empty()) return;
  --paths_;
  const auto take = [](auto& list, const auto& value) {
    const auto it = std::find(list.begin(), list.end(), value);
    if (it == list.end()) return;
    *it = list.back();
    list.pop_back();
  };
  const int last = static_cast<int>(path.size()) - 1;
  for (int t = 0; t < last; ++t) {
    const Cell a = path[static_cast<std::size_t>(t)];
    take(visits_[static_cast<std::size_t>(a)], Visit{t, path[static_cast<std::size_t>(t + 1)]});
  }
  take(parked_[static_cast<std::size_t>(path.back())], last);
}

int ConflictAvoidanceTable::conflicts(Cell from, Cell to, int t) const {
  int n = 0;
  for (const Visit& v : visits_[static_cast<std::size_t>(to)]) {
    // Someone in `to` at t+1, or moving from `to` to `from` between t and t+1.
    if (v.t == t + 1 || (v.t == t && v.next == from && from != to)) ++n;
  }
  for (const int from_tick : parked_[static_cast<std::size_t>(to)]) {
    if (from_tick <= t + 1) ++n;
  }
  return n;
}

namespace {

struct Node {
  Cell cell;
  int t;
  int f;
  int conflicts;
  int parent;
  std::uint64_t key;
  bool closed = false;
};

StateTable& duplicateTable() {
  thread_local StateTable table;
  return table;
}

}  // namespace

LowLevelResult planAgent(const Grid& grid, const DistanceTable& h, Cell start,
                         const ConstraintTable& constraints, const ConflictAvoidanceTable* cat,
                         double w, const Deadline& deadline) {
  LowLevelResult result;
  const Cell goal = h.goal();
  const int earliest = constraints.earliestArrival();
  const int latest = constraints.latestArrival();
  if (!h.reachable(start) || earliest >= kForever || constraints.vertexBlocked(start, 0)) {
    return result;
  }
  if (cat != nullptr && cat->empty()) cat = nullptr;
  // From tick `static_from` on the agent's world no longer changes and every arrival tick is
  // allowed, so being in a cell earlier dominates being there later: states beyond it are
  // keyed by the cell alone (a later copy is dropped, an earlier one replaces it). This bounds
  // the search, which matters most when there is no path at all.
  const int static_from = std::max(constraints.lastConstrainedTick(), earliest) + 1;
  // Positive constraints (disjoint splitting): the agent must be at each such cell at its tick,
  // so a state that cannot get there in time is dead, and the arrival is no earlier than the
  // last one's tick plus its distance to the goal.
  const auto& positives = constraints.positives();
  const auto meetsPositives = [&](Cell c, int t) {
    const Point p = grid.pointOf(c);
    for (const auto& [tick, cell] : positives) {
      if (tick < t) continue;
      const Point q = grid.pointOf(cell);
      if (std::abs(p.x - q.x) + std::abs(p.y - q.y) > tick - t) return false;
    }
    return true;
  };
  const auto hval = [&](Cell c, int t) {
    int bound = std::max(h.at(c), earliest - t);
    for (const auto& [tick, cell] : positives) {
      if (tick > t) bound = std::max(bound, tick - t + h.at(cell));
    }
    return bound;
  };
  const auto key = [&](Cell c, int t, bool wait_at_goal) {
    // Waiting into the goal and moving into it are different states: only the second can be
    // an arrival.
    return (static_cast<std::uint64_t>(std::min(t, static_from)) *
                static_cast<std::uint64_t>(grid.size()) +
            static_cast<std::uint64_t>(c)) *
               2 +
           (wait_at_goal ? 1 : 0);
  };
  StateTable& seen = duplicateTable();
  seen.reset();
  // Node storage and the queue are reused across the searches of a thread (no allocation once
  // they have grown); planAgent never nests.
  thread_local std::vector<Node> nodes;
  nodes.clear();
  const bool focal = w > 1.0;
  // w == 1: one queue ordered by (f, conflicts, deeper first) is exactly a focal list of the
  // nodes with minimal f, and much cheaper.
  using Entry = std::tuple<int, int, int, int>;  // f, conflicts, -t, node
  thread_local std::vector<Entry> heap;
  heap.clear();
  const auto heapPush = [&](const Entry& e) {
    heap.push_back(e);
    std::push_heap(heap.begin(), heap.end(), std::greater<>{});
  };
  std::set<std::pair<int, int>> open;                  // (f, node)
  std::set<std::tuple<int, int, int, int>> focal_set;  // (conflicts, f, -t, node)
  int focal_bound = 0;
  const auto push = [&](int index) {
    const Node& n = nodes[static_cast<std::size_t>(index)];
    if (!focal) {
      heapPush({n.f, n.conflicts, -n.t, index});
      return;
    }
    open.emplace(n.f, index);
    if (n.f <= focal_bound) focal_set.emplace(n.conflicts, n.f, -n.t, index);
  };
  const auto drop = [&](int index) {  // focal lists only; the queue skips stale entries
    const Node& n = nodes[static_cast<std::size_t>(index)];
    open.erase({n.f, index});
    focal_set.erase({n.conflicts, n.f, -n.t, index});
  };
  const int f0 = hval(start, 0);
  if (f0 > latest) return result;
  nodes.push_back({start, 0, f0, 0, -1, key(start, 0, false)});
  seen.slot(nodes[0].key) = 0;
  focal_bound = static_cast<int>(w * f0 + 1e-9);
  push(0);

  while (focal ? !open.empty() : !heap.empty()) {
    if ((result.expansions & 1023) == 0 && deadline.expired()) {
      result.status = PlanStatus::Timeout;
      return result;
    }
    int index;
    int f_min;
    if (!focal) {
      std::pop_heap(heap.begin(), heap.end(), std::greater<>{});
      index = std::get<3>(heap.back());
      f_min = std::get<0>(heap.back());
      heap.pop_back();
      if (seen.slot(nodes[static_cast<std::size_t>(index)].key) != index) continue;  // replaced
    } else {
      f_min = open.begin()->first;
      const int bound = static_cast<int>(w * f_min + 1e-9);
      if (bound > focal_bound) {
        for (auto it = open.lower_bound({focal_bound + 1, -1});
             it != open.end() && it->first <= bound; ++it) {
          const Node& n = nodes[static_cast<std::size_t>(it->second)];
          focal_set.emplace(n.conflicts, n.f, -n.t, it->second);
        }
        focal_bound = bound;
      }
      index = std::get<3>(*focal_set.begin());
      focal_set.erase(focal_set.begin());
      open.erase({nodes[static_cast<std::size_t>(index)].f, index});
    }
    nodes[static_cast<std::size_t>(index)].closed = true;
    const Node node = nodes[static_cast<std::size_t>(index)];
    ++result.expansions;
    // An arrival by waiting at the goal is not an arrival: the path's cost would be earlier.
    const bool waited_at_goal =
        node.parent >= 0 && nodes[static_cast<std::size_t>(node.parent)].cell == goal;
    if (node.cell == goal && node.t >= earliest && !waited_at_goal) {
      result.status = PlanStatus::Solved;
      result.lower_bound = f_min;
      result.path.resize(static_cast<std::size_t>(node.t) + 1);
      for (int i = index; i >= 0; i = nodes[static_cast<std::size_t>(i)].parent) {
        const Node& n = nodes[static_cast<std::size_t>(i)];
        result.path[static_cast<std::size_t>(n.t)] = n.cell;
      }
      return result;
    }
    const int t = node.t + 1;
    const auto generate = [&](Cell next) {
      if (constraints.vertexBlocked(next, t) || constraints.edgeBlocked(node.cell, next, node.t)) {
        return;
      }
      if (!positives.empty() && !meetsPositives(next, t)) return;
      const int f = t + hval(next, t);
      if (f > latest || !h.reachable(next)) return;
      const std::uint64_t k = key(next, t, next == goal && node.cell == goal);
      int& slot = seen.slot(k);
      const int c = node.conflicts + (cat ? cat->conflicts(node.cell, next, node.t) : 0);
      if (slot >= 0) {
        // Reached before: keep the earlier arrival, or at the same tick the one with fewer
        // conflicts (a later path with fewer conflicts must replace it, or the search would
        // not minimise conflicts among the shortest paths).
        const Node& old = nodes[static_cast<std::size_t>(slot)];
        if (old.t < t || (old.t == t && (old.conflicts <= c || old.closed))) return;
        if (focal && !old.closed) drop(slot);
      }
      slot = static_cast<int>(nodes.size());
      nodes.push_back({next, t, f, c, index, k});
      push(slot);
    };
    generate(node.cell);
    for (const Cell n : grid.neighbours(node.cell))
      generate(n);
  }
  return result;
}

}  // namespace mrp::cbs
