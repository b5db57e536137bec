// In-process simulation of the market of docs/design.md section 5 (Likhachev, CMU 16-782, the
// market-based approach; Dias & Stentz's TraderBots is the classic system): start from any
// allocation; in rounds, each owner offers each of its tasks at its removal saving minus
// epsilon, every other robot bids its marginal insertion cost plus epsilon, the lowest bid
// strictly below the price wins and ownership moves (award, accept). Stop after a round without
// a trade. The simulator makes the same decisions, in the same order, as the distributed
// protocol an agent runs over DDS, and counts the messages that protocol would send.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "mrp/distance_table.hpp"
#include "mrp/grid.hpp"
#include "mrp/task.hpp"
#include "mrp/task_sequence.hpp"

namespace mrp {

struct AuctionOptions {
  TaskObjective objective = TaskObjective::PathLength;
  /// Most tasks a robot may hold; 0 is unlimited (the lecture's setting). With capacity 1 and as
  /// many tasks as robots the market searches the same allocations as the Hungarian algorithm.
  std::size_t capacity = 0;
  /// A robot at capacity may still bid for a task by reselling one of its own tasks within the
  /// same trade, to a robot with room (the seller has room once it sold): a swap. With more
  /// than 1, that buyer may resell in turn: a chain of up to this many resales that closes a
  /// cycle of ownership moves (Sandholm's swap and multi-agent contracts, AAAI 1998). 0: a full
  /// robot cannot bid. Unused when capacity is unlimited. Why chains: with capacity 1, swaps
  /// alone stop in local optima up to 33 % above the Hungarian optimum (test_market); an
  /// assignment is optimal exactly when no cyclic exchange lowers its cost, and a chain that
  /// ends at the seller is such a cycle, so with long enough chains the market stops at the
  /// optimum (every one of the 240 test instances).
  std::size_t max_resales = 16;
  /// Order each initial route by the insertion heuristic (orderByInsertion); otherwise a robot
  /// does its initial tasks in the order they are listed.
  bool order_initial_routes = true;
  /// After a trade, buyer and seller re-order their routes (orderByInsertion; never costlier).
  bool reorder_after_trade = false;
  /// Safety stop; the auction terminates on its own (see auction.cpp), this only bounds time.
  std::size_t max_rounds = 1'000'000;
};

/// Messages the distributed protocol sends (one DDS sample each).
struct AuctionMessages {
  std::size_t offers = 0;  // one per task per round, from its owner
  std::size_t bids = 0;    // every other eligible robot answers every offer (the lecture's rule)
  /// The bids that beat the offer's price: all a robot needs to send if losing bids stay silent.
  std::size_t winning_range_bids = 0;
  /// Resale prices the full robots publish (each of their tasks, then again whenever it
  /// changes) and the resale bids that lowered one: what swap and chain bids cost in messages,
  /// counted as an asynchronous distributed Bellman-Ford sends them.
  std::size_t resale_offers = 0;
  std::size_t resale_bids = 0;
  std::size_t awards = 0;   // seller to winner, and one per resale in the chain
  std::size_t accepts = 0;  // winner to seller; ownership moves here
  std::size_t total() const {
    return offers + bids + resale_offers + resale_bids + awards + accepts;
  }
};

struct AuctionResult {
  /// owner[k]: robot index owning tasks[k] at the end.
  std::vector<std::size_t> owner;
  /// Task ids per robot, in the order the robot does them.
  std::vector<std::vector<TaskId>> routes;
  std::vector<TaskCost> robot_costs;
  TaskCost initial_cost = 0;  // after ordering the initial routes
  TaskCost total_cost = 0;
  /// Total cost after each round (the last round is the one without a trade).
  std::vector<TaskCost> cost_after_round;
  std::size_t rounds = 0;   // including the final round without a trade
  std::size_t trades = 0;   // auctions that sold their task
  std::size_t resales = 0;  // further ownership moves inside those trades (swaps and chains)
  AuctionMessages messages;
  bool converged = false;  // false only if max_rounds stopped it
  double runtime_s = 0.0;
};

/// Runs the auction. starts[r] is robot r's cell; initial_owner[k] the robot that owns tasks[k]
/// first. Throws std::invalid_argument on mismatched sizes, an unknown owner, duplicate task
/// ids, a negative epsilon or an initial allocation over capacity.
AuctionResult simulateAuction(DistanceCache& distances, std::span<const Cell> starts,
                              std::span<const Task> tasks,
                              std::span<const std::size_t> initial_owner, double epsilon,
                              const AuctionOptions& options = {});
/// Same, with distance tables of its own (their BFS time is then part of runtime_s).
AuctionResult simulateAuction(const Grid& grid, std::span<const Cell> starts,
                              std::span<const Task> tasks,
                              std::span<const std::size_t> initial_owner, double epsilon,
                              const AuctionOptions& options = {});

}  // namespace mrp
