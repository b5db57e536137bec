// solveCbs: the instance's agents into the shared high level (cbs_search.hpp).
#include "mrp/cbs.hpp"

#include <algorithm>

#include "cbs_search.hpp"

namespace mrp {

CbsResult solveCbs(const Instance& instance, DistanceCache& distances, const CbsOptions& options,
                   const Deadline& deadline) {
  const Stopwatch watch;
  CbsResult result;
  std::vector<cbs::AgentInfo> agents;
  for (const Agent& a : instance.agents) {
    const DistanceTable& h = distances.get(a.goal);
    if (!instance.grid.passable(a.start) || !h.reachable(a.start)) {
      result.plan.status = PlanStatus::NoPath;
      result.plan.failure = "robot " + std::to_string(a.id) + ": no path";
      result.stats.runtime_s = watch.seconds();
      result.plan.stats.runtime_s = result.stats.runtime_s;
      return result;
    }
    agents.push_back({a.start, a.goal, &h});
  }
  cbs::Search search(instance.grid, distances, std::move(agents), {}, options, deadline,
                     result.stats);
  cbs::Outcome o = search.run(nullptr);
  MultiAgentResult& plan = result.plan;
  plan.status = o.status;
  result.stats.lower_bound = o.lower_bound;
  if (o.status == PlanStatus::Solved) {
    plan.paths = std::move(o.paths);
    plan.sum_of_costs = o.cost;
    for (const Path& p : plan.paths)
      plan.makespan = std::max(plan.makespan, pathCost(p));
  } else {
    plan.failure = o.status == PlanStatus::Timeout ? "time or node limit reached"
                                                   : "no conflict-free solution";
  }
  result.stats.runtime_s = watch.seconds();
  plan.stats.expansions = result.stats.ll_expanded;
  plan.stats.generated = result.stats.hl_generated;
  plan.stats.runtime_s = result.stats.runtime_s;
  return result;
}

}  // namespace mrp
