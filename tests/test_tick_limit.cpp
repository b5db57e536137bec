// The stop rule mrp-run and mrp-sim share (mrp/tick_limit.hpp): the tick limit leaves room for
// late robots and released tasks, and a run with no progress and nothing left on its schedule
// stops at the idle limit, with a text that says which limit it was.
#include <gtest/gtest.h>

#include "mrp/scenario.hpp"
#include "mrp/tick_limit.hpp"

namespace mrp {
namespace {

// A one-cell corridor, cells (0, 0) to (9, 0); robot 1 from 0 to 4, robot 2 from 9 to 5.
Scenario corridor(const std::string& more = "", const std::string& robot2 = "") {
  return parseScenario(
      "map:\n  rows: [\"..........\"]\nrobots:\n"
      "  - {id: 1, start: [0, 0], goal: [4, 0]}\n"
      "  - {id: 2, start: [9, 0], goal: [5, 0]" +
          robot2 + "}\n" + more,
      "corridor.yaml");
}

TEST(TickLimit, WithoutLateRobotsOrTasksItIsTwiceThePlannedMakespanAndSlack) {
  TickLimitInputs in;
  in.planned_makespan = 10;
  EXPECT_EQ(deriveTickLimit(corridor(), in, 0).max_ticks, 2 * 10 + 40 + 2);
  in.link_loss = 0.5;  // a move waits for messages both ways: (1 - p)^2 of them get through
  EXPECT_EQ(deriveTickLimit(corridor(), in, 0).max_ticks, 62 * 4);
  in.link_loss = 0.0;
  in.partitions.push_back({{{1}, {2}}, 5, 30});
  EXPECT_EQ(deriveTickLimit(corridor(), in, 0).max_ticks, 62 + 30);
}

TEST(TickLimit, ALateRobotsLaunchTickAndRouteLengthenIt) {
  TickLimitInputs in;
  in.planned_makespan = 4;  // robot 1's plan; robot 2 is not planned at GO
  const Scenario s = corridor("", ", launch_tick: 50");
  EXPECT_EQ(deriveTickLimit(s, in, 0).max_ticks, 2 * (50 + 4) + 40 + 2);
}

TEST(TickLimit, TasksReleasedLaterAndTheirRoutesLengthenIt) {
  // Robots park at their starts. Task 7 at (9, 0) is released at 100: its route is 9 (the
  // farthest cell from it) and all routes shared by 2 robots are (9 + 6) / 2 = 7.
  const Scenario s = parseScenario(
      "map:\n  rows: [\"..........\"]\nrobots:\n  - {id: 1, start: [0, 0]}\n"
      "  - {id: 2, start: [1, 0]}\ntasks:\n  - {id: 7, goal: [9, 0], release_tick: 100}\n"
      "  - {id: 8, pickup: [5, 0], delivery: [4, 0]}\n",
      "tasks.yaml");
  TickLimitInputs in;
  in.planned_makespan = 20;
  const int work = 100 + 9 + (9 + 6) / 2;
  EXPECT_EQ(deriveTickLimit(s, in, 0).max_ticks, 2 * work + 40 + 2);
  EXPECT_GT(deriveTickLimit(s, in, 0).max_ticks, 100 + 2 * 9);
}

TEST(TickLimit, AGivenLimitIsKeptAndTheIdleLimitGrowsWithPatienceAndLoss) {
  TickLimitInputs in;
  in.planned_makespan = 10;
  const TickLimit fixed = deriveTickLimit(corridor(), in, 77);
  EXPECT_EQ(fixed.max_ticks, 77);
  // 200 ms ticks, 10 robots in the lease: 500 + 20 * 10 ms = 4 ticks.
  EXPECT_EQ(fixed.idle_ticks, 40 + 4 * 8 + 2 * 4);
  in.patience_ticks = 20;
  EXPECT_EQ(deriveTickLimit(corridor(), in, 0).idle_ticks, 40 + 80 + 8);
  in.link_loss = 0.5;
  EXPECT_GT(deriveTickLimit(corridor(), in, 0).idle_ticks, 4 * 128);
}

const std::vector<Cell> kStill = {0, 9};

TEST(ProgressWatch, StopsWhenNothingMovedForLongerThanTheIdleLimit) {
  const Scenario s = corridor();
  ProgressWatch w(s, {}, {1000, 10});
  w.observe(0, {0, 9}, 0);
  w.observe(5, {1, 9}, 0);  // robot 1 moved
  for (int t = 6; t <= 15; ++t) {
    w.observe(t, {1, 9}, 0);
    EXPECT_EQ(w.stopCause(t), StopCause::None) << t;
  }
  w.observe(16, {1, 9}, 0);
  EXPECT_EQ(w.lastProgressTick(), 5);
  EXPECT_EQ(w.stopCause(16), StopCause::NoProgress);
  EXPECT_EQ(w.describe(StopCause::NoProgress, 16),
            "no robot moved and no task was done for 11 ticks (since tick 5)");
  w.observe(17, {1, 9}, 1);  // a task done is progress too
  EXPECT_EQ(w.stopCause(17), StopCause::None);
}

TEST(ProgressWatch, NeverStopsForIdlenessWhileTheScheduleHasEventsAhead) {
  // Robot 2 launches at 40 and a task is released at 60: robots waiting for them are not stuck.
  const Scenario s =
      corridor("tasks:\n  - {id: 1, goal: [7, 0], release_tick: 60}\n", ", launch_tick: 40");
  TickLimitInputs in;
  in.kills = {{1, 70}};
  ProgressWatch w(s, in, {1000, 10});
  for (int t = 0; t <= 69; ++t) {
    w.observe(t, {0, kNoCell}, 0);
    ASSERT_EQ(w.stopCause(t), StopCause::None) << t;
  }
  for (int t = 70; t <= 80; ++t)
    w.observe(t, {0, kNoCell}, 0);
  EXPECT_EQ(w.lastProgressTick(), 70);  // the kill
  EXPECT_EQ(w.stopCause(80), StopCause::None);
  w.observe(81, {0, kNoCell}, 0);
  EXPECT_EQ(w.stopCause(81), StopCause::NoProgress);
}

TEST(ProgressWatch, RobotsCutOffByAPartitionMayStandStill) {
  const Scenario s = corridor();
  TickLimitInputs in;
  in.partitions.push_back({{{1}, {2}}, 10, 50});
  ProgressWatch w(s, in, {1000, 10});
  for (int t = 0; t <= 60; ++t) {
    w.observe(t, kStill, 0);
    ASSERT_EQ(w.stopCause(t), StopCause::None) << t;
  }
  w.observe(61, kStill, 0);
  EXPECT_EQ(w.stopCause(61), StopCause::NoProgress);
}

TEST(ProgressWatch, TheTickLimitStopsAMovingFleetToo) {
  const Scenario s = corridor();
  ProgressWatch w(s, {}, {20, 10});
  for (int t = 0; t <= 21; ++t)
    w.observe(t, {t % 2, 9}, 0);
  EXPECT_EQ(w.stopCause(20), StopCause::None);
  EXPECT_EQ(w.stopCause(21), StopCause::TickLimit);
  EXPECT_EQ(w.describe(StopCause::TickLimit, 21), "tick limit 20 reached");
}

}  // namespace
}  // namespace mrp
