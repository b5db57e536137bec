#include <gtest/gtest.h>

#include "mrp/validator.hpp"

namespace mrp {
namespace {

// 4 x 3 open grid:
//   0 1 2 3
//   4 5 6 7
//   8 9 10 11
Grid open4x3() {
  return Grid(4, 3, std::vector<std::uint8_t>(12, 1));
}

TEST(Validator, AcceptsAValidSolutionAndComputesCosts) {
  const Instance instance{open4x3(), {{1, 0, 3}, {2, 8, 11}}};
  const std::vector<Path> paths{{0, 1, 2, 3, 3, 3}, {8, 8, 9, 10, 11}};
  const auto report = validateSolution(instance, paths);
  EXPECT_TRUE(report.valid());
  EXPECT_EQ(report.costs, (std::vector<int>{3, 4}));  // trailing waits at the goal do not count
  EXPECT_EQ(report.sum_of_costs, 7);
  EXPECT_EQ(report.makespan, 4);
}

TEST(Validator, CostIsTheLastArrivalAtTheGoal) {
  // Reaches the goal at tick 1, leaves, comes back at tick 3: cost 3, as public solvers count.
  EXPECT_EQ(pathCost({0, 1, 2, 1}), 3);
  EXPECT_EQ(pathCost({1, 1, 1}), 0);
  EXPECT_EQ(pathCost({0, 1, 1, 1}), 1);
}

TEST(Validator, VisitsInOrderLooksOnlyAtWhatIsLeftOfThePath) {
  const Path path{0, 1, 2, 3, 2, 5};
  EXPECT_TRUE(visitsInOrder(path, 0, Path{1, 3, 5}));
  EXPECT_TRUE(visitsInOrder(path, 3, Path{2}));      // passes 2 again on the way back
  EXPECT_FALSE(visitsInOrder(path, 2, Path{1}));     // already behind
  EXPECT_FALSE(visitsInOrder(path, 0, Path{3, 1}));  // wrong order
  EXPECT_TRUE(visitsInOrder(path, 6, Path{}));
}

TEST(Validator, CatchesVertexConflict) {
  const Instance instance{open4x3(), {{1, 4, 6}, {2, 1, 9}}};
  const std::vector<Path> paths{{4, 5, 6}, {1, 5, 9}};  // both in 5 at tick 1
  const auto report = validateSolution(instance, paths);
  ASSERT_EQ(report.conflicts.size(), 1u);
  EXPECT_EQ(report.conflicts[0].type, ConflictType::Vertex);
  EXPECT_EQ(report.conflicts[0].tick, 1);
  EXPECT_EQ(report.conflicts[0].cell_a, 5);
  EXPECT_FALSE(report.valid());
  EXPECT_NE(describe(report.conflicts[0], instance).find("robots 1 and 2"), std::string::npos);
}

TEST(Validator, CatchesSwapConflict) {
  const Instance instance{open4x3(), {{1, 4, 6}, {2, 6, 4}}};
  const std::vector<Path> paths{{4, 5, 6}, {6, 5, 4}};  // vertex at 5 tick 1 too
  const std::vector<Path> swap{{5, 6}, {6, 5}};
  const Instance swap_instance{open4x3(), {{1, 5, 6}, {2, 6, 5}}};
  const auto report = validateSolution(swap_instance, swap);
  ASSERT_EQ(report.conflicts.size(), 1u);
  EXPECT_EQ(report.conflicts[0].type, ConflictType::Swap);
  EXPECT_EQ(report.conflicts[0].tick, 0);
  EXPECT_FALSE(validateSolution(instance, paths).valid());
}

TEST(Validator, CatchesGoalConflictAfterArrival) {
  // Robot 1 arrives at 5 at tick 1 and stays; robot 2 crosses 5 at tick 3.
  const Instance instance{open4x3(), {{1, 4, 5}, {2, 7, 4}}};
  const std::vector<Path> paths{{4, 5}, {7, 7, 6, 5, 4}};
  const auto report = validateSolution(instance, paths);
  ASSERT_EQ(report.conflicts.size(), 1u);
  EXPECT_EQ(report.conflicts[0].type, ConflictType::Vertex);
  EXPECT_EQ(report.conflicts[0].tick, 3);
}

TEST(Validator, FollowingIsNotAConflict) {
  // Moving into a cell someone leaves at the same tick is no conflict in the standard model.
  const Instance instance{open4x3(), {{1, 5, 7}, {2, 4, 6}}};
  const std::vector<Path> paths{{5, 6, 7}, {4, 5, 6}};
  EXPECT_TRUE(validateSolution(instance, paths).valid());
}

TEST(Validator, CatchesBadMovesObstaclesStartsAndGoals) {
  const Grid grid(4, 1, {1, 1, 0, 1});
  const Instance instance{grid, {{1, 0, 1}}};
  EXPECT_FALSE(validateSolution(instance, {{0, 2, 1}}).errors.empty());  // obstacle
  EXPECT_FALSE(validateSolution(instance, {{0, 3, 1}}).errors.empty());  // jump, and obstacle-free
  EXPECT_FALSE(validateSolution(instance, {{1, 0, 1}}).errors.empty());  // wrong start
  EXPECT_FALSE(validateSolution(instance, {{0, 1, 0}}).errors.empty());  // ends off the goal
  EXPECT_FALSE(validateSolution(instance, {{}}).errors.empty());         // empty
  EXPECT_FALSE(validateSolution(instance, {{0, 1}, {0, 1}}).errors.empty());  // count mismatch
  EXPECT_FALSE(validateSolution(instance, {{0, 7, 1}}).errors.empty());       // outside the map
  EXPECT_TRUE(validateSolution(instance, {{0, 0, 1}}).valid());
}

}  // namespace
}  // namespace mrp
