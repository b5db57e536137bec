// The coordinator's central planner: CBS's optimum when it finishes, EECBS within its bound,
// LaCAM when CBS runs out of budget; every plan valid.
#include <gtest/gtest.h>

#include <random>

#include "mrp/cbs.hpp"
#include "mrp/central_planner.hpp"
#include "plan_check.hpp"
#include "random_instances.hpp"

namespace mrp {
namespace {

Instance sample(std::size_t agents, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Grid grid = test::warehouseGrid(4, 3, 5);
  return test::randomInstance(grid, agents, rng);
}

TEST(CentralPlanner, SmallFleetGetsTheCbsOptimum) {
  const Instance instance = sample(8, 1);
  DistanceCache d(instance.grid);
  const CentralPlan plan = planCentrally(instance, d, {}, Deadline::never());
  ASSERT_TRUE(plan.plan.solved());
  EXPECT_EQ(plan.solver, "cbs");
  EXPECT_EQ(test::planError(instance, plan.plan), "");
  EXPECT_EQ(plan.plan.sum_of_costs, solveCbs(instance, d).plan.sum_of_costs);
}

TEST(CentralPlanner, EecbsWithABound) {
  const Instance instance = sample(12, 2);
  DistanceCache d(instance.grid);
  CentralOptions options;
  options.w = 1.5;
  const CentralPlan plan = planCentrally(instance, d, options, Deadline::never());
  ASSERT_TRUE(plan.plan.solved());
  EXPECT_EQ(plan.solver, "eecbs");
  EXPECT_EQ(test::planError(instance, plan.plan), "");
  const auto optimum = static_cast<double>(solveCbs(instance, d).plan.sum_of_costs);
  EXPECT_LE(static_cast<double>(plan.plan.sum_of_costs), 1.5 * optimum + 1e-9);
}

TEST(CentralPlanner, FallsBackToLacamWhenCbsRunsOutOfBudget) {
  const Instance instance = sample(60, 3);
  DistanceCache d(instance.grid);
  CentralOptions options;
  options.cbs_max_hl_nodes = 0;  // the CBS stage gives up at once
  const CentralPlan plan = planCentrally(instance, d, options, Deadline::never());
  ASSERT_TRUE(plan.plan.solved()) << plan.plan.failure;
  EXPECT_EQ(plan.solver, "lacam");
  EXPECT_EQ(test::planError(instance, plan.plan), "");
  options.solver = CentralSolver::Cbs;  // without the fallback: no plan
  EXPECT_FALSE(planCentrally(instance, d, options, Deadline::never()).plan.solved());
}

TEST(CentralPlanner, LacamOnlyAndParsing) {
  const Instance instance = sample(40, 4);
  DistanceCache d(instance.grid);
  CentralOptions options;
  options.solver = parseCentralSolver("lacam");
  const CentralPlan plan = planCentrally(instance, d, options, Deadline::never());
  ASSERT_TRUE(plan.plan.solved());
  EXPECT_EQ(plan.solver, "lacam");
  EXPECT_EQ(test::planError(instance, plan.plan), "");
  EXPECT_EQ(parseCentralSolver("auto"), CentralSolver::Auto);
  EXPECT_THROW(parseCentralSolver("dijkstra"), std::invalid_argument);
}

}  // namespace
}  // namespace mrp
