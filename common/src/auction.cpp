#include "mrp/auction.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <unordered_set>

#include "mrp/deadline.hpp"

namespace mrp {
namespace {

// Termination. Costs are integers (moves or ticks) and never negative. A trade happens only
// when bid < price, i.e. marginal + eps < saving - eps, so marginal - saving < -2 eps: the
// buyer's route grows by `marginal`, the seller's shrinks by `saving` (for a swap, `marginal`
// is what both routes grow by when the returned task is inserted, and the inequality is the
// same), every other route is untouched, and so the total cost drops by more than 2 eps, and by
// at least 1 since it is an integer. Re-ordering a route only ever lowers it. So there are at
// most initial_cost trades, every round but the last has one, and the loop ends after at most
// initial_cost + 1 rounds (with eps = 0 too; eps > 0 is what keeps trades meaningful when
// costs are estimates).

struct Bid {
  std::size_t robot = kNoRobot;
  TaskCost marginal = kInfeasibleTaskCost;  // what the trade adds to all changed routes
  std::size_t buyer_position = 0;           // where the task goes in the buyer's route
  bool swap = false;
  std::size_t returned_index = 0;     // swap: index in the buyer's route of the task handed back
  std::size_t returned_position = 0;  // swap: where it goes in the seller's route
  static constexpr std::size_t kNoRobot = static_cast<std::size_t>(-1);
};

// The best swap bid of a full robot for `task`: hand back one of its own tasks to the seller.
Bid swapBid(const TaskCostModel& model, const TaskBundle& buyer, const TaskBundle& seller,
            std::size_t seller_index, const Task& task) {
  std::vector<Task> seller_rest = seller.route();
  seller_rest.erase(seller_rest.begin() + static_cast<std::ptrdiff_t>(seller_index));
  Bid best;
  for (std::size_t j = 0; j < buyer.size(); ++j) {
    std::vector<Task> buyer_rest = buyer.route();
    buyer_rest.erase(buyer_rest.begin() + static_cast<std::ptrdiff_t>(j));
    const TaskInsertion in_buyer = bestInsertion(model, buyer.start(), buyer_rest, task);
    const TaskInsertion in_seller =
        bestInsertion(model, seller.start(), seller_rest, buyer.route()[j]);
    const TaskCost marginal = model.routeCost(buyer.start(), buyer_rest) + in_buyer.added_cost -
                              buyer.cost() + in_seller.added_cost;
    if (marginal < best.marginal) {
      best.marginal = marginal;
      best.buyer_position = in_buyer.position;
      best.swap = true;
      best.returned_index = j;
      best.returned_position = in_seller.position;
    }
  }
  return best;
}

void validate(std::span<const Cell> starts, std::span<const Task> tasks,
              std::span<const std::size_t> initial_owner, double epsilon,
              const AuctionOptions& options) {
  if (initial_owner.size() != tasks.size())
    throw std::invalid_argument("simulateAuction: one initial owner per task is needed");
  if (!(epsilon >= 0.0)) throw std::invalid_argument("simulateAuction: epsilon must be >= 0");
  std::unordered_set<TaskId> ids;
  std::vector<std::size_t> load(starts.size(), 0);
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    if (!ids.insert(tasks[k].id).second)
      throw std::invalid_argument("simulateAuction: duplicate task id " +
                                  std::to_string(tasks[k].id));
    if (initial_owner[k] >= starts.size())
      throw std::invalid_argument("simulateAuction: task " + std::to_string(tasks[k].id) +
                                  " has an unknown initial owner");
    if (options.capacity > 0 && ++load[initial_owner[k]] > options.capacity)
      throw std::invalid_argument("simulateAuction: initial allocation exceeds capacity");
  }
}

TaskCost totalCost(const std::vector<TaskBundle>& bundles) {
  TaskCost sum = 0;
  for (const TaskBundle& b : bundles)
    sum += b.cost();
  return sum;
}

}  // namespace

AuctionResult simulateAuction(DistanceCache& distances, std::span<const Cell> starts,
                              std::span<const Task> tasks,
                              std::span<const std::size_t> initial_owner, double epsilon,
                              const AuctionOptions& options) {
  const Stopwatch clock;
  validate(starts, tasks, initial_owner, epsilon, options);
  const TaskCostModel model(distances, options.objective);
  const std::size_t n = starts.size();

  std::vector<std::vector<Task>> initial(n);
  for (std::size_t k = 0; k < tasks.size(); ++k)
    initial[initial_owner[k]].push_back(tasks[k]);
  std::vector<TaskBundle> bundles;
  bundles.reserve(n);
  for (std::size_t r = 0; r < n; ++r) {
    bundles.emplace_back(model, starts[r], std::move(initial[r]));
    if (options.order_initial_routes) bundles.back().reorder();
  }

  AuctionResult result;
  result.owner.assign(initial_owner.begin(), initial_owner.end());
  result.initial_cost = totalCost(bundles);
  // Auctions run one task at a time in task-id order, the order in which the distributed
  // protocol passes the auctioneer turn, so both make the same trades.
  std::vector<std::size_t> order(tasks.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return tasks[a].id < tasks[b].id; });
  const bool bounded = options.capacity > 0;

  while (result.rounds < options.max_rounds) {
    ++result.rounds;
    std::size_t round_trades = 0;
    for (const std::size_t k : order) {
      const Task& task = tasks[k];
      const std::size_t seller = result.owner[k];
      const std::size_t index = bundles[seller].find(task.id);
      const TaskCost saving = bundles[seller].removalSaving(index);
      const double price = static_cast<double>(saving) - epsilon;
      ++result.messages.offers;

      Bid best;
      for (std::size_t r = 0; r < n; ++r) {
        if (r == seller) continue;
        Bid bid;
        if (!bounded || bundles[r].size() < options.capacity) {
          const TaskInsertion ins = bundles[r].insertion(task);
          bid.marginal = ins.added_cost;
          bid.buyer_position = ins.position;
        } else if (options.swap_trades) {
          bid = swapBid(model, bundles[r], bundles[seller], index, task);
        } else {
          continue;  // full and may not swap: nothing to bid
        }
        bid.robot = r;
        ++result.messages.bids;
        if (bid.marginal >= kInfeasibleTaskCost) continue;
        const double offered = static_cast<double>(bid.marginal) + epsilon;
        if (offered >= price) continue;
        ++result.messages.winning_range_bids;
        // Lowest bid wins; on equal bids the lower robot index (robots are scanned upwards).
        if (bid.marginal < best.marginal) best = bid;
      }
      if (best.robot == Bid::kNoRobot) continue;

      ++result.messages.awards;
      ++result.messages.accepts;
      ++result.trades;
      ++round_trades;
      TaskBundle& from = bundles[seller];
      TaskBundle& to = bundles[best.robot];
      from.removeAt(index);
      if (best.swap) {
        const Task returned = to.removeAt(best.returned_index);
        from.insert(returned, best.returned_position);
        const auto it = std::find_if(tasks.begin(), tasks.end(),
                                     [&](const Task& t) { return t.id == returned.id; });
        result.owner[static_cast<std::size_t>(it - tasks.begin())] = seller;
        ++result.swaps;
      }
      to.insert(task, best.buyer_position);
      result.owner[k] = best.robot;
      if (options.reorder_after_trade) {
        from.reorder();
        to.reorder();
      }
    }
    result.cost_after_round.push_back(totalCost(bundles));
    if (round_trades == 0) {
      result.converged = true;
      break;
    }
  }

  result.routes.resize(n);
  result.robot_costs.resize(n);
  for (std::size_t r = 0; r < n; ++r) {
    for (const Task& t : bundles[r].route())
      result.routes[r].push_back(t.id);
    result.robot_costs[r] = bundles[r].cost();
  }
  result.total_cost = totalCost(bundles);
  result.runtime_s = clock.seconds();
  return result;
}

AuctionResult simulateAuction(const Grid& grid, std::span<const Cell> starts,
                              std::span<const Task> tasks,
                              std::span<const std::size_t> initial_owner, double epsilon,
                              const AuctionOptions& options) {
  DistanceCache distances(grid);
  return simulateAuction(distances, starts, tasks, initial_owner, epsilon, options);
}

}  // namespace mrp
