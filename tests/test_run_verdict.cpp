// The judgement of a run (mrp::judgeRun): who arrived, was killed or excused, the costs, the
// tasks, and success; and its parts, the tasks dead robots made impossible and the failure text
// that names what was not done.
#include <gtest/gtest.h>

#include "mrp/run_failure.hpp"
#include "mrp/run_verdict.hpp"
#include "mrp/scenario.hpp"

namespace {

using mrp::impossibleTasks;
using mrp::judgeRun;
using mrp::RobotOutcome;
using mrp::RunEvidence;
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

// Cells 0 to 6 on row 0, and a pocket at (1, 1) = cell 8 below cell 1.
mrp::Scenario corridorWithPocket(const std::string& robots) {
  return mrp::parseScenario(
      "map:\n  rows:\n    - \".......\"\n    - \"#.#####\"\nrobots:\n" + robots, "pocket.yaml");
}

TEST(JudgeRun, EveryoneArrivedIsASuccessWithTheirCosts) {
  const auto s = corridorWithPocket(
      "  - {id: 1, start: [0, 0], goal: [3, 0]}\n  - {id: 2, start: [6, 0], goal: [5, 0]}\n");
  RunEvidence e;
  e.executed = {{0, 1, 1, 2, 3, 3}, {6, 5, 5, 5, 5, 5}};
  const auto v = judgeRun(s, e);
  EXPECT_TRUE(v.success);
  EXPECT_EQ(v.failure, "");
  EXPECT_EQ(v.arrived, 2);
  ASSERT_EQ(v.robots.size(), 2u);
  EXPECT_EQ(v.robots[0].outcome, RobotOutcome::Arrived);
  EXPECT_EQ(v.robots[0].arrival_tick, 4);
  EXPECT_EQ(v.robots[1].arrival_tick, 1);
  EXPECT_EQ(v.sum_of_costs, 5);
  EXPECT_EQ(v.makespan, 4);
}

TEST(JudgeRun, ARobotShortOfItsGoalFailsTheRunWithTheWatchersReasonAndWhatItWaitedFor) {
  const auto s = corridorWithPocket(
      "  - {id: 1, start: [0, 0], goal: [3, 0]}\n  - {id: 2, start: [6, 0], goal: [5, 0]}\n");
  RunEvidence e;
  e.executed = {{0, 1, 2, 2}, {6, 5, 5, 5}};
  e.failure = "tick limit 3 reached";
  e.tick_limit_reached = true;
  e.waits[1] = mrp::robotWaits(nlohmann::json{
      {"waiting_by_reason", {{"occupied", 54}, {"planned there before us", 3}, {"no quorum", 1}}},
      {"plan_failures", 7}});
  const auto v = judgeRun(s, e);
  EXPECT_FALSE(v.success);
  EXPECT_EQ(v.failure,
            "tick limit 3 reached; robot 1 did not arrive: at (2,0), goal (3,0), waited 58 ticks "
            "(occupied 54, planned there before us 3), 7 planning failures");
  EXPECT_EQ(v.robots[0].outcome, RobotOutcome::NotArrived);
  EXPECT_EQ(v.robots[0].arrival_tick, -1);
  EXPECT_EQ(v.arrived, 1);
  EXPECT_EQ(v.sum_of_costs, 1);  // of the robot that arrived only
}

TEST(JudgeRun, AnInterruptedRunFailsEvenIfEveryoneArrived) {
  const auto s = corridorWithPocket("  - {id: 1, start: [0, 0], goal: [1, 0]}\n");
  RunEvidence e;
  e.executed = {{0, 1}};
  e.failure = "interrupted";
  const auto v = judgeRun(s, e);
  EXPECT_FALSE(v.success);
  EXPECT_EQ(v.failure, "interrupted");
}

TEST(JudgeRun, CollidingPathsFailTheRun) {
  const auto s = corridorWithPocket(
      "  - {id: 1, start: [0, 0], goal: [1, 0]}\n  - {id: 2, start: [1, 0], goal: [0, 0]}\n");
  RunEvidence e;
  e.executed = {{0, 1}, {1, 0}};  // a swap
  const auto v = judgeRun(s, e);
  EXPECT_EQ(v.arrived, 2);
  ASSERT_EQ(v.conflicts.size(), 1u);
  EXPECT_EQ(v.conflicts[0].type, mrp::ConflictType::Swap);
  EXPECT_FALSE(v.success);
}

TEST(JudgeRun, ARobotKilledOnItsGoalCountsAsKilledNotArrived) {
  const auto s = corridorWithPocket(
      "  - {id: 1, start: [0, 0], goal: [2, 0]}\n  - {id: 2, start: [6, 0], goal: [5, 0]}\n");
  RunEvidence e;
  e.executed = {{0, 1, 2, 2}, {6, 5, 5, 5}};
  e.killed[1].tick = 3;
  const auto v = judgeRun(s, e);
  EXPECT_TRUE(v.success);
  EXPECT_EQ(v.robots[0].outcome, RobotOutcome::Killed);
  EXPECT_EQ(v.killed, 1);
  EXPECT_EQ(v.arrived, 1);
  EXPECT_EQ(v.sum_of_costs, 1);
}

TEST(JudgeRun, ASurvivorCutOffByADeadRobotIsExcusedAtTheTickLimit) {
  // Robot 2 dies at (3, 0), between robot 1 and its goal.
  const auto s = corridorWithPocket(
      "  - {id: 1, start: [0, 0], goal: [6, 0]}\n  - {id: 2, start: [3, 0], goal: [4, 0]}\n");
  RunEvidence e;
  e.executed = {{0, 1, 2, 2}, {3, 3, 3, 3}};
  e.killed[2].tick = 1;
  e.failure = "tick limit 3 reached before every robot arrived";
  e.tick_limit_reached = true;
  const auto v = judgeRun(s, e);
  EXPECT_EQ(v.robots[0].outcome, RobotOutcome::GoalUnreachable);
  EXPECT_EQ(v.goal_unreachable, 1);
  EXPECT_TRUE(v.success);
  EXPECT_EQ(v.failure, "");
  // The same robot short of its goal with robot 2 alive (it moved on to its goal) is not.
  e.killed.clear();
  e.executed[1] = {3, 4, 4, 4};
  const auto open = judgeRun(s, e);
  EXPECT_EQ(open.robots[0].outcome, RobotOutcome::NotArrived);
  EXPECT_FALSE(open.success);
}

TEST(JudgeRun, ALateRobotWhoseStartADeadRobotHoldsIsExcused) {
  // Robot 2 dies entering (3, 0), robot 1's start: robot 1, launched late, can never enter.
  const auto s = corridorWithPocket(
      "  - {id: 1, start: [3, 0], goal: [0, 0], launch_tick: 2}\n"
      "  - {id: 2, start: [2, 0], goal: [5, 0]}\n");
  RunEvidence e;
  e.executed = {{mrp::kNoCell, mrp::kNoCell, mrp::kNoCell, mrp::kNoCell}, {2, 3, 3, 3}};
  e.killed[2].tick = 2;
  e.failure = "tick limit 3 reached before every robot arrived";
  e.tick_limit_reached = true;
  EXPECT_EQ(judgeRun(s, e).robots[0].outcome, RobotOutcome::GoalUnreachable);
  EXPECT_TRUE(judgeRun(s, e).success);
  // Robot 2 alive and gone on: robot 1 could have entered.
  e.killed.clear();
  e.executed[1] = {2, 3, 4, 5};
  EXPECT_EQ(judgeRun(s, e).robots[0].outcome, RobotOutcome::NotArrived);
  EXPECT_FALSE(judgeRun(s, e).success);
  // Entering at (1, 1), in the pocket, robot 1 bound for (6, 0) is cut off by robot 2 dead at
  // (3, 0).
  const auto pocket = corridorWithPocket(
      "  - {id: 1, start: [1, 1], goal: [6, 0], launch_tick: 2}\n"
      "  - {id: 2, start: [2, 0], goal: [5, 0]}\n");
  e.executed[1] = {2, 3, 3, 3};
  e.killed[2].tick = 2;
  EXPECT_EQ(judgeRun(pocket, e).robots[0].outcome, RobotOutcome::GoalUnreachable);
}

TEST(JudgeRun, ASurvivorsOwnBeliefExcusesItOnlyWhereTheDeadRobotCouldBe) {
  // Robot 2 dies in the pocket; it had published a plan through (4, 0). Robot 1 waits at
  // (3, 0) for ever, believing robot 2 may be at (4, 0).
  const auto s = corridorWithPocket(
      "  - {id: 1, start: [0, 0], goal: [6, 0]}\n  - {id: 2, start: [1, 1], goal: [5, 0]}\n");
  RunEvidence e;
  e.executed = {{0, 1, 2, 3, 3}, {8, 8, 8, 8, 8}};
  e.killed[2] = {0, {8}, {8, 1, 2, 3, 4, 5}};
  e.tick_limit_reached = true;
  e.failure = "tick limit 4 reached before every robot arrived";
  e.believed_dead[1] = {4};
  EXPECT_EQ(judgeRun(s, e).robots[0].outcome, RobotOutcome::GoalUnreachable);
  EXPECT_TRUE(judgeRun(s, e).success);
  // (6, 0) lies on no plan of robot 2 nor on its path: not a plausible belief.
  e.believed_dead[1] = {6};
  EXPECT_EQ(judgeRun(s, e).robots[0].outcome, RobotOutcome::NotArrived);
  EXPECT_FALSE(judgeRun(s, e).success);
}

TEST(JudgeRun, TasksDoneTwiceOrLostFailTheRunAndImpossibleOnesAreExcused) {
  const auto s = corridor();  // robots at 0, 1, 2 parked at their starts; tasks at 6 and 1
  RunEvidence e;
  e.executed = {{0}, {1}, {2}};
  e.task_completions = {{1, 2}};
  auto v = judgeRun(s, e);
  EXPECT_EQ(v.arrived, 3);
  EXPECT_EQ(v.tasks_done, 1);
  EXPECT_EQ(v.tasks_doubled, 1);
  EXPECT_EQ(v.tasks_lost, 1);  // task 2
  EXPECT_FALSE(v.success);
  // Robot 3 dies at 2: task 1 at 6 is out of reach for everyone, task 2 was done.
  e.killed[3].tick = 0;
  e.task_completions = {{2, 1}};
  v = judgeRun(s, e);
  EXPECT_EQ(v.tasks_impossible, (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(v.tasks_lost, 0);
  EXPECT_EQ(v.tasks_done, 1);
  EXPECT_TRUE(v.success);
}

TEST(JudgeRun, TheFailureNamesTheLostTasksEvenWhenEveryRobotArrived) {
  const auto s = corridor();  // robots parked at their starts 0, 1, 2; tasks 1 and 2
  RunEvidence e;
  e.executed = {{0}, {1}, {2}};
  e.task_completions = {{2, 1}};
  e.failure = "no robot moved and no task was done for 81 ticks (since tick 40)";
  e.tick_limit_reached = true;
  const auto v = judgeRun(s, e);
  EXPECT_FALSE(v.success);
  EXPECT_EQ(v.failure, e.failure + "; tasks lost: 1");
  EXPECT_EQ(v.failure.find("did not arrive"), std::string::npos);
}

TEST(JudgeRun, TheFailureNamesALateRobotThatNeverEnteredAndWhatItWaitsFor) {
  const auto s = corridorWithPocket(
      "  - {id: 1, start: [0, 0], goal: [3, 0]}\n"
      "  - {id: 4, start: [3, 0], goal: [6, 0], launch_tick: 2}\n");
  RunEvidence e;
  e.executed = {{0, 1, 2, 3, 3},
                {mrp::kNoCell, mrp::kNoCell, mrp::kNoCell, mrp::kNoCell, mrp::kNoCell}};
  e.failure = "tick limit 4 reached";
  e.tick_limit_reached = true;
  // The agent's summary reports its last wait as the core's WaitInfo.
  e.waits[4] = mrp::robotWaits(nlohmann::json{
      {"plan_failures", 128},
      {"waiting_for", {{"robot", 1}, {"cell", 3}, {"reason", "occupied"}, {"ticks", 12}}}});
  const auto v = judgeRun(s, e);
  EXPECT_EQ(v.failure,
            "tick limit 4 reached; robot 4 did not arrive: never entered the map at (3,0), goal "
            "(6,0), waits for robot 1 (occupied) for 12 ticks, 128 planning failures");
}

TEST(JudgeRun, TheFailureCountsCollisionsAndTasksDoneTwiceWithoutAWatchersReason) {
  const auto s = corridor();
  RunEvidence e;
  e.executed = {{0, 1}, {1, 0}, {2, 2}};  // robots 1 and 2 swap: a collision
  e.task_completions = {{1, 1}, {2, 2}};
  const auto v = judgeRun(s, e);
  EXPECT_FALSE(v.success);
  EXPECT_EQ(v.failure.rfind("robot 1 did not arrive", 0), 0u) << v.failure;
  EXPECT_NE(v.failure.find("; tasks done twice: 2; 1 collisions, the first: "), std::string::npos)
      << v.failure;
}

TEST(JudgeRun, OutcomeNamesAreTheReportsStatuses) {
  EXPECT_STREQ(mrp::toString(RobotOutcome::Arrived), "arrived");
  EXPECT_STREQ(mrp::toString(RobotOutcome::Killed), "killed");
  EXPECT_STREQ(mrp::toString(RobotOutcome::GoalUnreachable), "goal_unreachable");
  EXPECT_STREQ(mrp::toString(RobotOutcome::NotArrived), "not_arrived");
}

}  // namespace
