#include <gtest/gtest.h>

#include <random>

#include "mrp/prioritized_planner.hpp"
#include "mrp/scenario.hpp"
#include "mrp/validator.hpp"
#include "random_instances.hpp"

namespace mrp {
namespace {

std::int64_t sumOfShortestDistances(const Instance& instance, DistanceCache& distances) {
  std::int64_t sum = 0;
  for (const Agent& a : instance.agents)
    sum += distances.get(a.goal).at(a.start);
  return sum;
}

struct MapCase {
  std::string name;
  Grid grid;
  std::vector<std::size_t> team_sizes;
};

std::vector<MapCase> testMaps() {
  std::mt19937_64 rng(7);
  return {
      {"empty-16", test::randomGrid(16, 16, 0.0, rng), {5, 20, 40}},
      {"random-24-20pct", test::randomGrid(24, 24, 0.2, rng), {5, 20, 40}},
      {"warehouse", test::warehouseGrid(4, 5, 6), {5, 15, 25}},
      {"rooms", test::roomsGrid(3, 3, 5, rng), {5, 15, 25}},
  };
}

TEST(Prioritized, EverySolutionPassesTheValidatorOnRandomInstances) {
  std::mt19937_64 rng(99);
  int runs = 0;
  int solved = 0;
  for (const MapCase& map : testMaps()) {
    for (const std::size_t k : map.team_sizes) {
      for (int seed = 0; seed < 4; ++seed) {
        const Instance instance = test::randomInstance(map.grid, k, rng);
        DistanceCache distances(instance.grid);
        for (const auto order : {PriorityOrder::ById, PriorityOrder::LongestDistanceFirst}) {
          for (const bool rpp : {false, true}) {
            for (const auto algorithm :
                 {SingleAgentAlgorithm::Sipp, SingleAgentAlgorithm::SpaceTimeAStar}) {
              const auto result = planPrioritized(instance, distances, {order, algorithm, rpp});
              ++runs;
              if (!result.solved()) {
                EXPECT_FALSE(result.failure.empty());
                continue;
              }
              ++solved;
              const ValidationReport report = validateSolution(instance, result.paths);
              ASSERT_TRUE(report.valid())
                  << map.name << " k=" << k << " "
                  << (report.conflicts.empty() ? report.errors.front()
                                               : describe(report.conflicts.front(), instance));
              EXPECT_EQ(report.sum_of_costs, result.sum_of_costs);
              EXPECT_EQ(report.makespan, result.makespan);
              EXPECT_GE(result.sum_of_costs, sumOfShortestDistances(instance, distances));
            }
          }
        }
      }
    }
  }
  // Plain PP fails on some dense random instances; most runs must still produce paths to check.
  EXPECT_GE(solved, runs / 2) << "too few solved runs for the check to mean much";
}

TEST(Prioritized, HighestPriorityRobotGetsItsShortestPathWithBothPlanners) {
  // Later robots may differ: two optimal paths of one robot can steer the robots below it
  // differently. The first robot plans alone, so both planners must give its shortest distance.
  std::mt19937_64 rng(5);
  const Grid grid = test::randomGrid(20, 20, 0.15, rng);
  for (int i = 0; i < 20; ++i) {
    const Instance instance = test::randomInstance(grid, 10, rng);
    DistanceCache distances(grid);
    const auto sipp = planPrioritized(instance, distances, {});
    const auto astar = planPrioritized(
        instance, distances, {PriorityOrder::ById, SingleAgentAlgorithm::SpaceTimeAStar, false});
    ASSERT_TRUE(sipp.solved());
    ASSERT_TRUE(astar.solved());
    EXPECT_EQ(pathCost(sipp.paths[0]),
              distances.get(instance.agents[0].goal).at(instance.agents[0].start));
    EXPECT_EQ(pathCost(astar.paths[0]), pathCost(sipp.paths[0]));
  }
}

TEST(Prioritized, LongestFirstOrdersByDistanceThenId) {
  const Grid grid(6, 1, std::vector<std::uint8_t>(6, 1));
  Instance instance{grid, {{7, 0, 4}, {3, 5, 0}, {5, 1, 3}, {4, 3, 1}}};
  DistanceCache distances(grid);
  EXPECT_EQ(priorityOrder(instance, distances, PriorityOrder::ById),
            (std::vector<std::size_t>{1, 3, 2, 0}));
  EXPECT_EQ(priorityOrder(instance, distances, PriorityOrder::LongestDistanceFirst),
            (std::vector<std::size_t>{1, 0, 3, 2}));  // 5, 4, then 2 twice: id 4 before id 5
}

TEST(Prioritized, RppAvoidsStartsOfLowerPriorityRobots) {
  // Robot 1 (high priority) would cross robot 2's start cell; with RPP it must go around.
  const Grid grid(3, 3, std::vector<std::uint8_t>(9, 1));
  const Instance instance{grid, {{1, 3, 5}, {2, 4, 1}}};
  DistanceCache distances(grid);
  const auto plain = planPrioritized(instance, distances, {});
  const auto rpp =
      planPrioritized(instance, distances, {PriorityOrder::ById, SingleAgentAlgorithm::Sipp, true});
  ASSERT_TRUE(rpp.solved());
  for (const Cell c : rpp.paths[0])
    EXPECT_NE(c, 4);
  EXPECT_TRUE(validateSolution(instance, rpp.paths).valid());
  if (plain.solved()) {
    EXPECT_TRUE(validateSolution(instance, plain.paths).valid());
  }
}

TEST(Prioritized, ReportsWhichRobotFailed) {
  // Robot 1 parks for ever on the only cell robot 2 must cross.
  const Grid grid(3, 1, {1, 1, 1});
  const Instance instance{grid, {{1, 0, 1}, {2, 2, 0}}};
  DistanceCache distances(grid);
  const auto result = planPrioritized(instance, distances, {});
  EXPECT_EQ(result.status, PlanStatus::NoPath);
  EXPECT_NE(result.failure.find("robot 2"), std::string::npos) << result.failure;
}

TEST(Prioritized, RestartPromotesTheRobotThatFailed) {
  // Row 0 is a corridor, cell 5 a bay under cell 1. Robot 1 leaves the bay for cell 2 and parks
  // there, cutting robot 2 off from cell 0 unless robot 2 goes first.
  const Grid grid(4, 2, {1, 1, 1, 1, 0, 1, 0, 0});
  const Instance instance{grid, {{1, 5, 2}, {2, 3, 0}}};
  DistanceCache distances(grid);
  PrioritizedOptions options;
  EXPECT_EQ(planPrioritized(instance, distances, options).status, PlanStatus::NoPath);
  options.max_restarts = 1;
  const auto result = planPrioritized(instance, distances, options);
  ASSERT_TRUE(result.solved()) << result.failure;
  EXPECT_EQ(result.restarts, 1);
  const auto report = validateSolution(instance, result.paths);
  EXPECT_TRUE(report.valid());
  EXPECT_EQ(report.costs, (std::vector<int>{4, 3}));
}

TEST(Prioritized, ExpiredDeadlineTimesOut) {
  std::mt19937_64 rng(3);
  const Grid grid = test::randomGrid(16, 16, 0.1, rng);
  const Instance instance = test::randomInstance(grid, 10, rng);
  DistanceCache distances(grid);
  EXPECT_EQ(planPrioritized(instance, distances, {}, Deadline::inSeconds(-1)).status,
            PlanStatus::Timeout);
}

TEST(LectureExample, BothRobotsCrossRowTwoWithoutCollision) {
  const Scenario scenario = loadScenario(MRP_SOURCE_DIR "/scenarios/lecture-example.yaml");
  const Instance instance = scenario.instance();
  ASSERT_EQ(instance.agents.size(), 2u);
  DistanceCache distances(instance.grid);
  for (const auto algorithm : {SingleAgentAlgorithm::Sipp, SingleAgentAlgorithm::SpaceTimeAStar}) {
    const auto result =
        planPrioritized(instance, distances, {PriorityOrder::ById, algorithm, false});
    ASSERT_TRUE(result.solved()) << result.failure;
    const ValidationReport report = validateSolution(instance, result.paths);
    EXPECT_TRUE(report.valid());
    // Each robot alone needs 7 moves, and both need cells (2,1) and (3,1) of row 2 at the same
    // ticks, so one of them waits exactly one tick: 7 + 8.
    EXPECT_EQ(report.costs[0], 7);
    EXPECT_EQ(report.costs[1], 8);
    EXPECT_EQ(report.sum_of_costs, 15);
    EXPECT_EQ(report.makespan, 8);
    for (const Path& p : result.paths) {
      bool row_two = false;
      for (const Cell c : p)
        row_two |= instance.grid.pointOf(c) == Point{2, 1};
      EXPECT_TRUE(row_two);
    }
  }
}

}  // namespace
}  // namespace mrp
