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

std::string wellFormedViolation(const Instance& instance) {
  const Grid& grid = instance.grid;
  std::vector<int> endpoint(static_cast<std::size_t>(grid.size()), -1);  // robot index, or -1
  const auto& agents = instance.agents;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (const Cell c : {agents[i].start, agents[i].goal}) {
      int& e = endpoint[static_cast<std::size_t>(c)];
      if (e >= 0 && e != static_cast<int>(i)) {
        return "robot " + std::to_string(agents[i].id) + " and robot " +
               std::to_string(agents[static_cast<std::size_t>(e)].id) + " share the cell " +
               toString(grid.pointOf(c)) + " as start or goal";
      }
      e = static_cast<int>(i);
    }
  }
  // One breadth-first search per robot through the cells that are nobody else's endpoint.
  std::vector<std::uint32_t> seen(static_cast<std::size_t>(grid.size()), 0);
  std::vector<Cell> queue;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const auto stamp = static_cast<std::uint32_t>(i + 1);
    queue.assign(1, agents[i].start);
    seen[static_cast<std::size_t>(agents[i].start)] = stamp;
    bool reached = agents[i].start == agents[i].goal;
    for (std::size_t head = 0; head < queue.size() && !reached; ++head) {
      for (const Cell n : grid.neighbours(queue[head])) {
        const auto k = static_cast<std::size_t>(n);
        if (seen[k] == stamp || (endpoint[k] >= 0 && endpoint[k] != static_cast<int>(i))) continue;
        seen[k] = stamp;
        reached = reached || n == agents[i].goal;
        queue.push_back(n);
      }
    }
    if (!reached) {
      return "robot " + std::to_string(agents[i].id) +
             " cannot reach its goal without entering another robot's start or goal";
    }
  }
  return "";
}

namespace {

/// Prioritized planning with restarts in `order`; the result's paths and status.
void planWithRestarts(const Instance& instance, DistanceCache& distances,
                      const PrioritizedOptions& options, std::vector<std::size_t> order,
                      const Deadline& deadline, MultiAgentResult& result) {
  result.paths.assign(instance.agents.size(), {});
  for (int attempt = 0;; ++attempt) {
    const Attempt outcome = planInOrder(instance, distances, options, order, deadline, result);
    result.restarts = attempt;
    if (outcome.solved) {
      result.status = PlanStatus::Solved;
      result.failure.clear();
      return;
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
    return;
  }
}

}  // namespace

MultiAgentResult planPrioritized(const Instance& instance, DistanceCache& distances,
                                 const PrioritizedOptions& options, const Deadline& deadline) {
  const Stopwatch watch;
  MultiAgentResult result;
  const std::vector<std::size_t> order = priorityOrder(instance, distances, options.order);
  std::string not_well_formed;
  if (options.avoid_lower_priority_starts) {
    not_well_formed = wellFormedViolation(instance);
    if (!not_well_formed.empty()) {
      result.warnings.push_back("not well-formed, so RPP guarantees nothing: " + not_well_formed);
    }
  }
  planWithRestarts(instance, distances, options, order, deadline, result);
  if (!result.solved() && !not_well_formed.empty() && options.rpp_fallback &&
      result.status != PlanStatus::Timeout && !deadline.expired()) {
    const std::string rpp_failure = result.failure;
    PrioritizedOptions plain = options;
    plain.avoid_lower_priority_starts = false;
    planWithRestarts(instance, distances, plain, order, deadline, result);  // stats add up
    result.warnings.push_back("RPP failed (" + rpp_failure + "); planned with plain ordering");
  }
  result.stats.runtime_s = watch.seconds();
  return result;
}

}  // namespace mrp
