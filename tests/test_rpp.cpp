// Revised prioritized planning on instances that are not well-formed: it is detected, reported,
// and RPP falls back to plain ordering, so it never solves fewer instances than plain ordering.
#include <gtest/gtest.h>

#include <random>

#include "mrp/movingai.hpp"
#include "mrp/prioritized_planner.hpp"
#include "mrp/validator.hpp"
#include "plan_check.hpp"
#include "random_instances.hpp"

namespace mrp {
namespace {

PrioritizedOptions rpp(bool fallback) {
  PrioritizedOptions o;
  o.avoid_lower_priority_starts = true;
  o.rpp_fallback = fallback;
  return o;
}

TEST(WellFormed, OpenGridWithDistinctEndpointsIsWellFormed) {
  // Endpoints on the top and bottom rows of a 5 x 5 room: the rows between stay free.
  const Grid grid(5, 5, std::vector<std::uint8_t>(25, 1));
  const Instance instance{grid, {{1, 0, 24}, {2, 4, 20}, {3, 2, 22}}};
  EXPECT_EQ(wellFormedViolation(instance), "");
}

TEST(WellFormed, SharedEndpointAndCutCorridorAreFound) {
  const Grid grid(4, 4, std::vector<std::uint8_t>(16, 1));
  const Instance shared{grid, {{1, 0, 15}, {2, 15, 3}}};  // robot 1's goal is robot 2's start
  EXPECT_NE(wellFormedViolation(shared).find("share"), std::string::npos);
  // A corridor 0-1-2-3 whose middle is another robot's start.
  const Grid corridor(4, 1, {1, 1, 1, 1});
  const Instance cut{corridor, {{1, 0, 3}, {2, 1, 1}}};
  EXPECT_NE(wellFormedViolation(cut).find("robot 1"), std::string::npos);
}

TEST(Rpp, FallsBackToPlainOrderingWhenItsGoalIsALowerRobotsStart) {
  // Robot 1 (first) must end on robot 2's start: RPP keeps that cell blocked for robot 1 for
  // ever. Plain ordering lets robot 2 leave first.
  const Grid grid(3, 3, std::vector<std::uint8_t>(9, 1));
  const Instance instance{grid, {{1, 0, 4}, {2, 4, 8}}};
  DistanceCache d(grid);
  const auto strict = planPrioritized(instance, d, rpp(false));
  EXPECT_EQ(strict.status, PlanStatus::NoPath);
  EXPECT_FALSE(strict.warnings.empty());
  const auto plain = planPrioritized(instance, d, {});
  ASSERT_TRUE(plain.solved());
  const auto fallback = planPrioritized(instance, d, rpp(true));
  ASSERT_TRUE(fallback.solved()) << fallback.failure;
  EXPECT_EQ(test::planError(instance, fallback), "");
  EXPECT_EQ(fallback.sum_of_costs, plain.sum_of_costs);
  ASSERT_EQ(fallback.warnings.size(), 2u);
  EXPECT_NE(fallback.warnings[1].find("plain ordering"), std::string::npos);
}

TEST(Rpp, WellFormedInstancesAreUnchangedAndUnwarned) {
  const Grid grid(3, 3, std::vector<std::uint8_t>(9, 1));
  const Instance instance{grid, {{1, 3, 5}, {2, 4, 1}}};
  DistanceCache d(grid);
  ASSERT_EQ(wellFormedViolation(instance), "");
  const auto with = planPrioritized(instance, d, rpp(true));
  const auto without = planPrioritized(instance, d, rpp(false));
  ASSERT_TRUE(with.solved());
  EXPECT_TRUE(with.warnings.empty());
  EXPECT_EQ(with.paths, without.paths);
  for (const Cell c : with.paths[0])
    EXPECT_NE(c, 4);  // robot 1 avoids robot 2's start
}

TEST(Rpp, NeverSolvesFewerThanPlainOrdering) {
  std::mt19937_64 rng(17);
  int plain_solved = 0;
  int rpp_solved = 0;
  int not_well_formed = 0;
  for (int iter = 0; iter < 200; ++iter) {
    const Grid grid =
        iter % 2 == 0 ? test::randomGrid(10, 10, 0.25, rng) : test::warehouseGrid(3, 3, 4);
    std::uniform_int_distribution<std::size_t> agents(5, 25);
    const Instance instance = test::randomInstance(grid, agents(rng), rng);
    not_well_formed += !wellFormedViolation(instance).empty();
    DistanceCache d(grid);
    const auto plain = planPrioritized(instance, d, {});
    const auto revised = planPrioritized(instance, d, rpp(true));
    plain_solved += plain.solved();
    rpp_solved += revised.solved();
    if (plain.solved()) {
      EXPECT_TRUE(revised.solved()) << "iter " << iter;
    }
    if (revised.solved()) {
      EXPECT_EQ(test::planError(instance, revised), "") << "iter " << iter;
    }
  }
  EXPECT_GE(rpp_solved, plain_solved);
  EXPECT_GT(not_well_formed, 20);  // the fallback is exercised
  std::cout << "plain solved " << plain_solved << ", RPP (with fallback) solved " << rpp_solved
            << " of 200; not well-formed " << not_well_formed << "\n";
}

}  // namespace
}  // namespace mrp
