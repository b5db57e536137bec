// The runner's judgement of tasks not done (runner/task_report.hpp): impossible, because dead
// robots may be in the way for every survivor, or lost.
#include <gtest/gtest.h>

#include "mrp/scenario.hpp"
#include "mrp/run_verdict.hpp"

namespace {

using mrp::impossibleTasks;
using mrp::SurvivorView;

// A dead-end corridor: cells 0 to 6 of row 0; task 1 at (6, 0), task 2 at (1, 0).
mrp::Scenario corridor() {
  return mrp::parseScenario(
      "map:\n  rows:\n    - \".......\"\n"
      "robots:\n  - {id: 1, start: [0, 0]}\n  - {id: 2, start: [1, 0]}\n  - {id: 3, start: [2, "
      "0]}\n"
      "tasks:\n  - {id: 1, goal: [6, 0]}\n  - {id: 2, goal: [1, 0]}\n",
      "corridor.yaml");
}

TEST(ImpossibleTasks, ACellOnlyASurvivorBelievesDeadStillCutsItOff) {
  // The runner heard of no dead cell; the survivor believes (4, 0) may hold a dead robot, from
  // another robot's dead report (market soak seed 20: the task was reported lost).
  const auto s = corridor();
  EXPECT_EQ(impossibleTasks(s, {}, {}, {{0, {4}}}), (std::set<std::uint32_t>{1}));
  EXPECT_TRUE(impossibleTasks(s, {}, {}, {{0, {}}}).empty());  // nobody dead: lost if not done
}

TEST(ImpossibleTasks, PossibleIfAnySurvivorCanReachIt) {
  const auto s = corridor();
  // The survivor at 5 does not believe 4 dead: it could have done task 1.
  EXPECT_TRUE(impossibleTasks(s, {}, {}, {{0, {4}}, {5, {}}}).empty());
  // The runner's dead cell counts for everyone.
  EXPECT_EQ(impossibleTasks(s, {}, {5}, {{0, {}}, {3, {}}}), (std::set<std::uint32_t>{1}));
}

TEST(ImpossibleTasks, NoDeadRobotWhereASurvivorStandsAndDoneTasksAreNeverImpossible) {
  const auto s = corridor();
  // Robot at 4 itself: no dead robot is there, whatever another survivor believes.
  EXPECT_TRUE(impossibleTasks(s, {}, {}, {{0, {4}}, {4, {}}}).empty());
  EXPECT_TRUE(impossibleTasks(s, {{1, 1}}, {}, {{0, {4}}}).empty());
  // Task 2's own cell believed dead: impossible.
  EXPECT_EQ(impossibleTasks(s, {{1, 1}}, {}, {{0, {1}}}), (std::set<std::uint32_t>{2}));
}

}  // namespace
