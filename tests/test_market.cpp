// The task market of docs/design.md section 5: route costs and the insertion heuristic, the
// Hungarian reference against brute force, and the auction simulator against the Hungarian optimum.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>

#include "mrp/auction.hpp"
#include "mrp/hungarian.hpp"
#include "mrp/task_sequence.hpp"
#include "random_instances.hpp"

namespace mrp {
namespace {

using CostMatrix = std::vector<std::vector<std::int64_t>>;

std::int64_t bruteForceAssignment(const CostMatrix& cost) {
  const std::size_t rows = cost.size();
  const std::size_t cols = rows == 0 ? 0 : cost[0].size();
  if (rows > cols) {
    CostMatrix t(cols, std::vector<std::int64_t>(rows));
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < cols; ++c)
        t[c][r] = cost[r][c];
    }
    return bruteForceAssignment(t);
  }
  std::vector<std::size_t> perm(cols);
  std::iota(perm.begin(), perm.end(), std::size_t{0});
  std::int64_t best = std::numeric_limits<std::int64_t>::max();
  do {
    std::int64_t sum = 0;
    for (std::size_t r = 0; r < rows; ++r)
      sum += cost[r][perm[r]];
    best = std::min(best, sum);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return rows == 0 ? 0 : best;
}

TEST(Hungarian, MatchesBruteForceOnRandomMatrices) {
  std::mt19937_64 rng(2024);
  std::uniform_int_distribution<std::size_t> size(1, 7);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const std::size_t rows = size(rng);
    const std::size_t cols = i % 3 == 0 ? rows : size(rng);  // square and both rectangular kinds
    // Small ranges give many ties, large ones few; negative costs are allowed too.
    const std::int64_t range = i % 4 == 0 ? 3 : 1000;
    std::uniform_int_distribution<std::int64_t> value(i % 5 == 0 ? -range : 0, range);
    CostMatrix cost(rows, std::vector<std::int64_t>(cols));
    for (auto& row : cost) {
      for (auto& c : row)
        c = value(rng);
    }
    const AssignmentResult result = solveAssignment(cost);
    ASSERT_EQ(result.total_cost, bruteForceAssignment(cost)) << "matrix " << i;
    // The reported pairs are a valid matching of min(rows, cols) pairs and add up to the total.
    std::int64_t sum = 0;
    std::size_t pairs = 0;
    std::vector<bool> column_used(cols, false);
    for (std::size_t r = 0; r < rows; ++r) {
      const std::size_t c = result.column_of_row[r];
      if (c == kUnassigned) continue;
      ASSERT_LT(c, cols);
      ASSERT_FALSE(column_used[c]);
      column_used[c] = true;
      ASSERT_EQ(result.row_of_column[c], r);
      sum += cost[r][c];
      ++pairs;
    }
    ASSERT_EQ(pairs, std::min(rows, cols));
    ASSERT_EQ(sum, result.total_cost);
    ++checked;
  }
  EXPECT_EQ(checked, 300);
}

TEST(Hungarian, EmptyAndRaggedMatrices) {
  EXPECT_EQ(solveAssignment({}).total_cost, 0);
  EXPECT_THROW(solveAssignment({{1, 2}, {3}}), std::invalid_argument);
}

// --- route costs -----------------------------------------------------------------------------

Grid emptyGrid(int w, int h) {
  return Grid(w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w * h), 1));
}

TEST(TaskRoute, CostsOfGoalAndPickupDeliveryTasks) {
  const Grid grid = emptyGrid(10, 10);
  DistanceCache distances(grid);
  const TaskCostModel length(distances);
  const TaskCostModel finish(distances, TaskObjective::FinishTime);
  const Cell start = grid.cellOf({0, 0});
  const Task goal{1, kNoCell, grid.cellOf({3, 0}), 0};
  const Task carry{2, grid.cellOf({3, 4}), grid.cellOf({0, 4}), 20};
  EXPECT_EQ(length.routeCost(start, {}), 0);
  EXPECT_EQ(length.routeCost(start, std::vector<Task>{goal}), 3);
  // start -> goal (3) -> pickup (4) -> delivery (3)
  EXPECT_EQ(length.routeCost(start, std::vector<Task>{goal, carry}), 10);
  // The pickup is released at tick 20: the robot waits there, then needs 3 more moves.
  EXPECT_EQ(finish.routeCost(start, std::vector<Task>{goal, carry}), 23);
  EXPECT_EQ(finish.routeCost(start, std::vector<Task>{carry, goal}), 20 + 3 + 7);
}

/// 5 x 5, split by a wall: column 2 is blocked.
Grid splitGrid() {
  std::vector<std::uint8_t> cells(25, 1);
  for (int y = 0; y < 5; ++y)
    cells[static_cast<std::size_t>(y * 5 + 2)] = 0;
  return Grid(5, 5, cells);
}

TEST(TaskRoute, UnreachableTaskIsInfeasible) {
  const Grid grid = splitGrid();
  DistanceCache distances(grid);
  const TaskCostModel model(distances);
  const Task far{1, kNoCell, grid.cellOf({4, 4}), 0};
  EXPECT_EQ(model.routeCost(grid.cellOf({0, 0}), std::vector<Task>{far}), kInfeasibleTaskCost);
}

TEST(TaskRoute, EachUnreachableTaskSavesItsCostWhenItGoes) {
  // Column 2 is blocked: a robot at (0, 0) reaches (1, 3) in 4 moves, not (4, 4) nor (3, 1).
  // Each task it cannot reach is worth selling, even beside another one: a route infeasible as
  // a whole saved nothing by losing one of two, and the robot kept both for good.
  const Grid grid = splitGrid();
  DistanceCache distances(grid);
  const TaskCostModel model(distances);
  const Cell start = grid.cellOf({0, 0});
  const std::vector<Task> route{{1, kNoCell, grid.cellOf({4, 4}), 0},
                                {2, kNoCell, grid.cellOf({1, 3}), 0},
                                {3, kNoCell, grid.cellOf({3, 1}), 0}};
  EXPECT_EQ(model.routeCost(start, route), 2 * kInfeasibleTaskCost + 4);
  EXPECT_GE(removalSaving(model, start, route, 0), kInfeasibleTaskCost);
  EXPECT_GE(removalSaving(model, start, route, 2), kInfeasibleTaskCost);
  EXPECT_EQ(removalSaving(model, start, route, 1), 4) << "the reachable one saves its moves";
  // Nobody who cannot reach it bids for it.
  EXPECT_GE(bestInsertion(model, start, std::vector<Task>{route[1]}, route[0]).added_cost,
            kInfeasibleTaskCost);
}

std::vector<Cell> freeCells(const Grid& grid) {
  std::vector<Cell> cells;
  for (Cell c = 0; c < grid.size(); ++c) {
    if (grid.passable(c)) cells.push_back(c);
  }
  return cells;
}

/// Tasks on distinct random cells; with `pickups`, every other one is a pickup-and-delivery.
std::vector<Task> randomTasks(const Grid& grid, std::size_t m, bool pickups, int max_release,
                              std::mt19937_64& rng) {
  const std::vector<Cell> cells = freeCells(grid);
  std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
  std::uniform_int_distribution<int> release(0, max_release);
  std::vector<Task> tasks;
  for (std::size_t i = 0; i < m; ++i) {
    Task t;
    t.id = static_cast<TaskId>(100 + 7 * i);  // ids need not be dense
    t.delivery = cells[pick(rng)];
    if (pickups && i % 2 == 1) t.pickup = cells[pick(rng)];
    t.release_tick = release(rng);
    tasks.push_back(t);
  }
  return tasks;
}

TEST(TaskRoute, InsertionAndRemovalAgreeWithBruteForce) {
  std::mt19937_64 rng(5);
  const Grid grid = test::randomGrid(16, 16, 0.2, rng);
  DistanceCache distances(grid);
  const std::vector<Cell> cells = freeCells(grid);
  std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
  for (const TaskObjective objective : {TaskObjective::PathLength, TaskObjective::FinishTime}) {
    const TaskCostModel model(distances, objective);
    for (int i = 0; i < 100; ++i) {
      const Cell start = cells[pick(rng)];
      std::vector<Task> route = randomTasks(grid, static_cast<std::size_t>(i % 6), true, 40, rng);
      const Task extra{1, i % 2 ? cells[pick(rng)] : kNoCell, cells[pick(rng)], i % 50};
      const TaskCost base = model.routeCost(start, route);
      TaskCost best = kInfeasibleTaskCost;
      for (std::size_t pos = 0; pos <= route.size(); ++pos) {
        std::vector<Task> trial = route;
        trial.insert(trial.begin() + static_cast<std::ptrdiff_t>(pos), extra);
        best = std::min(best, model.routeCost(start, trial) - base);
      }
      const TaskInsertion ins = bestInsertion(model, start, route, extra);
      ASSERT_EQ(ins.added_cost, best);
      // Removing the inserted task saves exactly what inserting it added.
      std::vector<Task> with = route;
      with.insert(with.begin() + static_cast<std::ptrdiff_t>(ins.position), extra);
      ASSERT_EQ(removalSaving(model, start, with, ins.position), ins.added_cost);

      TaskBundle bundle(model, start, route);
      bundle.insert(extra, ins.position);
      ASSERT_EQ(bundle.cost(), base + ins.added_cost);
      ASSERT_TRUE(bundle.contains(extra.id));
      const Task removed = bundle.removeAt(bundle.find(extra.id));
      ASSERT_EQ(removed.id, extra.id);
      ASSERT_EQ(bundle.cost(), base);
    }
  }
}

TEST(TaskRoute, OrderingHeuristicIsNeverWorseThanTheGivenOrder) {
  std::mt19937_64 rng(11);
  int strictly_better = 0;
  int cases = 0;
  for (const double density : {0.0, 0.15, 0.3}) {
    const Grid grid = test::randomGrid(20, 20, density, rng);
    DistanceCache distances(grid);
    const std::vector<Cell> cells = freeCells(grid);
    std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
    for (const TaskObjective objective : {TaskObjective::PathLength, TaskObjective::FinishTime}) {
      const TaskCostModel model(distances, objective);
      for (int i = 0; i < 60; ++i) {
        const Cell start = cells[pick(rng)];
        const auto given =
            randomTasks(grid, 1 + static_cast<std::size_t>(i % 8), i % 3 == 0, 60, rng);
        const auto ordered = orderByInsertion(model, start, given);
        ASSERT_EQ(ordered.size(), given.size());
        ASSERT_TRUE(std::is_permutation(ordered.begin(), ordered.end(), given.begin(),
                                        [](const Task& a, const Task& b) { return a.id == b.id; }));
        const TaskCost before = model.routeCost(start, given);
        const TaskCost after = model.routeCost(start, ordered);
        ASSERT_LE(after, before);
        strictly_better += after < before;
        ++cases;
      }
    }
  }
  RecordProperty("cases", cases);
  RecordProperty("strictly_better", strictly_better);
  EXPECT_GT(strictly_better, cases / 4);  // the heuristic does something on random orders
}

// --- the auction -----------------------------------------------------------------------------

struct MarketInstance {
  std::string map;
  Grid grid;
  std::vector<Cell> starts;
  std::vector<Task> tasks;
  std::vector<std::size_t> initial_owner;
};

/// The grids the market is tested on: empty, random obstacles, warehouse, rooms.
Grid marketGrid(int kind, std::mt19937_64& rng, std::string& name) {
  switch (kind % 4) {
    case 0:
      name = "empty";
      return test::randomGrid(12 + static_cast<int>(rng() % 12), 12, 0.0, rng);
    case 1:
      name = "random";
      return test::randomGrid(20, 20, 0.1 + 0.05 * static_cast<double>(rng() % 4), rng);
    case 2:
      name = "warehouse";
      return test::warehouseGrid(3, 6, 5);
    default:
      name = "rooms";
      return test::roomsGrid(3, 3, 5, rng);
  }
}

/// n robots on distinct cells; m tasks; a random initial allocation (a random permutation when
/// m <= n, so each robot starts with at most one task; otherwise each robot at least one).
MarketInstance randomMarket(int kind, std::size_t n, std::size_t m, bool pickups,
                            std::mt19937_64& rng) {
  MarketInstance inst;
  inst.grid = marketGrid(kind, rng, inst.map);
  std::vector<Cell> cells = freeCells(inst.grid);
  std::shuffle(cells.begin(), cells.end(), rng);
  inst.starts.assign(cells.begin(), cells.begin() + static_cast<std::ptrdiff_t>(n));
  inst.tasks = randomTasks(inst.grid, m, pickups, 0, rng);
  std::vector<std::size_t> robots(std::max(n, m));
  for (std::size_t i = 0; i < robots.size(); ++i)
    robots[i] = i % n;
  std::shuffle(robots.begin(), robots.end(), rng);
  inst.initial_owner.assign(robots.begin(), robots.begin() + static_cast<std::ptrdiff_t>(m));
  return inst;
}

/// Every task is owned by exactly one robot, routes and owners agree, nothing is invented, and
/// the reported costs are the routes' costs.
void expectConsistent(const MarketInstance& inst, const AuctionResult& r, DistanceCache& dist,
                      const AuctionOptions& options) {
  const TaskCostModel model(dist, options.objective);
  std::map<TaskId, std::size_t> index_of;
  for (std::size_t k = 0; k < inst.tasks.size(); ++k)
    index_of[inst.tasks[k].id] = k;
  std::vector<int> seen(inst.tasks.size(), 0);
  ASSERT_EQ(r.routes.size(), inst.starts.size());
  TaskCost total = 0;
  for (std::size_t robot = 0; robot < r.routes.size(); ++robot) {
    if (options.capacity > 0) {
      ASSERT_LE(r.routes[robot].size(), options.capacity);
    }
    std::vector<Task> route;
    for (const TaskId id : r.routes[robot]) {
      ASSERT_TRUE(index_of.count(id)) << "unknown task " << id;
      const std::size_t k = index_of[id];
      ++seen[k];
      ASSERT_EQ(r.owner[k], robot);
      route.push_back(inst.tasks[k]);
    }
    const TaskCost cost = model.routeCost(inst.starts[robot], route);
    ASSERT_EQ(cost, r.robot_costs[robot]);
    total += cost;
  }
  for (std::size_t k = 0; k < seen.size(); ++k)
    ASSERT_EQ(seen[k], 1) << "task " << inst.tasks[k].id << " lost or doubled";
  ASSERT_EQ(total, r.total_cost);
  ASSERT_TRUE(r.converged);
  ASSERT_FALSE(r.cost_after_round.empty());
  TaskCost previous = r.initial_cost;
  for (const TaskCost c : r.cost_after_round) {
    ASSERT_LE(c, previous) << "cost rose in a round";
    previous = c;
  }
  ASSERT_EQ(r.cost_after_round.back(), r.total_cost);
  ASSERT_EQ(r.rounds, r.cost_after_round.size());
  ASSERT_EQ(r.messages.awards, r.trades + r.resales);
  ASSERT_EQ(r.messages.accepts, r.trades + r.resales);
  ASSERT_EQ(r.messages.offers, r.rounds * inst.tasks.size());
}

std::int64_t hungarianOptimum(const MarketInstance& inst, const TaskCostModel& model) {
  CostMatrix cost(inst.starts.size(), std::vector<std::int64_t>(inst.tasks.size()));
  for (std::size_t r = 0; r < inst.starts.size(); ++r) {
    for (std::size_t k = 0; k < inst.tasks.size(); ++k)
      cost[r][k] = model.routeCost(inst.starts[r], std::span<const Task>(&inst.tasks[k], 1));
  }
  return solveAssignment(cost).total_cost;
}

constexpr double kEpsilon = 0.25;

struct RatioStats {
  int instances = 0;
  int optimal = 0;
  double ratio_sum = 0.0;
  double worst = 0.0;
  double rounds_sum = 0.0;
  double messages_sum = 0.0;
  void add(const AuctionResult& r, std::int64_t best) {
    const double ratio =
        best == 0 ? 1.0 : static_cast<double>(r.total_cost) / static_cast<double>(best);
    ++instances;
    optimal += r.total_cost == best;
    ratio_sum += ratio;
    worst = std::max(worst, ratio);
    rounds_sum += static_cast<double>(r.rounds);
    messages_sum += static_cast<double>(r.messages.total());
  }
  std::string summary() const {
    std::ostringstream out;
    out << optimal << "/" << instances << " optimal, ratio mean " << ratio_sum / instances
        << " worst " << worst << ", rounds mean " << rounds_sum / instances << ", messages mean "
        << messages_sum / instances;
    return out.str();
  }
};

// The bound is asserted for the market with the Hungarian's own constraint (capacity 1) and
// resale chains. Two variants are only measured: swaps alone (max_resales 1) get stuck in
// local optima above 10 % on a few instances, and unlimited capacity solves another problem
// (a robot may chain several tasks, so it can beat the one-task-per-robot optimum).
TEST(Auction, OneTaskPerRobotIsWithinTenPercentOfTheHungarianOptimum) {
  std::mt19937_64 rng(606);
  std::uniform_int_distribution<std::size_t> team(3, 20);
  RatioStats chains;
  RatioStats swaps;
  RatioStats unlimited;
  AuctionOptions one_each;
  one_each.capacity = 1;
  AuctionOptions swap_only = one_each;
  swap_only.max_resales = 1;
  const AuctionOptions lecture;  // unlimited capacity: the plain single-task trades
  for (int i = 0; i < 240; ++i) {
    const std::size_t n = team(rng);
    // Mostly as many tasks as robots; every sixth instance leaves two robots free.
    const std::size_t m = i % 6 == 5 ? n - 2 : n;
    const MarketInstance inst = randomMarket(i, n, m, i % 5 == 4, rng);
    DistanceCache distances(inst.grid);
    const TaskCostModel model(distances);
    const std::int64_t best = hungarianOptimum(inst, model);
    const AuctionResult r =
        simulateAuction(distances, inst.starts, inst.tasks, inst.initial_owner, kEpsilon, one_each);
    expectConsistent(inst, r, distances, one_each);
    ASSERT_GE(r.total_cost, best) << "below the optimum: the Hungarian or the auction is wrong";
    ASSERT_LE(static_cast<double>(r.total_cost), 1.10 * static_cast<double>(best))
        << inst.map << " N=" << n << " M=" << m << " instance " << i;
    chains.add(r, best);

    const AuctionResult s = simulateAuction(distances, inst.starts, inst.tasks, inst.initial_owner,
                                            kEpsilon, swap_only);
    expectConsistent(inst, s, distances, swap_only);
    swaps.add(s, best);
    const AuctionResult plain =
        simulateAuction(distances, inst.starts, inst.tasks, inst.initial_owner, kEpsilon, lecture);
    expectConsistent(inst, plain, distances, lecture);
    unlimited.add(plain, best);
  }
  RecordProperty("instances", chains.instances);
  RecordProperty("optimal", chains.optimal);
  RecordProperty("mean_ratio", std::to_string(chains.ratio_sum / chains.instances));
  RecordProperty("worst_ratio", std::to_string(chains.worst));
  RecordProperty("mean_rounds", std::to_string(chains.rounds_sum / chains.instances));
  RecordProperty("swap_only_worst_ratio", std::to_string(swaps.worst));
  RecordProperty("unlimited_capacity_mean_ratio",
                 std::to_string(unlimited.ratio_sum / unlimited.instances));
  std::cout << "[ market   ] capacity 1, resale chains: " << chains.summary() << "\n"
            << "[ market   ] capacity 1, swaps only:    " << swaps.summary() << "\n"
            << "[ market   ] unlimited capacity:        " << unlimited.summary() << std::endl;
}

TEST(Auction, MultiTaskInstancesLoseNothingAndNeverRaiseTheCost) {
  std::mt19937_64 rng(77);
  std::uniform_int_distribution<std::size_t> team(3, 15);
  int instances = 0;
  double improvement_sum = 0.0;
  double rounds_sum = 0.0;
  for (int i = 0; i < 80; ++i) {
    const std::size_t n = team(rng);
    const MarketInstance inst = randomMarket(i, n, 3 * n, i % 2 == 1, rng);
    DistanceCache distances(inst.grid);
    AuctionOptions options;
    options.objective = i % 3 == 2 ? TaskObjective::FinishTime : TaskObjective::PathLength;
    options.reorder_after_trade = i % 4 == 1;
    options.capacity = i % 5 == 3 ? 4 : 0;
    const AuctionResult r =
        simulateAuction(distances, inst.starts, inst.tasks, inst.initial_owner, kEpsilon, options);
    expectConsistent(inst, r, distances, options);
    // The initial routes were ordered by the heuristic: never costlier than the given order.
    const TaskCostModel model(distances, options.objective);
    TaskCost given = 0;
    for (std::size_t robot = 0; robot < n; ++robot) {
      std::vector<Task> route;
      for (std::size_t k = 0; k < inst.tasks.size(); ++k) {
        if (inst.initial_owner[k] == robot) route.push_back(inst.tasks[k]);
      }
      given += model.routeCost(inst.starts[robot], route);
    }
    ASSERT_LE(r.initial_cost, given);
    ASSERT_LE(r.total_cost, r.initial_cost);
    improvement_sum += 1.0 - static_cast<double>(r.total_cost) / static_cast<double>(given);
    rounds_sum += static_cast<double>(r.rounds);
    ++instances;
  }
  RecordProperty("instances", instances);
  RecordProperty("mean_cost_reduction", std::to_string(improvement_sum / instances));
  RecordProperty("mean_rounds", std::to_string(rounds_sum / instances));
  std::cout << "[ market   ] M = 3N: " << instances << " instances, cost reduced by "
            << 100.0 * improvement_sum / instances << " % on average, rounds mean "
            << rounds_sum / instances << std::endl;
}

TEST(Auction, TradesFollowTheLectureRule) {
  // One row: robot 0 at x=0, robot 1 at x=9; the task at x=8 starts with robot 0.
  const Grid grid = emptyGrid(10, 1);
  const std::vector<Cell> starts{0, 9};
  const std::vector<Task> tasks{{1, kNoCell, 8, 0}};
  const std::vector<std::size_t> owner{0};
  const AuctionResult r = simulateAuction(grid, starts, tasks, owner, 0.25);
  // Price 8 - 0.25, robot 1 bids 1 + 0.25: it wins in round 1, round 2 has no trade.
  EXPECT_EQ(r.owner[0], 1u);
  EXPECT_EQ(r.total_cost, 1);
  EXPECT_EQ(r.rounds, 2u);
  EXPECT_EQ(r.trades, 1u);
  EXPECT_EQ(r.messages.offers, 2u);
  EXPECT_EQ(r.messages.bids, 2u);
  EXPECT_EQ(r.messages.awards, 1u);
  EXPECT_EQ(r.messages.accepts, 1u);
  // No trade when the gain is not more than 2 epsilon: task at x=5, robots at 0 and 9 (4 vs 5).
  const std::vector<Task> middle{{1, kNoCell, 5, 0}};
  const AuctionResult keep = simulateAuction(grid, starts, middle, owner, 0.5);
  EXPECT_EQ(keep.owner[0], 0u);
  EXPECT_EQ(keep.trades, 0u);
  EXPECT_EQ(keep.rounds, 1u);
}

TEST(Auction, SwapTradeWhenBothRobotsAreFull) {
  // Each robot starts with the other's nearby task; with capacity 1 only a swap helps.
  const Grid grid = emptyGrid(10, 1);
  const std::vector<Cell> starts{0, 9};
  const std::vector<Task> tasks{{1, kNoCell, 1, 0}, {2, kNoCell, 8, 0}};
  const std::vector<std::size_t> owner{1, 0};
  AuctionOptions options;
  options.capacity = 1;
  const AuctionResult r = simulateAuction(grid, starts, tasks, owner, 0.25, options);
  EXPECT_EQ(r.owner, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(r.total_cost, 2);
  EXPECT_EQ(r.trades, 1u);
  EXPECT_EQ(r.resales, 1u);
  options.max_resales = 0;
  const AuctionResult stuck = simulateAuction(grid, starts, tasks, owner, 0.25, options);
  EXPECT_EQ(stuck.trades, 0u);
  EXPECT_EQ(stuck.total_cost, 16);
}

TEST(Auction, IsDeterministicAndRejectsBadInput) {
  std::mt19937_64 rng(3);
  const MarketInstance inst = randomMarket(1, 8, 24, true, rng);
  const AuctionResult a =
      simulateAuction(inst.grid, inst.starts, inst.tasks, inst.initial_owner, kEpsilon);
  const AuctionResult b =
      simulateAuction(inst.grid, inst.starts, inst.tasks, inst.initial_owner, kEpsilon);
  EXPECT_EQ(a.routes, b.routes);
  EXPECT_EQ(a.messages.total(), b.messages.total());

  std::vector<std::size_t> short_owner(inst.initial_owner.begin(), inst.initial_owner.end() - 1);
  EXPECT_THROW(simulateAuction(inst.grid, inst.starts, inst.tasks, short_owner, kEpsilon),
               std::invalid_argument);
  std::vector<std::size_t> bad_owner = inst.initial_owner;
  bad_owner[0] = inst.starts.size();
  EXPECT_THROW(simulateAuction(inst.grid, inst.starts, inst.tasks, bad_owner, kEpsilon),
               std::invalid_argument);
  EXPECT_THROW(simulateAuction(inst.grid, inst.starts, inst.tasks, inst.initial_owner, -1.0),
               std::invalid_argument);
  std::vector<Task> duplicate = inst.tasks;
  duplicate[1].id = duplicate[0].id;
  EXPECT_THROW(simulateAuction(inst.grid, inst.starts, duplicate, inst.initial_owner, kEpsilon),
               std::invalid_argument);
  AuctionOptions one;
  one.capacity = 1;
  EXPECT_THROW(
      simulateAuction(inst.grid, inst.starts, inst.tasks, inst.initial_owner, kEpsilon, one),
      std::invalid_argument);
}

}  // namespace
}  // namespace mrp
