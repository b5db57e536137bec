// Safe Interval Path Planning (Phillips & Likhachev, ICRA 2011). A state is a cell and one of its
// safe intervals (maximal runs of ticks with no reservation); its cost is the earliest arrival
// tick inside that interval, which dominates every later arrival there because waiting inside a
// safe interval is always allowed. Swap (edge) reservations are checked on each move.
#include <algorithm>
#include <queue>

#include "mrp/single_agent_planner.hpp"

namespace mrp {
namespace {

struct Node {
  Cell cell;
  int interval;
  int arrival;
  int parent;
};

struct OpenEntry {
  int f;
  int arrival;
  int node;
  bool operator<(const OpenEntry& o) const { return f != o.f ? f > o.f : arrival < o.arrival; }
};

constexpr int kNever = kForever;

}  // namespace

SingleAgentResult planSipp(const ReservationTable& table, const DistanceTable& h,
                           const SingleAgentQuery& query, const Deadline& deadline) {
  const Stopwatch watch;
  SingleAgentResult result;
  result.start_tick = query.start_tick;
  const Grid& grid = table.grid();
  auto finish = [&](PlanStatus status) {
    result.status = status;
    result.stats.runtime_s = watch.seconds();
    return result;
  };
  if (!grid.passable(query.start) || !grid.passable(query.goal) || !h.reachable(query.start) ||
      !table.vertexFree(query.start, query.start_tick) || table.blockedForever(query.goal)) {
    return finish(PlanStatus::NoPath);
  }

  // Flat index of (cell, safe interval): cell c owns reserved(c).size() + 1 slots.
  std::vector<int> offset(static_cast<std::size_t>(grid.size()) + 1, 0);
  for (Cell c = 0; c < grid.size(); ++c) {
    offset[static_cast<std::size_t>(c) + 1] =
        offset[static_cast<std::size_t>(c)] + static_cast<int>(table.reserved(c).size()) + 1;
  }
  std::vector<int> best(static_cast<std::size_t>(offset.back()), kNever);
  const auto slot = [&](Cell c, int i) {
    return static_cast<std::size_t>(offset[static_cast<std::size_t>(c)] + i);
  };
  // The first safe interval whose end is at or after tick t.
  const auto firstIntervalEndingAtOrAfter = [&](Cell c, int t) {
    const auto& res = table.reserved(c);
    const auto it = std::upper_bound(res.begin(), res.end(), t,
                                     [](int tick, const Interval& iv) { return tick < iv.lo; });
    return static_cast<int>(it - res.begin());
  };

  std::vector<Node> nodes;
  std::priority_queue<OpenEntry> open;
  const int start_interval = firstIntervalEndingAtOrAfter(query.start, query.start_tick);
  nodes.push_back({query.start, start_interval, query.start_tick, -1});
  best[slot(query.start, start_interval)] = query.start_tick;
  open.push({query.start_tick + h.at(query.start), query.start_tick, 0});
  const auto goal_last_interval = static_cast<int>(table.reserved(query.goal).size());

  while (!open.empty()) {
    if ((result.stats.expansions & 1023) == 0 && deadline.expired()) {
      return finish(PlanStatus::Timeout);
    }
    const int index = open.top().node;
    open.pop();
    const Node node = nodes[static_cast<std::size_t>(index)];
    if (best[slot(node.cell, node.interval)] < node.arrival) continue;  // stale entry
    ++result.stats.expansions;

    if (node.cell == query.goal && node.interval == goal_last_interval) {
      result.arrival_tick = node.arrival;
      result.path.assign(static_cast<std::size_t>(node.arrival - query.start_tick + 1), kNoCell);
      // Walk back: between a parent and its child the robot waits in the parent's cell.
      int child_arrival = node.arrival + 1;
      for (int i = index; i >= 0; i = nodes[static_cast<std::size_t>(i)].parent) {
        const Node& n = nodes[static_cast<std::size_t>(i)];
        for (int t = n.arrival; t < child_arrival; ++t) {
          result.path[static_cast<std::size_t>(t - query.start_tick)] = n.cell;
        }
        child_arrival = n.arrival;
      }
      return finish(PlanStatus::Solved);
    }

    const Interval here =
        safeInterval(table.reserved(node.cell), static_cast<std::size_t>(node.interval));
    // The robot may leave at any tick in [arrival, here.hi]; it enters the neighbour one later.
    const int latest_entry = here.hi == kForever ? kForever : here.hi + 1;
    for (const Cell next : grid.neighbours(node.cell)) {
      if (!h.reachable(next)) continue;
      const auto& res = table.reserved(next);
      for (int j = firstIntervalEndingAtOrAfter(next, node.arrival + 1);
           j <= static_cast<int>(res.size()); ++j) {
        const Interval there = safeInterval(res, static_cast<std::size_t>(j));
        if (there.lo == kForever || there.lo > latest_entry) break;
        int t = std::max(node.arrival + 1, there.lo);
        while (t <= there.hi && t <= latest_entry && !table.moveFree(node.cell, next, t - 1))
          ++t;
        if (t > there.hi || t > latest_entry) continue;
        auto& b = best[slot(next, j)];
        if (t >= b) continue;
        b = t;
        nodes.push_back({next, j, t, index});
        open.push({t + h.at(next), t, static_cast<int>(nodes.size()) - 1});
        ++result.stats.generated;
      }
    }
  }
  return finish(PlanStatus::NoPath);
}

}  // namespace mrp
