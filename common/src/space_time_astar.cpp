// Space-time A*: the reference single-robot planner. Every action (wait or move) costs one tick,
// so the cost of a state (cell, t) is t - start_tick and duplicate detection at generation is
// exact.
#include <queue>
#include <unordered_set>

#include "mrp/single_agent_planner.hpp"

namespace mrp {
namespace {

struct Node {
  Cell cell;
  int tick;
  int parent;
};

struct OpenEntry {
  int f;
  int tick;
  int node;
  // Smallest f first, then the deepest (largest tick) to reach goals sooner.
  bool operator<(const OpenEntry& o) const { return f != o.f ? f > o.f : tick < o.tick; }
};

}  // namespace

SingleAgentResult planSpaceTimeAStar(const ReservationTable& table, const DistanceTable& h,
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
  // After the last finite reservation the world is static: an optimal path needs at most one
  // visit per cell beyond it.
  const int horizon = std::max(table.lastFiniteTick(), query.start_tick) + grid.passableCount() + 1;
  const auto key = [&](Cell c, int t) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(t)) *
               static_cast<std::uint64_t>(grid.size()) +
           static_cast<std::uint64_t>(c);
  };

  std::vector<Node> nodes;
  std::priority_queue<OpenEntry> open;
  std::unordered_set<std::uint64_t> seen;
  nodes.push_back({query.start, query.start_tick, -1});
  open.push({query.start_tick + h.at(query.start), query.start_tick, 0});
  seen.insert(key(query.start, query.start_tick));

  while (!open.empty()) {
    if ((result.stats.expansions & 1023) == 0 && deadline.expired()) {
      return finish(PlanStatus::Timeout);
    }
    const int index = open.top().node;
    open.pop();
    const Node node = nodes[static_cast<std::size_t>(index)];
    ++result.stats.expansions;
    if (node.cell == query.goal && table.freeFrom(query.goal, node.tick)) {
      result.arrival_tick = node.tick;
      result.path.resize(static_cast<std::size_t>(node.tick - query.start_tick + 1));
      for (int i = index; i >= 0; i = nodes[static_cast<std::size_t>(i)].parent) {
        const Node& n = nodes[static_cast<std::size_t>(i)];
        result.path[static_cast<std::size_t>(n.tick - query.start_tick)] = n.cell;
      }
      return finish(PlanStatus::Solved);
    }
    if (node.tick >= horizon) continue;
    const int t = node.tick + 1;
    auto generate = [&](Cell next) {
      if (!table.vertexFree(next, t) || !table.moveFree(node.cell, next, node.tick)) return;
      if (!h.reachable(next) || !seen.insert(key(next, t)).second) return;
      nodes.push_back({next, t, index});
      open.push({t + h.at(next), t, static_cast<int>(nodes.size()) - 1});
      ++result.stats.generated;
    };
    generate(node.cell);  // wait
    for (const Cell n : grid.neighbours(node.cell))
      generate(n);
  }
  return finish(PlanStatus::NoPath);
}

}  // namespace mrp
