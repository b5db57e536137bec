#include "mrp/auction.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <unordered_set>

#include "mrp/deadline.hpp"

namespace mrp {
namespace {

// Termination. Costs are integers (moves or ticks) and never negative. A trade happens only
// when bid < price, i.e. marginal + eps < saving - eps, so marginal - saving < -2 eps, where
// `saving` is what the seller's route shrinks by and `marginal` what all the other changed
// routes grow by (the buyer's alone for a plain trade; for a swap or chain, every reselling
// buyer's and the last one's). Routes not in the trade are untouched, so the total cost drops
// by more than 2 eps, and by at least 1 since it is an integer. Re-ordering a route only ever
// lowers it. So there are at most initial_cost trades, every round but the last has one, and
// the loop ends after at most initial_cost + 1 rounds (with eps = 0 too; eps > 0 is what keeps
// trades meaningful when costs are estimates).

// One ownership move of a trade: `robot` drops the task at `drop_index` (none: kNone) and
// inserts `task` at `position` of what is left of its route.
struct Move {
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t robot = kNone;
  std::size_t drop_index = kNone;
  Task task;
  std::size_t position = 0;
};

// A bid: the moves the trade makes and what they add to the routes other than the seller's.
struct Bid {
  TaskCost marginal = kInfeasibleTaskCost;
  std::vector<Move> moves;  // moves[0] is the bidder's
};

// The bids for one offered task, resales included. A full robot bids for a task x by dropping
// one of its tasks y, which must then be placed too: what placing y costs is a resale price,
// the cheapest of inserting y at a robot with room (the seller has room once it sold) and of
// another full robot taking y and reselling one of its own. Resale prices are computed hop by
// hop, as the full robots would publish them round by round (distributed Bellman-Ford): after
// h rounds a price covers chains of up to h resales. With capacity 1 and no further resale
// this is the plain swap with the seller.
class OfferBook {
 public:
  OfferBook(const TaskCostModel& model, const std::vector<TaskBundle>& bundles,
            const AuctionOptions& options, std::size_t seller, std::size_t index)
      : model_(model), bundles_(bundles), options_(options), seller_(seller) {
    seller_rest_ = bundles[seller].route();
    seller_rest_.erase(seller_rest_.begin() + static_cast<std::ptrdiff_t>(index));
    seller_rest_cost_ = model.routeCost(bundles[seller].start(), seller_rest_);
    nodes_.push_back({seller, index, bundles[seller].route()[index], {}, 0});
    if (options.capacity == 0) return;  // nobody is ever full: plain trades only
    for (std::size_t r = 0; r < bundles.size(); ++r) {
      if (r == seller || hasRoom(r)) continue;
      for (std::size_t j = 0; j < bundles[r].size(); ++j) {
        Node node{r, j, bundles[r].route()[j], bundles[r].route(), 0};
        node.rest.erase(node.rest.begin() + static_cast<std::ptrdiff_t>(j));
        node.rest_cost = model.routeCost(bundles[r].start(), node.rest);
        nodes_.push_back(std::move(node));
      }
    }
  }

  bool hasRoom(std::size_t r) const {
    const std::size_t size = r == seller_ ? seller_rest_.size() : bundles_[r].size();
    return options_.capacity == 0 || size < options_.capacity;
  }

  // Resale prices with up to `resales` hops, then every robot's bid for the offered task.
  // Returns the bid of each robot (kInfeasibleTaskCost for the seller and for robots that
  // cannot bid) and counts the resale messages.
  std::vector<Bid> bids(std::size_t resales, AuctionMessages& messages) {
    const std::size_t count = nodes_.size();
    // Taking node x by the owner of node y (dropping y): what that robot's route grows by.
    take_.assign(count, std::vector<TaskInsertion>(count));
    // Without further resales only the offered task (x = 0) is ever taken by a full robot.
    const std::size_t takers = resales > 1 ? count : std::min<std::size_t>(count, 1);
    for (std::size_t x = 0; x < takers; ++x) {
      for (std::size_t y = 1; y < count; ++y) {
        if (nodes_[y].robot == nodes_[x].robot) continue;  // a robot moves once per trade
        const TaskCost full = bundles_[nodes_[y].robot].cost();
        TaskInsertion ins = bestInsertion(model_, bundles_[nodes_[y].robot].start(), nodes_[y].rest,
                                          nodes_[x].task);
        if (ins.added_cost < kInfeasibleTaskCost) ins.added_cost += nodes_[y].rest_cost - full;
        take_[x][y] = ins;
      }
    }
    // Placing node y (y >= 1) at a robot with room; never at its own robot, which dropped it.
    std::vector<TaskCost> price(count, kInfeasibleTaskCost);
    terminal_.assign(count, {Move::kNone, {}});
    for (std::size_t y = 1; y < count; ++y) {
      for (std::size_t r = 0; r < bundles_.size(); ++r) {
        if (r == nodes_[y].robot || !hasRoom(r)) continue;
        const TaskInsertion ins = insertAt(r, nodes_[y].task);
        if (ins.added_cost < price[y]) {
          ++messages.resale_bids;  // only a bid below the current price needs sending
          price[y] = ins.added_cost;
          terminal_[y] = {r, ins};
        }
      }
    }
    // next_[h][y]: the node whose robot takes y and resells that node's task, in the cheapest
    // placement of y with up to h further resales (0: y goes to a robot with room).
    messages.resale_offers += count - 1;  // every full robot's tasks get a first price
    next_.assign(1, std::vector<std::size_t>(count, 0));
    prices_.assign(1, price);
    for (std::size_t h = 1; h < resales && count > 1; ++h) {
      std::vector<TaskCost> updated = price;
      std::vector<std::size_t> via = next_.back();
      // One hop of asynchronous distributed Bellman-Ford: a robot sends a resale bid only when
      // it beats the task's current price, and an owner republishes only a changed price.
      for (std::size_t y = 1; y < count; ++y) {
        for (std::size_t z = 1; z < count; ++z) {
          const TaskInsertion& t = take_[y][z];
          if (z == y || t.added_cost >= kInfeasibleTaskCost || price[z] >= kInfeasibleTaskCost)
            continue;
          if (t.added_cost + price[z] < updated[y]) {
            ++messages.resale_bids;
            updated[y] = t.added_cost + price[z];
            via[y] = z;
          }
        }
      }
      std::size_t changed = 0;
      for (std::size_t y = 1; y < count; ++y)
        changed += updated[y] != price[y];
      messages.resale_offers += changed;
      price = std::move(updated);
      next_.push_back(std::move(via));
      prices_.push_back(price);
      if (changed == 0) break;
    }

    std::vector<Bid> result(bundles_.size());
    for (std::size_t r = 0; r < bundles_.size(); ++r) {
      if (r == seller_) continue;
      if (hasRoom(r)) {
        const TaskInsertion ins = insertAt(r, nodes_[0].task);
        result[r].marginal = ins.added_cost;
        result[r].moves = {Move{r, Move::kNone, nodes_[0].task, ins.position}};
        continue;
      }
      if (resales == 0) continue;
      for (std::size_t y = 1; y < count; ++y) {
        if (nodes_[y].robot != r) continue;
        const TaskInsertion& t = take_[0][y];
        if (t.added_cost >= kInfeasibleTaskCost) continue;
        // The cheapest valid chain: the longest prices first, shorter ones if that one is not.
        for (std::size_t h = prices_.size(); h-- > 0;) {
          const TaskCost p = prices_[h][y];
          if (p >= kInfeasibleTaskCost || t.added_cost + p >= result[r].marginal) continue;
          Bid bid{t.added_cost + p, {Move{r, nodes_[y].index, nodes_[0].task, t.position}}};
          if (!appendChain(y, h, bid.moves)) continue;
          result[r] = std::move(bid);
          break;
        }
      }
    }
    return result;
  }

 private:
  struct Node {
    std::size_t robot;
    std::size_t index;  // in the robot's route
    Task task;
    std::vector<Task> rest;  // the robot's route without the task
    TaskCost rest_cost;
  };

  TaskInsertion insertAt(std::size_t r, const Task& task) const {
    return r == seller_ ? bestInsertion(model_, bundles_[r].start(), seller_rest_, task)
                        : bundles_[r].insertion(task);
  }

  // The moves that place node y, following the resale choices from hop h down. False when a
  // robot would move twice (hop-by-hop prices can follow a cycle of resales that is cheaper
  // than any valid chain); the caller then skips that bid.
  bool appendChain(std::size_t y, std::size_t h, std::vector<Move>& moves) const {
    for (;; --h) {
      const std::size_t z = next_[h][y];
      if (z == 0) {
        const auto& [robot, ins] = terminal_[y];
        if (robot == Move::kNone) return false;
        moves.push_back({robot, Move::kNone, nodes_[y].task, ins.position});
        break;
      }
      moves.push_back({nodes_[z].robot, nodes_[z].index, nodes_[y].task, take_[y][z].position});
      y = z;
      if (h == 0) return false;
    }
    for (std::size_t i = 0; i < moves.size(); ++i) {
      for (std::size_t j = i + 1; j < moves.size(); ++j) {
        if (moves[i].robot == moves[j].robot) return false;
      }
    }
    return true;
  }

  const TaskCostModel& model_;
  const std::vector<TaskBundle>& bundles_;
  const AuctionOptions& options_;
  std::size_t seller_;
  std::vector<Task> seller_rest_;
  TaskCost seller_rest_cost_ = 0;
  std::vector<Node> nodes_;  // nodes_[0]: the task on sale; then every task of a full robot
  std::vector<std::vector<TaskInsertion>> take_;
  std::vector<std::pair<std::size_t, TaskInsertion>> terminal_;
  std::vector<std::vector<std::size_t>> next_;
  std::vector<std::vector<TaskCost>> prices_;  // prices_[h][y]: resale price after h hops
};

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

      OfferBook book(model, bundles, options, seller, index);
      const std::size_t resales = options.capacity > 0 ? options.max_resales : 0;
      const std::vector<Bid> bids = book.bids(resales, result.messages);
      Bid best;
      for (std::size_t r = 0; r < n; ++r) {
        if (r == seller || (!book.hasRoom(r) && resales == 0)) continue;  // no bid to send
        ++result.messages.bids;
        const Bid& bid = bids[r];
        if (bid.marginal >= kInfeasibleTaskCost) continue;
        const double offered = static_cast<double>(bid.marginal) + epsilon;
        if (offered >= price) continue;
        ++result.messages.winning_range_bids;
        // Lowest bid wins; on equal bids the lower robot index (robots are scanned upwards).
        if (bid.marginal < best.marginal) best = bid;
      }
      if (best.moves.empty()) continue;

      ++result.trades;
      ++round_trades;
      result.resales += best.moves.size() - 1;
      result.messages.awards += best.moves.size();
      result.messages.accepts += best.moves.size();
      TaskBundle& from = bundles[seller];
      from.removeAt(index);
      // Each robot appears once in a chain, and positions refer to its route after its drop.
      for (const Move& move : best.moves) {
        TaskBundle& to = bundles[move.robot];
        if (move.drop_index != Move::kNone) to.removeAt(move.drop_index);
        to.insert(move.task, move.position);
        const auto it = std::find_if(tasks.begin(), tasks.end(),
                                     [&](const Task& t) { return t.id == move.task.id; });
        result.owner[static_cast<std::size_t>(it - tasks.begin())] = move.robot;
      }
      if (options.reorder_after_trade) {
        for (const Move& move : best.moves)
          bundles[move.robot].reorder();
        from.reorder();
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
