#include "mrp/prioritized_planner.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "mrp/reservation_table.hpp"

namespace mrp {

PriorityOrder parsePriorityOrder(std::string_view name) {
  if (name == "id") return PriorityOrder::ById;
  if (name == "longest_first") return PriorityOrder::LongestDistanceFirst;
  throw std::invalid_argument("unknown priority order '" + std::string(name) +
                              "' (expected id or longest_first)");
}

const char* toString(PriorityOrder order) {
  return order == PriorityOrder::ById ? "id" : "longest_first";
}

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Solved:
      return "solved";
    case PlanStatus::NoPath:
      return "no_path";
    case PlanStatus::Timeout:
      return "timeout";
  }
  return "unknown";
}

std::vector<std::size_t> priorityOrder(const Instance& instance, DistanceCache& distances,
                                       PriorityOrder order) {
  std::vector<std::size_t> ranks(instance.agents.size());
  std::iota(ranks.begin(), ranks.end(), std::size_t{0});
  const auto& agents = instance.agents;
  if (order == PriorityOrder::ById) {
    std::stable_sort(ranks.begin(), ranks.end(),
                     [&](std::size_t a, std::size_t b) { return agents[a].id < agents[b].id; });
  } else {
    std::vector<int> length(agents.size());
    for (std::size_t i = 0; i < agents.size(); ++i) {
      length[i] = distances.get(agents[i].goal).at(agents[i].start);
    }
    std::stable_sort(ranks.begin(), ranks.end(), [&](std::size_t a, std::size_t b) {
      return length[a] != length[b] ? length[a] > length[b] : agents[a].id < agents[b].id;
    });
  }
  return ranks;
}

MultiAgentResult planPrioritized(const Instance& instance, DistanceCache& distances,
                                 const PrioritizedOptions& options, const Deadline& deadline) {
  const Stopwatch watch;
  MultiAgentResult result;
  result.paths.resize(instance.agents.size());
  ReservationTable table(instance.grid);
  if (options.avoid_lower_priority_starts) {
    // Every start is blocked for ever; each robot releases its own just before it plans, so a
    // robot sees the starts of exactly the robots ranked below it.
    for (const Agent& a : instance.agents)
      table.reserveForever(a.start, 0);
  }
  for (const std::size_t index : priorityOrder(instance, distances, options.order)) {
    const Agent& agent = instance.agents[index];
    if (options.avoid_lower_priority_starts) table.releaseCell(agent.start);
    const SingleAgentResult single =
        planSingleAgent(options.algorithm, table, distances.get(agent.goal),
                        {agent.start, agent.goal, 0}, deadline);
    result.stats += single.stats;
    if (!single.solved()) {
      result.status = single.status;
      result.failure =
          "robot " + std::to_string(agent.id) + ": " +
          (single.status == PlanStatus::Timeout ? "deadline reached"
                                                : "no path around higher-priority robots");
      result.paths.clear();
      result.stats.runtime_s = watch.seconds();
      return result;
    }
    table.reservePath(single.path, 0);
    result.sum_of_costs += single.arrival_tick;
    result.makespan = std::max(result.makespan, single.arrival_tick);
    result.paths[index] = single.path;
  }
  result.status = PlanStatus::Solved;
  result.stats.runtime_s = watch.seconds();
  return result;
}

}  // namespace mrp
