#include "mrp/validator.hpp"

#include <algorithm>

namespace mrp {

std::vector<Conflict> findConflicts(const std::vector<Path>& paths, int grid_size) {
  std::vector<Conflict> conflicts;
  std::size_t horizon = 0;
  for (const Path& p : paths)
    horizon = std::max(horizon, p.size());
  // Once the longest path has ended every robot stays put, so ticks up to horizon - 1 suffice.
  std::vector<int> occupant(static_cast<std::size_t>(grid_size), -1);
  for (int t = 0; t < static_cast<int>(horizon); ++t) {
    for (std::size_t a = 0; a < paths.size(); ++a) {
      const Cell c = cellAt(paths[a], t);
      if (c < 0 || c >= grid_size) continue;  // reported by the validator as a bad cell
      int& occ = occupant[static_cast<std::size_t>(c)];
      if (occ >= 0) {
        conflicts.push_back({ConflictType::Vertex, static_cast<std::size_t>(occ), a, t, c, c});
      } else {
        occ = static_cast<int>(a);
      }
    }
    for (std::size_t a = 0; a < paths.size(); ++a) {
      const Cell from = cellAt(paths[a], t);
      const Cell to = cellAt(paths[a], t + 1);
      if (from == to || to < 0 || to >= grid_size) continue;
      const int b = occupant[static_cast<std::size_t>(to)];
      if (b > static_cast<int>(a) && cellAt(paths[static_cast<std::size_t>(b)], t + 1) == from) {
        conflicts.push_back({ConflictType::Swap, a, static_cast<std::size_t>(b), t, from, to});
      }
    }
    for (const Path& p : paths) {
      const Cell c = cellAt(p, t);
      if (c >= 0 && c < grid_size) occupant[static_cast<std::size_t>(c)] = -1;
    }
  }
  return conflicts;
}

ValidationReport validateSolution(const Instance& instance, const std::vector<Path>& paths) {
  ValidationReport report;
  const Grid& grid = instance.grid;
  if (paths.size() != instance.agents.size()) {
    report.errors.push_back("expected " + std::to_string(instance.agents.size()) + " paths, got " +
                            std::to_string(paths.size()));
    return report;
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const Agent& agent = instance.agents[i];
    const Path& path = paths[i];
    const std::string who = "robot " + std::to_string(agent.id) + ": ";
    if (path.empty()) {
      report.errors.push_back(who + "empty path");
      report.costs.push_back(0);
      continue;
    }
    if (path.front() != agent.start) report.errors.push_back(who + "does not start at its start");
    if (path.back() != agent.goal) report.errors.push_back(who + "does not end at its goal");
    for (std::size_t t = 0; t < path.size(); ++t) {
      if (!grid.passable(path[t])) {
        report.errors.push_back(who + "blocked or outside cell at tick " + std::to_string(t));
        break;
      }
      if (t > 0 && path[t] != path[t - 1] && !grid.adjacent(path[t - 1], path[t])) {
        report.errors.push_back(who + "jumps between non-adjacent cells at tick " +
                                std::to_string(t));
        break;
      }
    }
    const int cost = pathCost(path);
    report.costs.push_back(cost);
    report.sum_of_costs += cost;
    report.makespan = std::max(report.makespan, cost);
  }
  report.conflicts = findConflicts(paths, grid.size());
  return report;
}

std::string describe(const Conflict& c, const Instance& instance) {
  const auto id = [&](std::size_t i) {
    return i < instance.agents.size() ? std::to_string(instance.agents[i].id) : std::to_string(i);
  };
  const auto at = [&](Cell cell) { return toString(instance.grid.pointOf(cell)); };
  if (c.type == ConflictType::Vertex) {
    return "vertex conflict: robots " + id(c.robot_a) + " and " + id(c.robot_b) + " both at " +
           at(c.cell_a) + " at tick " + std::to_string(c.tick);
  }
  return "swap conflict: robots " + id(c.robot_a) + " and " + id(c.robot_b) + " exchange " +
         at(c.cell_a) + " and " + at(c.cell_b) + " between ticks " + std::to_string(c.tick) +
         " and " + std::to_string(c.tick + 1);
}

}  // namespace mrp
