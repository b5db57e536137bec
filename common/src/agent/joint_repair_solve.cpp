// solveRepair (mrp/agent/joint_repair.hpp): the targets made distinct and reachable, then the
// joint plan by prioritized planning with restarts, else LaCAM within the budget.
#include <algorithm>
#include <deque>
#include <set>

#include "mrp/agent/joint_repair.hpp"
#include "mrp/lacam.hpp"
#include "mrp/prioritized_planner.hpp"
#include "mrp/rotation.hpp"
#include "mrp/validator.hpp"

namespace mrp::agent {

namespace {

constexpr int kMaxRepairRestarts = 16;

/// The nearest cell to `from` (by steps on the map) that `ok` accepts, or kNoCell.
template <class Ok>
Cell nearest(const Grid& grid, Cell from, Ok ok) {
  std::vector<bool> seen(static_cast<std::size_t>(grid.size()), false);
  std::deque<Cell> queue{from};
  seen[static_cast<std::size_t>(from)] = true;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    if (ok(c)) return c;
    for (const Cell n : grid.neighbours(c)) {
      if (!seen[static_cast<std::size_t>(n)]) {
        seen[static_cast<std::size_t>(n)] = true;
        queue.push_back(n);
      }
    }
  }
  return kNoCell;
}

/// A shortest way from `from` to `to` on the map (just `from` if `to` is unreachable or none).
std::vector<Cell> shortestWay(const Grid& grid, Cell from, Cell to, DistanceCache& distances) {
  std::vector<Cell> way{from};
  if (to == kNoCell || !grid.passable(to)) return way;
  const DistanceTable& d = distances.get(to);
  if (!d.reachable(from)) return way;
  for (Cell c = from; c != to;) {
    for (const Cell n : grid.neighbours(c)) {
      if (d.reachable(n) && d.at(n) < d.at(c)) {
        c = n;
        break;
      }
    }
    way.push_back(c);
  }
  return way;
}

/// The robots on the map, each with a distinct reachable target outside `keep_free`. Empty if
/// two robots stand in one cell or no such target is left.
std::vector<Agent> onMapAgents(const Grid& grid, const std::vector<RepairAgent>& agents,
                               const std::set<Cell>& keep_free, DistanceCache& distances) {
  std::set<Cell> starts;
  std::set<Cell> used;
  std::vector<Agent> out;
  for (const RepairAgent& a : agents) {
    if (a.from == kNoCell) continue;
    if (!grid.passable(a.from) || !starts.insert(a.from).second) return {};
    Cell t = a.target;
    if (!grid.passable(t) || !distances.get(t).reachable(a.from)) t = a.from;
    const auto free = [&](Cell c) { return !used.count(c) && !keep_free.count(c); };
    if (!free(t)) t = nearest(grid, t, free);
    if (t == kNoCell) return {};
    used.insert(t);
    out.push_back({a.id, a.from, t});
  }
  return out;
}

/// The instance to solve: the robots on the map, their targets off the ways of the robots not
/// on the map (a robot parked across the only corridor to its goal kept a late robot out for
/// good: corpus corridor-ring-16), else off where they enter.
std::vector<Agent> repairInstance(const Grid& grid, const std::vector<RepairAgent>& agents,
                                  DistanceCache& distances) {
  std::set<Cell> entries;
  std::set<Cell> ways;
  for (const RepairAgent& a : agents) {
    if (a.from != kNoCell || !grid.passable(a.target)) continue;
    entries.insert(a.target);
    for (const Cell c : shortestWay(grid, a.target, a.then, distances))
      ways.insert(c);
  }
  std::vector<Agent> out = onMapAgents(grid, agents, ways, distances);
  if (out.empty() && ways.size() > entries.size())
    out = onMapAgents(grid, agents, entries, distances);
  return out;
}

}  // namespace

std::optional<std::vector<RepairPath>> solveRepair(const Grid& grid,
                                                   const std::vector<RepairAgent>& agents,
                                                   std::int64_t iterations,
                                                   const Deadline& deadline) {
  DistanceCache distances(grid);
  Instance instance{grid, repairInstance(grid, agents, distances)};
  if (instance.agents.empty()) return std::nullopt;
  // Prioritized planning with restarts is fast and usually enough; LaCAM (complete) where it
  // is not. CBS was no fallback: a ring of corridors with six goals inside, which LaCAM solved
  // in 0.7 ms, took it past 2000 high-level nodes and 17 s.
  PrioritizedOptions pp;
  // Each restart plans every member again: twice the members, but no more than 16 (a repair of
  // 950 robots on Berlin_1_256 is 3 s per attempt, and 1900 attempts stalled a fleet for hours).
  pp.max_restarts = std::min(2 * static_cast<int>(instance.agents.size()), kMaxRepairRestarts);
  // Neither may make the robots rotate: executed by precedence, a rotation never starts, and
  // the same deadlock came back after every repair (corpus doors-7: four robots in a square).
  MultiAgentResult result = planPrioritized(instance, distances, pp, deadline);
  if (!result.solved() || firstRotation(result.paths) >= 0) {
    LacamOptions lacam;
    lacam.anytime = false;
    lacam.rotations = false;
    lacam.max_iterations = iterations;
    result = solveLacam(instance, distances, lacam, deadline).plan;
  }
  if (!result.solved() || !validateSolution(instance, result.paths).valid() ||
      firstRotation(result.paths) >= 0)
    return std::nullopt;
  std::vector<RepairPath> paths;
  for (std::size_t i = 0; i < instance.agents.size(); ++i)
    paths.push_back({instance.agents[i].id, result.paths[i]});
  return paths;
}

}  // namespace mrp::agent
