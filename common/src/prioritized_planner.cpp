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

namespace {

struct Attempt {
  bool solved = false;
  std::size_t failed_rank = 0;  // rank of the robot that found no path
  PlanStatus status = PlanStatus::NoPath;
};

/// One pass of prioritized planning in the given order; paths and stats go into result.
Attempt planInOrder(const Instance& instance, DistanceCache& distances,
                    const PrioritizedOptions& options, const std::vector<std::size_t>& order,
                    const Deadline& deadline, MultiAgentResult& result) {
  ReservationTable table(instance.grid);
  if (options.avoid_lower_priority_starts) {
    // Every start is blocked for ever; each robot releases its own just before it plans, so a
    // robot sees the starts of exactly the robots ranked below it.
    for (const Agent& a : instance.agents)
      table.reserveForever(a.start, 0);
  }
  result.sum_of_costs = 0;
  result.makespan = 0;
  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    const std::size_t index = order[rank];
    const Agent& agent = instance.agents[index];
    if (options.avoid_lower_priority_starts) table.releaseCell(agent.start);
    const SingleAgentResult single =
        planSingleAgent(options.algorithm, table, distances.get(agent.goal),
                        {agent.start, agent.goal, 0}, deadline);
    result.stats += single.stats;
    if (!single.solved()) return {false, rank, single.status};
    table.reservePath(single.path, 0);
    result.sum_of_costs += single.arrival_tick;
    result.makespan = std::max(result.makespan, single.arrival_tick);
    result.paths[index] = single.path;
  }
  return {true, 0, PlanStatus::Solved};
}

}  // namespace

MultiAgentResult planPrioritized(const Instance& instance, DistanceCache& distances,
                                 const PrioritizedOptions& options, const Deadline& deadline) {
  const Stopwatch watch;
  MultiAgentResult result;
  result.paths.resize(instance.agents.size());
  std::vector<std::size_t> order = priorityOrder(instance, distances, options.order);
  for (int attempt = 0;; ++attempt) {
    const Attempt outcome = planInOrder(instance, distances, options, order, deadline, result);
    result.restarts = attempt;
    if (outcome.solved) {
      result.status = PlanStatus::Solved;
      break;
    }
    const Agent& failed = instance.agents[order[outcome.failed_rank]];
    if (outcome.status == PlanStatus::NoPath && attempt < options.max_restarts &&
        !deadline.expired()) {
      // Priority boosting: the robot that found no way through goes first next time.
      std::rotate(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(outcome.failed_rank),
                  order.begin() + static_cast<std::ptrdiff_t>(outcome.failed_rank) + 1);
      continue;
    }
    result.status = outcome.status;
    result.failure =
        "robot " + std::to_string(failed.id) + ": " +
        (outcome.status == PlanStatus::Timeout ? "deadline reached"
                                               : "no path around higher-priority robots");
    if (attempt > 0) result.failure += " (after " + std::to_string(attempt) + " restarts)";
    result.paths.clear();
    result.sum_of_costs = 0;
    result.makespan = 0;
    break;
  }
  result.stats.runtime_s = watch.seconds();
  return result;
}

}  // namespace mrp
