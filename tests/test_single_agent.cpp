#include <gtest/gtest.h>

#include <random>

#include "mrp/single_agent_planner.hpp"
#include "random_instances.hpp"

namespace mrp {
namespace {

/// A plan is feasible against the table: starts right, moves legally, never enters a reserved
/// cell or swaps, and ends at the goal when the goal stays free for ever.
void expectFeasible(const ReservationTable& table, const SingleAgentQuery& q,
                    const SingleAgentResult& r) {
  ASSERT_TRUE(r.solved());
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), q.start);
  EXPECT_EQ(r.path.back(), q.goal);
  EXPECT_EQ(r.arrival_tick, q.start_tick + static_cast<int>(r.path.size()) - 1);
  for (std::size_t k = 0; k < r.path.size(); ++k) {
    const int t = q.start_tick + static_cast<int>(k);
    EXPECT_TRUE(table.vertexFree(r.path[k], t)) << "reserved cell entered at tick " << t;
    if (k > 0) {
      EXPECT_TRUE(r.path[k] == r.path[k - 1] || table.grid().adjacent(r.path[k - 1], r.path[k]));
      EXPECT_TRUE(table.moveFree(r.path[k - 1], r.path[k], t - 1)) << "swap at tick " << t - 1;
    }
  }
  EXPECT_TRUE(table.freeFrom(q.goal, r.arrival_tick));
}

TEST(SingleAgent, SippAndSpaceTimeAStarAgreeOnRandomQueries) {
  std::mt19937_64 rng(20261213);
  int queries = 0;
  int solved = 0;
  int delayed = 0;  // queries where reservations made the robot arrive later than alone
  for (int map = 0; map < 25; ++map) {
    std::uniform_int_distribution<int> side(6, 18);
    const Grid grid = test::randomGrid(side(rng), side(rng), 0.2, rng);
    for (int q = 0; q < 24; ++q) {
      ReservationTable table(grid);
      std::uniform_int_distribution<int> walkers(1, 12);
      std::uniform_int_distribution<int> length(1, 30);
      const int n = walkers(rng);
      for (int w = 0; w < n; ++w) {
        std::uniform_int_distribution<int> first(0, 6);
        table.reservePath(test::randomWalk(grid, length(rng), rng), first(rng));
      }
      const auto instance = test::randomInstance(grid, 1, rng);
      std::uniform_int_distribution<int> start_tick(0, 3);
      const SingleAgentQuery query{instance.agents[0].start, instance.agents[0].goal,
                                   start_tick(rng)};
      const DistanceTable h(grid, query.goal);
      const auto sipp = planSipp(table, h, query);
      const auto astar = planSpaceTimeAStar(table, h, query);
      ++queries;
      ASSERT_EQ(sipp.status, astar.status) << "map " << map << " query " << q;
      if (!sipp.solved()) {
        // Both report failure only where the start is taken or the goal is blocked for ever, or
        // every way is cut off; A* proves the latter by exhausting its bounded space.
        continue;
      }
      ++solved;
      EXPECT_EQ(sipp.arrival_tick, astar.arrival_tick) << "map " << map << " query " << q;
      delayed += sipp.arrival_tick > query.start_tick + h.at(query.start);
      expectFeasible(table, query, sipp);
      expectFeasible(table, query, astar);
      EXPECT_LE(sipp.stats.expansions, astar.stats.expansions + 1);
    }
  }
  EXPECT_GE(queries, 500);
  // The check is only meaningful if most queries are solved and many had to dodge someone.
  EXPECT_GE(solved, queries * 6 / 10);
  EXPECT_GE(delayed, solved / 10);
  RecordProperty("queries", queries);
  RecordProperty("solved", solved);
  RecordProperty("delayed", delayed);
}

TEST(SingleAgent, WaitsInBayInsteadOfSwappingInCorridor) {
  // Row 0: corridor; cell (2,1) is a bay below the corridor.
  const Grid grid(5, 2, {1, 1, 1, 1, 1, 0, 0, 1, 0, 0});
  ReservationTable table(grid);
  table.reservePath({4, 3, 2, 1, 0}, 3);  // someone sweeps right to left from tick 3
  const DistanceTable h(grid, 4);
  const SingleAgentQuery q{0, 4, 0};
  const auto sipp = planSipp(table, h, q);
  const auto astar = planSpaceTimeAStar(table, h, q);
  // Going straight would swap with the other robot in the corridor: it must duck into the bay.
  ASSERT_TRUE(sipp.solved());
  ASSERT_TRUE(astar.solved());
  EXPECT_EQ(sipp.arrival_tick, astar.arrival_tick);
  expectFeasible(table, q, sipp);
  EXPECT_EQ(sipp.arrival_tick, 8);  // 0,1,2,bay at 3, back to 2 at 6, 3, 4
}

TEST(SingleAgent, NoPathWhenStartTakenGoalBlockedOrCutOff) {
  const Grid grid(3, 1, {1, 1, 1});
  const DistanceTable h(grid, 2);
  {
    ReservationTable table(grid);
    table.reserveVertex(0, 0);
    EXPECT_EQ(planSipp(table, h, {0, 2, 0}).status, PlanStatus::NoPath);
    EXPECT_EQ(planSpaceTimeAStar(table, h, {0, 2, 0}).status, PlanStatus::NoPath);
  }
  {
    ReservationTable table(grid);
    table.reserveForever(2, 10);
    EXPECT_EQ(planSipp(table, h, {0, 2, 0}).status, PlanStatus::NoPath);
    EXPECT_EQ(planSpaceTimeAStar(table, h, {0, 2, 0}).status, PlanStatus::NoPath);
  }
  {
    ReservationTable table(grid);
    table.reserveForever(1, 0);  // a dead robot in the only corridor
    EXPECT_EQ(planSipp(table, h, {0, 2, 0}).status, PlanStatus::NoPath);
    EXPECT_EQ(planSpaceTimeAStar(table, h, {0, 2, 0}).status, PlanStatus::NoPath);
  }
  const Grid split(3, 1, {1, 0, 1});
  const DistanceTable unreachable(split, 2);
  ReservationTable table(split);
  EXPECT_EQ(planSipp(table, unreachable, {0, 2, 0}).status, PlanStatus::NoPath);
  EXPECT_EQ(planSpaceTimeAStar(table, unreachable, {0, 2, 0}).status, PlanStatus::NoPath);
}

TEST(SingleAgent, MustLeaveGoalAndComeBackWhenSomeonePassesLater) {
  // Corridor 0..4 with a bay under cell 2; our goal is 2, another robot passes 2 at tick 6.
  const Grid grid(5, 2, {1, 1, 1, 1, 1, 0, 0, 1, 0, 0});
  ReservationTable table(grid);
  table.reservePath({0, 0, 0, 0, 0, 1, 2, 3, 4}, 0);
  const DistanceTable h(grid, 2);
  const SingleAgentQuery q{4, 2, 0};
  const auto sipp = planSipp(table, h, q);
  const auto astar = planSpaceTimeAStar(table, h, q);
  ASSERT_TRUE(sipp.solved());
  EXPECT_EQ(sipp.arrival_tick, astar.arrival_tick);
  expectFeasible(table, q, sipp);
  expectFeasible(table, q, astar);
  EXPECT_GE(sipp.arrival_tick, 7);
}

TEST(SingleAgent, ExpiredDeadlineTimesOut) {
  const Grid grid(3, 1, {1, 1, 1});
  const DistanceTable h(grid, 2);
  ReservationTable table(grid);
  const auto past = Deadline::inSeconds(-1.0);
  EXPECT_EQ(planSipp(table, h, {0, 2, 0}, past).status, PlanStatus::Timeout);
  EXPECT_EQ(planSpaceTimeAStar(table, h, {0, 2, 0}, past).status, PlanStatus::Timeout);
}

TEST(SingleAgent, StartAtFreeGoalIsImmediate) {
  const Grid grid(3, 1, {1, 1, 1});
  const DistanceTable h(grid, 1);
  ReservationTable table(grid);
  const auto r = planSipp(table, h, {1, 1, 5});
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.arrival_tick, 5);
  EXPECT_EQ(r.path, (Path{1}));
}

}  // namespace
}  // namespace mrp
