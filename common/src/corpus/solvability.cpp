#include "mrp/corpus/solvability.hpp"

#include <algorithm>
#include <numeric>

#include "mrp/cbs.hpp"

namespace mrp::corpus {

// Tarjan's articulation points by an iterative depth-first search.
bool everyArrangementReachable(const Grid& grid, std::size_t robots) {
  const int free = grid.passableCount();
  if (free < 3 || static_cast<std::size_t>(free) < robots + 2) return false;
  std::vector<int> order(static_cast<std::size_t>(grid.size()), -1);
  std::vector<int> low(order.size(), -1);
  Cell root = kNoCell;
  bool branches = false;  // some cell has three neighbours or more: not a cycle
  for (Cell c = 0; c < grid.size(); ++c) {
    if (!grid.passable(c)) continue;
    if (root == kNoCell) root = c;
    branches = branches || grid.neighbours(c).size() >= 3;
  }
  struct Frame {
    Cell cell;
    Cell parent;
    std::size_t next = 0;
  };
  std::vector<Frame> stack{{root, kNoCell}};
  int visited = 0;
  int root_children = 0;
  order[static_cast<std::size_t>(root)] = low[static_cast<std::size_t>(root)] = visited++;
  while (!stack.empty()) {
    Frame& f = stack.back();
    const auto at = static_cast<std::size_t>(f.cell);
    if (f.next < grid.neighbours(f.cell).size()) {
      const Cell n = grid.neighbours(f.cell)[f.next++];
      const auto ni = static_cast<std::size_t>(n);
      if (order[ni] < 0) {
        order[ni] = low[ni] = visited++;
        root_children += f.cell == root;
        stack.push_back({n, f.cell});
      } else if (n != f.parent) {
        low[at] = std::min(low[at], order[ni]);
      }
      continue;
    }
    const Frame done = f;
    stack.pop_back();
    if (stack.empty()) break;
    const auto parent = static_cast<std::size_t>(stack.back().cell);
    low[parent] = std::min(low[parent], low[static_cast<std::size_t>(done.cell)]);
    // A cell (other than the root) is a cut cell if a child's subtree reaches no higher.
    if (stack.back().cell != root && low[static_cast<std::size_t>(done.cell)] >= order[parent])
      return false;
  }
  return visited == free && root_children == 1 && branches;
}

namespace {

struct SearchOutcome {
  Solvability verdict = Solvability::Unknown;
  std::int64_t sum_of_costs = -1;
  int makespan = -1;
  std::int64_t lower_bound = -1;
};

/// CBS (w = 1) or ECBS (w > 1) within the options' budget.
SearchOutcome search(const Grid& grid, std::vector<Agent> agents, double w,
                     const SolvabilityOptions& options, int& searches) {
  ++searches;
  const Instance instance{grid, std::move(agents)};
  DistanceCache distances(instance.grid);
  CbsOptions cbs = w > 1.0 ? CbsOptions::ecbs(w) : CbsOptions{};
  cbs.max_hl_nodes = options.max_hl_nodes;
  const Deadline deadline =
      options.max_seconds > 0 ? Deadline::inSeconds(options.max_seconds) : Deadline::never();
  const CbsResult r = solveCbs(instance, distances, cbs, deadline);
  SearchOutcome out;
  out.lower_bound = r.stats.lower_bound;
  if (r.plan.solved()) {
    out.verdict = Solvability::Solvable;
    out.sum_of_costs = r.plan.sum_of_costs;
    out.makespan = r.plan.makespan;
  } else if (r.plan.status == PlanStatus::NoPath) {
    out.verdict = Solvability::Unsolvable;
  }
  return out;
}

/// ECBS for a plan, then CBS for the optimum: the report's plan, bounds and verdict.
SolvabilityReport solveGoals(const Instance& instance, const SolvabilityOptions& options,
                             const std::string& what) {
  SolvabilityReport report;
  const SearchOutcome any =
      search(instance.grid, instance.agents, options.suboptimality, options, report.searches);
  report.verdict = any.verdict;
  report.lower_bound = any.lower_bound;
  if (any.verdict == Solvability::Unsolvable) {
    report.reason = "ECBS on " + what + ": no conflict-free solution";
    return report;
  }
  const SearchOutcome best = search(instance.grid, instance.agents, 1.0, options, report.searches);
  report.lower_bound = std::max(report.lower_bound, best.lower_bound);
  if (best.verdict == Solvability::Solvable) {
    report.verdict = best.verdict;
    report.optimal = true;
    report.sum_of_costs = best.sum_of_costs;
    report.makespan = best.makespan;
    report.reason = "CBS solved " + what;
  } else if (any.verdict == Solvability::Solvable) {
    report.sum_of_costs = any.sum_of_costs;
    report.makespan = any.makespan;
    report.reason = "ECBS solved " + what + ", CBS reached its budget before the optimum";
  } else if (best.verdict == Solvability::Unsolvable) {
    report.verdict = best.verdict;
    report.reason = "CBS on " + what + ": no conflict-free solution";
  } else if (everyArrangementReachable(instance.grid, instance.agents.size())) {
    report.verdict = Solvability::Solvable;
    report.reason =
        "the map is 2-connected, not a cycle, with 2 free cells or more besides the robots "
        "(ECBS and CBS reached their budget)";
  } else {
    report.reason = "ECBS and CBS on " + what + ": node budget or deadline reached";
  }
  return report;
}

/// Whether robot `r` can go from the parked fleet to `cell` while the others stay parked (they
/// may step aside and come back).
Solvability reachesFromParking(const Grid& grid, const std::vector<Agent>& parked, std::size_t r,
                               Cell cell, const SolvabilityOptions& options, int& searches) {
  if (parked[r].goal == cell) return Solvability::Solvable;
  for (std::size_t q = 0; q < parked.size(); ++q)
    if (q != r && parked[q].goal == cell) return Solvability::Unsolvable;  // two robots, one goal
  std::vector<Agent> agents = parked;
  agents[r].goal = cell;
  return search(grid, std::move(agents), options.suboptimality, options, searches).verdict;
}

/// Condition (2) of checkSolvable for one task: some robot serves all its cells.
Solvability taskServable(const Grid& grid, const std::vector<Agent>& parked, const TaskSpec& task,
                         const SolvabilityOptions& options, int& searches) {
  std::vector<Cell> cells;
  if (task.pickup) cells.push_back(grid.cellOf(*task.pickup));
  cells.push_back(grid.cellOf(task.goal));
  // The nearest robots first: they are the likeliest to get there.
  const DistanceTable to_first(grid, cells.front());
  std::vector<std::size_t> order(parked.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return to_first.at(parked[a].goal) < to_first.at(parked[b].goal);
  });
  bool unknown = false;
  for (const std::size_t r : order) {
    Solvability robot = Solvability::Solvable;
    for (const Cell c : cells) {
      robot = reachesFromParking(grid, parked, r, c, options, searches);
      if (robot != Solvability::Solvable) break;
    }
    if (robot == Solvability::Solvable) return robot;
    unknown = unknown || robot == Solvability::Unknown;
  }
  return unknown ? Solvability::Unknown : Solvability::Unsolvable;
}

}  // namespace

const char* toString(Solvability s) {
  switch (s) {
    case Solvability::Solvable:
      return "solvable";
    case Solvability::Unsolvable:
      return "unsolvable";
    case Solvability::Unknown:
      break;
  }
  return "unknown";
}

SolvabilityReport checkSolvable(const Scenario& scenario, const SolvabilityOptions& options) {
  const Instance instance = scenario.instance();
  SolvabilityReport report = solveGoals(
      instance, options, scenario.tasks.empty() ? "starts -> goals" : "starts -> parking cells");
  if (report.verdict != Solvability::Solvable || scenario.tasks.empty()) return report;
  // Then the fleet can reach every arrangement, so every task too (its cells are free cells).
  if (everyArrangementReachable(instance.grid, instance.agents.size())) {
    report.reason +=
        ", and every task: the map is 2-connected, not a cycle, with 2 free cells or "
        "more besides the robots";
    return report;
  }
  std::vector<Agent> parked = instance.agents;
  for (Agent& a : parked)
    a.start = a.goal;
  bool unknown = false;
  for (const TaskSpec& task : scenario.tasks) {
    const Solvability t = taskServable(instance.grid, parked, task, options, report.searches);
    if (t == Solvability::Unsolvable) {
      report.verdict = t;
      report.reason = "task " + std::to_string(task.id) + ": no robot reaches " +
                      toString(task.pickup.value_or(task.goal)) +
                      (task.pickup ? " and " + toString(task.goal) : "") + " from the parked fleet";
      return report;
    }
    if (t == Solvability::Unknown && !unknown) {
      unknown = true;
      report.verdict = t;
      report.reason = "task " + std::to_string(task.id) + ": node budget or deadline reached";
    }
  }
  if (!unknown) report.reason += ", and every task from the parked fleet";
  return report;
}

}  // namespace mrp::corpus
