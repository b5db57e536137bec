// PIBT, SUO and LaCAM*: successors are legal joint moves, every plan passes the validator, and
// LaCAM* run to exhaustion is optimal for its cost (the sum of loss) against joint A* as the
// oracle, with CBS as the oracle for the sum of costs it reports.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "mrp/cbs.hpp"
#include "mrp/joint_astar.hpp"
#include "mrp/lacam.hpp"
#include "mrp/movingai.hpp"
#include "mrp/pibt.hpp"
#include "mrp/rotation.hpp"
#include "mrp/space_utilization.hpp"
#include "mrp/validator.hpp"
#include "plan_check.hpp"
#include "random_instances.hpp"

namespace mrp {
namespace {

std::string check(const Instance& instance, const MultiAgentResult& r) {
  return test::planError(instance, r);
}

std::vector<const DistanceTable*> goalTables(const Instance& instance, DistanceCache& d) {
  std::vector<const DistanceTable*> out;
  for (const Agent& a : instance.agents)
    out.push_back(&d.get(a.goal));
  return out;
}

/// Empty if `next` is a legal joint move from `from` that keeps the given constraints.
std::string legalMove(const Grid& grid, const Config& from, const Config& next,
                      const Config& constraints) {
  std::set<Cell> cells;
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (next[i] != from[i] && !grid.adjacent(from[i], next[i])) return "not a move";
    if (!cells.insert(next[i]).second) return "two agents in one cell";
    if (constraints[i] != kNoCell && constraints[i] != next[i]) return "constraint broken";
    for (std::size_t j = 0; j < i; ++j) {
      if (next[i] == from[j] && next[j] == from[i] && next[i] != from[i]) return "swap";
    }
  }
  return "";
}

TEST(Pibt, SuccessorsAreLegalJointMovesThatKeepTheConstraints) {
  std::mt19937_64 rng(5);
  int succeeded = 0;
  int tried = 0;
  for (int iter = 0; iter < 300; ++iter) {
    const Grid grid = test::randomGrid(8 + iter % 9, 8, 0.2, rng);
    std::uniform_int_distribution<std::size_t> agents(2, 20);
    const Instance instance = test::randomInstance(grid, agents(rng), rng);
    DistanceCache d(grid);
    Pibt pibt(grid, goalTables(instance, d), static_cast<std::uint64_t>(iter), iter % 2 == 0);
    Config from;
    for (const Agent& a : instance.agents)
      from.push_back(a.start);
    std::vector<int> order(from.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    // Some agents fixed to a random move of theirs, as LaCAM's low level does.
    Config constraints(from.size(), kNoCell);
    for (std::size_t i = 0; i < from.size(); ++i) {
      if (rng() % 4 != 0) continue;
      std::vector<Cell> moves(grid.neighbours(from[i]).begin(), grid.neighbours(from[i]).end());
      moves.push_back(from[i]);
      constraints[i] = moves[rng() % moves.size()];
    }
    Config next = constraints;
    ++tried;
    if (!pibt.next(from, next, order)) continue;
    ++succeeded;
    EXPECT_EQ(legalMove(grid, from, next, constraints), "") << "iter " << iter;
  }
  EXPECT_GE(succeeded, tried / 3);  // random constraints often clash; most still succeed
}

TEST(Pibt, ClashingConstraintsFail) {
  std::mt19937_64 rng(1);
  const Grid grid = test::randomGrid(5, 1, 0.0, rng);
  DistanceTable to0(grid, 0);
  DistanceTable to4(grid, 4);
  Pibt pibt(grid, {&to4, &to0}, 1);
  const Config from{1, 2};
  Config same{2, 2};  // both into cell 2
  EXPECT_FALSE(pibt.next(from, same, {0, 1}));
  Config swap{2, 1};  // through each other
  EXPECT_FALSE(pibt.next(from, swap, {0, 1}));
  Config free{kNoCell, kNoCell};  // agent 0 right, agent 1 left: they face each other
  const bool ok = pibt.next(from, free, {0, 1});
  if (ok) {
    EXPECT_EQ(legalMove(grid, from, free, {kNoCell, kNoCell}), "");
  }
}

TEST(SpaceUtilization, PathsRunFromStartToGoalWithinTheMargin) {
  const Grid grid = test::warehouseGrid(4, 3, 5);
  std::mt19937_64 rng(9);
  const Instance instance = test::randomInstance(grid, 40, rng);
  DistanceCache d(grid);
  const auto tables = goalTables(instance, d);
  const int margin = 4;
  const SpaceUtilization suo(instance, tables, margin, 3, Deadline::never());
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    const Agent& a = instance.agents[i];
    Cell at = a.start;
    int length = 0;
    while (at != a.goal) {
      const Cell next = suo.next(static_cast<int>(i), at);
      ASSERT_NE(next, kNoCell) << "agent " << i << " path breaks at " << at;
      ASSERT_TRUE(grid.adjacent(at, next));
      at = next;
      ASSERT_LE(++length, tables[i]->at(a.start) + margin) << "agent " << i;
    }
  }
  EXPECT_GE(suo.rounds(), 1);
}

TEST(Lacam, FirstSolutionsAreValidOnDenseInstances) {
  std::mt19937_64 rng(21);
  const Grid warehouse = test::warehouseGrid(5, 4, 6);
  const Grid random16 =
      loadMovingAiMap(std::string(MRP_SOURCE_DIR) + "/scenarios/maps/random-16-16.map");
  int solved = 0;
  int runs = 0;
  for (int iter = 0; iter < 60; ++iter) {
    const Grid& grid = iter % 3 == 0 ? warehouse : iter % 3 == 1 ? random16 : warehouse;
    // Up to a third of the free cells taken.
    std::uniform_int_distribution<std::size_t> agents(
        10, static_cast<std::size_t>(grid.passableCount() / 3));
    const Instance instance = test::randomInstance(grid, agents(rng), rng);
    DistanceCache d(grid);
    LacamOptions options;
    options.anytime = false;
    options.seed = static_cast<std::uint64_t>(iter);
    options.space_utilization = iter % 2 == 0;
    options.max_iterations = 200000;
    const LacamResult r = solveLacam(instance, d, options);
    ++runs;
    if (!r.plan.solved()) continue;
    ++solved;
    EXPECT_EQ(check(instance, r.plan), "") << "iter " << iter;
    EXPECT_EQ(r.stats.first_sum_of_costs, r.plan.sum_of_costs);
    EXPECT_EQ(r.stats.sum_of_loss, sumOfLoss(instance, r.plan.paths)) << "iter " << iter;
    EXPECT_LE(r.stats.sum_of_loss, r.plan.sum_of_costs);
  }
  EXPECT_EQ(solved, runs);  // these maps are well connected: LaCAM must find a solution
}

TEST(Lacam, RotationFreePlansForFiveHundredRobotsOnBerlin) {
  // Joint repairs need plans without rotations (mrp/rotation.hpp). A successor that rotates
  // now has its rotating robots wait; skipping such successors found no plan for these 500
  // robots within 20000 iterations (with rotations allowed it takes 442).
  const std::string maps = std::string(MRP_SOURCE_DIR) + "/scenarios/maps/";
  const Grid grid = loadMovingAiMap(maps + "Berlin_1_256.map");
  const auto scen = loadMovingAiScen(maps + "Berlin_1_256-random-1.scen", 500, grid);
  Instance instance{grid, {}};
  for (std::size_t i = 0; i < scen.size(); ++i)
    instance.agents.push_back(
        {static_cast<RobotId>(i + 1), grid.cellOf(scen[i].start), grid.cellOf(scen[i].goal)});
  DistanceCache d(grid);
  LacamOptions options;
  options.anytime = false;
  options.rotations = false;
  options.max_iterations = 2000;
  const LacamResult r = solveLacam(instance, d, options);
  ASSERT_TRUE(r.plan.solved()) << toString(r.plan.status);
  EXPECT_EQ(check(instance, r.plan), "");
  EXPECT_EQ(firstRotation(r.plan.paths), -1);
}

TEST(LacamStar, ExhaustedSearchIsOptimalForTheSumOfLoss) {
  std::mt19937_64 rng(33);
  int compared = 0;
  int unsolvable = 0;
  int soc_optimal = 0;  // runs whose sum of costs is also CBS's optimum
  for (int iter = 0; compared < 80 && iter < 500; ++iter) {
    std::uniform_int_distribution<int> side(2, 5);
    const Grid grid = test::randomGrid(side(rng), side(rng), 0.2, rng);
    std::uniform_int_distribution<std::size_t> robots(2, 4);
    const std::size_t k = robots(rng);
    if (static_cast<std::size_t>(grid.passableCount()) < k + 1) continue;
    const Instance instance = test::randomInstance(grid, k, rng);
    DistanceCache d(grid);
    const MultiAgentResult oracle =
        planJointAStar(instance, d, Deadline::never(), 200000, JointObjective::SumOfLoss);
    if (oracle.status == PlanStatus::Timeout) continue;
    LacamOptions options;
    options.seed = static_cast<std::uint64_t>(iter);
    options.max_iterations = 2000000;
    const LacamResult r = solveLacam(instance, d, options);
    ASSERT_TRUE(r.stats.exhausted) << "iter " << iter << ": search not finished in budget";
    if (oracle.status == PlanStatus::NoPath) {
      ++unsolvable;
      EXPECT_EQ(r.plan.status, PlanStatus::NoPath) << "iter " << iter;
      continue;
    }
    ++compared;
    ASSERT_TRUE(r.plan.solved()) << "iter " << iter;
    EXPECT_EQ(check(instance, r.plan), "") << "iter " << iter;
    EXPECT_EQ(r.stats.sum_of_loss, sumOfLoss(instance, oracle.paths)) << "iter " << iter;
    EXPECT_LE(r.stats.sum_of_loss, r.stats.first_sum_of_loss);
    const CbsResult cbs = solveCbs(instance, d);
    ASSERT_TRUE(cbs.plan.solved());
    EXPECT_GE(r.plan.sum_of_costs, cbs.plan.sum_of_costs) << "iter " << iter;
    // The optimal loss never exceeds the optimal sum of costs (loss <= cost on any plan).
    EXPECT_LE(r.stats.sum_of_loss, cbs.plan.sum_of_costs) << "iter " << iter;
    soc_optimal += r.plan.sum_of_costs == cbs.plan.sum_of_costs;
  }
  EXPECT_GE(compared, 80);
  EXPECT_GT(unsolvable, 0);  // tiny grids with swaps through corridors
  EXPECT_GE(soc_optimal, compared / 2);
  std::cout << "compared " << compared << ", unsolvable " << unsolvable
            << ", sum of costs also optimal in " << soc_optimal << "\n";
}

TEST(LacamStar, ImprovesTheFirstSolution) {
  const Grid grid =
      loadMovingAiMap(std::string(MRP_SOURCE_DIR) + "/scenarios/maps/random-16-16.map");
  std::mt19937_64 rng(44);
  std::int64_t first = 0;
  std::int64_t last = 0;
  for (int iter = 0; iter < 10; ++iter) {
    const Instance instance = test::randomInstance(grid, 30, rng);
    DistanceCache d(grid);
    LacamOptions options;
    options.seed = static_cast<std::uint64_t>(iter);
    options.max_iterations = 100000;
    const LacamResult r = solveLacam(instance, d, options);
    ASSERT_TRUE(r.plan.solved()) << "iter " << iter;
    EXPECT_EQ(check(instance, r.plan), "") << "iter " << iter;
    EXPECT_LE(r.stats.sum_of_loss, r.stats.first_sum_of_loss) << "iter " << iter;
    first += r.stats.first_sum_of_loss;
    last += r.stats.sum_of_loss;
  }
  EXPECT_LT(last, first);  // over ten instances, the improving search must find something
  std::cout << "sum of loss, first solutions " << first << ", after 100000 iterations " << last
            << "\n";
}

}  // namespace
}  // namespace mrp
