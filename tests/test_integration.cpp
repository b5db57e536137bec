// Multi-process runs: mrp-run launches real robot_agent processes that coordinate over DDS.
// Each test has its own DDS domain id so ctest can run them in parallel. Every test checks the
// executed logs itself (not only the runner's report) for collisions.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mrp/cbs.hpp"
#include "multi_process.hpp"

namespace {

namespace fs = std::filesystem;
using mrp_test::MultiProcess;
using mrp_test::RunResult;

TEST_F(MultiProcess, ExplorersMapTheirWorldAndGoBack) {
  const auto r = run("explore-rooms.yaml", 120);
  const auto s = scenario("explore-rooms.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);  // and every robot back at its start
  expectTrueMaps(s, r, s.grid.passableCount());
}

TEST_F(MultiProcess, ExplorersKilledHalfwayLeaveTheirPartToTheSurvivors) {
  const auto r = run("explore-rooms.yaml", 121, "--kill 2:15");
  const auto s = scenario("explore-rooms.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["killed"], 1);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir, /*all_arrive=*/false), 0u);
  // What the survivors reach past the dead robot's cells, every cell of it.
  expectTrueMaps(s, r, r.report["exploration"]["reachable_cells"].get<int>());
}

TEST_F(MultiProcess, ExplorersMapTheirWorldUnderLoss) {
  const auto r = run("explore-rooms.yaml", 122, "--loss 0.2");
  const auto s = scenario("explore-rooms.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
  expectTrueMaps(s, r, s.grid.passableCount());
}

TEST_F(MultiProcess, LectureExampleTwoRobots) {
  const auto r = run("lecture-example.yaml", 61);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  const auto s = scenario("lecture-example.yaml");
  EXPECT_EQ(r.report["collisions"], 0);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
  EXPECT_EQ(r.report["sum_of_costs"], 15);
  expectSameCostsAsInProcess(s, r.report);
}

TEST_F(MultiProcess, CorridorSwapThroughPassingBay) {
  const auto r = run("corridor-bay.yaml", 62);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  const auto s = scenario("corridor-bay.yaml");
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
  expectSameCostsAsInProcess(s, r.report);
  // Robot 2 really used the bay at (5, 2).
  const auto log = mrp::readTrajectoryLog(r.log_dir / "robot-2.log");
  bool bay = false;
  for (const auto& e : log.entries)
    bay |= e.cell == s.grid.cellOf({5, 2});
  EXPECT_TRUE(bay);
}

TEST_F(MultiProcess, TenRobots) {
  expectFaultFreeRun("random-30.yaml", 63, 10);
}

TEST_F(MultiProcess, ThirtyRobots) {
  expectFaultFreeRun("random-30.yaml", 64, 30);
}

TEST_F(MultiProcess, LateJoinerReceivesEveryReservationAndFitsIn) {
  const auto r = run("late-joiner.yaml", 65);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  const auto s = scenario("late-joiner.yaml");
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
  const auto summary = summaryOf(r.log_dir, 6);
  EXPECT_EQ(summary["peers_with_plans"], 5);  // TRANSIENT_LOCAL delivered every plan
  EXPECT_EQ(summary["arrived"], true);
  const auto log = mrp::readTrajectoryLog(r.log_dir / "robot-6.log");
  ASSERT_FALSE(log.entries.empty());
  EXPECT_GE(log.entries.front().tick, 6);  // it was launched at tick 6
  EXPECT_GE(r.report["robots"][5]["planned_arrival_tick"].get<int>(), 6 + 24);
}

TEST_F(MultiProcess, KilledRobotsAreDetectedAndAvoided) {
  // Two robots are SIGKILLed while moving; the others detect them through liveliness, treat
  // them as obstacles for ever and replan around them.
  const auto r = run("random-30.yaml", 67, "--agents 15 --kill 2:4 --kill 7:6");
  const auto s = scenario("random-30.yaml", 15);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["killed"], 2);
  EXPECT_EQ(r.report["collisions"], 0);
  EXPECT_GE(r.report["dead_detection_latency"]["detections"].get<int>(), 1);
  int survivors_done = 0;
  for (const auto& robot : r.report["robots"]) {
    const std::string status = robot["status"];
    survivors_done += status == "arrived" || status == "goal_unreachable";
  }
  EXPECT_EQ(survivors_done, 13);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir, /*all_arrive=*/false), 0u);  // dead robots included
}

TEST_F(MultiProcess, PartitionedMinorityHoldsStillAndEveryoneArrives) {
  // Robots 1-3 cannot hear robots 4-10 from tick 3 to 15. The minority stops (no quorum), the
  // majority declares it dead, plans around where it may be, and goes on; after the partition
  // everyone arrives, without a collision.
  const auto r = run("random-30.yaml", 69, "--agents 10 --partition 1,2,3/4,5,6,7,8,9,10:3:15");
  const auto s = scenario("random-30.yaml", 10);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["arrived"], 10);
  EXPECT_GT(r.report["rtps_messages_partitioned"].get<int>(), 0);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
  for (const int robot : {1, 2, 3}) {
    const auto log =
        mrp::readTrajectoryLog(r.log_dir / ("robot-" + std::to_string(robot) + ".log"));
    // Cut off from tick 3 on, a robot moves at most mrp::kUnconfirmedSteps + 1 steps beyond
    // what the others last confirmed, however late it runs; then it holds until tick 15.
    int moves_while_cut_off = 0;
    for (std::size_t k = 1; k < log.entries.size(); ++k) {
      const auto& e = log.entries[k];
      if (e.tick >= 3 && e.tick <= 15 && e.cell != log.entries[k - 1].cell) ++moves_while_cut_off;
    }
    EXPECT_LE(moves_while_cut_off, mrp::kUnconfirmedSteps + 1) << "robot " << robot;
    // Without a majority it cannot tell the partition from deaths, so it declares none: a
    // majority robot it took for dead would be placed where it was last heard of, while it
    // goes on moving (once one walked into such a robot after the heal).
    const auto summary = summaryOf(r.log_dir, robot);
    EXPECT_TRUE(summary["dead_peers_detected"].empty())
        << "robot " << robot << ": " << summary["dead_peers_detected"].dump();
  }
}

TEST_F(MultiProcess, RobotKilledBehindAPartitionIsPlacedWhereItsSideSawIt) {
  // Robot 5 moves on the majority's side while robots 1-3 cannot hear it, and is killed there at
  // tick 8. After the heal, only the majority knows where it stopped: the minority must learn it
  // from their dead reports before it plans around robot 5, and take no one else for dead.
  const auto r =
      run("random-30.yaml", 77, "--agents 10 --partition 1,2,3/4,5,6,7,8,9,10:3:15 --kill 5:8");
  const auto s = scenario("random-30.yaml", 10);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir, /*all_arrive=*/false), 0u);  // dead robot included
  const auto dead_log = mrp::readTrajectoryLog(r.log_dir / "robot-5.log");
  ASSERT_FALSE(dead_log.entries.empty());
  const mrp::Cell dead_at = dead_log.entries.back().cell;
  const auto seen_at_partition = std::find_if(dead_log.entries.begin(), dead_log.entries.end(),
                                              [](const auto& e) { return e.tick >= 3; });
  ASSERT_NE(seen_at_partition, dead_log.entries.end());
  EXPECT_NE(seen_at_partition->cell, dead_at) << "robot 5 must move while cut off";
  for (const int robot : {1, 2, 3}) {
    const auto summary = summaryOf(r.log_dir, robot);
    ASSERT_EQ(summary["dead_peers_detected"].size(), 1u)
        << "robot " << robot << ": " << summary["dead_peers_detected"].dump();
    EXPECT_EQ(summary["dead_peers_detected"][0]["robot"], 5) << "robot " << robot;
    const auto cells = summary["dead_cells"].get<std::vector<mrp::Cell>>();
    EXPECT_NE(std::find(cells.begin(), cells.end(), dead_at), cells.end())
        << "robot " << robot << " does not know robot 5 may be at " << dead_at;
  }
}

TEST_F(MultiProcess, ARobotWhoseLinkToAPeerSticksRenewsItsReadersAndEveryoneArrives) {
  // The partition outlasted the participant lease of the time (it is infinite now), so the sides
  // rediscovered each other after it. Once in some 150 runs Fast DDS 2.9 then matched robot 8's state writer but delivered none
  // of its reservations to robot 3 again; --stuck-link injects exactly that. Robot 3 sees robot
  // 8 report plans that never come, renews its readers, and the fleet finishes (without the
  // renewal, robots 2 and 8 stood head-on until the tick limit).
  const auto r = run("random-30.yaml", 78,
                     "--agents 10 --partition 1,2,3/4,5,6,7,8,9,10:3:15 --stuck-link 8:3:0");
  const auto s = scenario("random-30.yaml", 10);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["arrived"], 10);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
  EXPECT_GE(summaryOf(r.log_dir, 3)["subscriptions_renewed"].get<int>(), 1);
}

TEST_F(MultiProcess, TwoRobotsThatHearNothingOfEachOtherRenewTheirReadersAndEveryoneArrives) {
  // Once in some 300 runs, after the same partition, Fast DDS 2.9 matched no endpoint between
  // robots 2 and 8 again, while every other robot heard both: robot 2 waited for robot 8's
  // acknowledgement, robot 8 took robot 2 for dead, until the tick limit (8/10 arrived).
  // --stuck-link :all injects exactly that; each robot sees the others hear what it does not,
  // and renews its readers.
  const auto r = run("random-30.yaml", 85,
                     "--agents 10 --partition 1,2,3/4,5,6,7,8,9,10:3:15 "
                     "--stuck-link 8:2:3:all --stuck-link 2:8:3:all");
  const auto s = scenario("random-30.yaml", 10);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["arrived"], 10);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
  for (const int robot : {2, 8})
    EXPECT_GE(summaryOf(r.log_dir, robot)["subscriptions_renewed"].get<int>(), 1) << robot;
}

TEST_F(MultiProcess, APartitionLongerThanAnyLeaseDropsNoParticipantAndEveryoneArrives) {
  // 27 ticks (5.4 s): with a finite participant lease (2 s at N = 10) both sides dropped every
  // participant of the other, once in some runs on one side only, and the links stuck. The
  // participant lease is infinite now; kills are found on the state lease.
  const auto r = run("random-30.yaml", 60, "--agents 10 --partition 1,2,3/4,5,6,7,8,9,10:3:30");
  const auto s = scenario("random-30.yaml", 10);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["arrived"], 10);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
  for (int robot = 1; robot <= 10; ++robot)
    EXPECT_EQ(summaryOf(r.log_dir, robot)["participants_dropped"].get<int>(), 0) << robot;
}

TEST_F(MultiProcess, LossyLinksStillDeliverEveryPlan) {
  // 20 % of every agent's RTPS messages are dropped below DDS reliability.
  const auto r = run("random-30.yaml", 70, "--agents 10 --loss 0.2");
  const auto s = scenario("random-30.yaml", 10);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["arrived"], 10);
  const double dropped = r.report["rtps_messages_dropped"].get<double>();
  const double out = r.report["rtps_messages_out"].get<double>();
  EXPECT_NEAR(dropped / out, 0.2, 0.03);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
}

// ---- the optional coordinator (CBS over DDS) ----

/// Sum of costs of the executed paths, read from the trajectory logs.
std::int64_t executedSumOfCosts(const mrp::Scenario& s, const fs::path& log_dir) {
  std::int64_t soc = 0;
  for (const auto& robot : s.robots) {
    const auto log =
        mrp::readTrajectoryLog(log_dir / ("robot-" + std::to_string(robot.id) + ".log"));
    mrp::Path path;
    for (const auto& e : log.entries)
      path.push_back(e.cell);
    soc += mrp::pathCost(path);
  }
  return soc;
}

std::int64_t optimalSumOfCosts(const mrp::Scenario& s) {
  const mrp::Instance instance = s.instance();
  mrp::DistanceCache distances(instance.grid);
  const auto result = mrp::solveCbs(instance, distances);
  EXPECT_TRUE(result.plan.solved());
  return result.plan.sum_of_costs;
}

TEST_F(MultiProcess, CoordinatedRunExecutesTheCbsOptimum) {
  const auto r = run("random-30.yaml", 71, "--agents 12 --coordinator");
  const auto s = scenario("random-30.yaml", 12);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["coordinator"]["robots_on_its_plan"], 12);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
  const std::int64_t optimum = optimalSumOfCosts(s);
  EXPECT_EQ(executedSumOfCosts(s, r.log_dir), optimum);
  EXPECT_EQ(r.report["coordinator"]["solution_sum_of_costs"], optimum);
}

TEST_F(MultiProcess, CoordinatorKilledBeforePlanningRobotsPlanThemselves) {
  const auto r = run("random-30.yaml", 72, "--agents 12 --coordinator --kill-coordinator launch");
  const auto s = scenario("random-30.yaml", 12);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["coordinator"]["killed"], true);
  EXPECT_EQ(r.report["coordinator"]["robots_on_its_plan"], 0);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
  expectSameCostsAsInProcess(s, r.report);  // the decentralized prioritized plans
}

TEST_F(MultiProcess, CoordinatorKilledWhileSolvingRobotsPlanThemselves) {
  // It stalls 2 s before solving (a slow solver) and is killed once it says it is solving.
  const auto r = run("random-30.yaml", 73,
                     "--agents 12 --coordinator --kill-coordinator solving "
                     "--coordinator-stall-ms 2000");
  const auto s = scenario("random-30.yaml", 12);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["coordinator"]["killed"], true);
  EXPECT_EQ(r.report["coordinator"]["robots_on_its_plan"], 0);
  const auto said = r.report["coordinator"]["output"].dump();
  EXPECT_NE(said.find("solving"), std::string::npos) << said;
  EXPECT_EQ(said.find("published"), std::string::npos) << said;
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
  expectSameCostsAsInProcess(s, r.report);
}

// Teams (docs/teams.md): robot processes that hear no other robot. With --comm-off every
// datagram from a robot to another robot is dropped below DDS; only the runner, the world model
// that plays their sensors, hears them.

/// Every team of the report where it ends, the runner's verdict checked against the logs, and
/// no robot-to-robot datagram got out.
void expectTeamsArrivedWithoutTalking(const mrp::Scenario& s, const RunResult& r,
                                      std::size_t killed) {
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  ASSERT_TRUE(r.report.contains("teams")) << r.report.dump(2);
  EXPECT_TRUE(r.report["comm_off"].get<bool>());
  std::size_t alive = 0;
  for (const auto& t : r.report["teams"]) {
    EXPECT_EQ(t["arrived"], t["alive"]) << t.dump();
    EXPECT_GT(t["arrival_tick"].get<int>(), 0) << t.dump();
    alive += t["alive"].get<std::size_t>();
  }
  EXPECT_EQ(alive + killed, s.robots.size());
  int cut = 0;
  for (const auto& robot : s.robots) {
    std::ifstream in(r.log_dir / ("robot-" + std::to_string(robot.id) + ".summary.json"));
    if (!in) continue;  // killed
    const auto summary = nlohmann::json::parse(in);
    EXPECT_TRUE(summary["comm_off"].get<bool>());
    cut += summary["rtps_messages_cut"].get<int>();
  }
  EXPECT_GT(cut, 0);  // discovery tried, and was cut
}

TEST_F(MultiProcess, ATeamOfSixWithoutCommunicationGoesThroughACorridorAndReforms) {
  const auto r = run("team-corridor-6.yaml", 74, "--comm-off");
  const auto s = scenario("team-corridor-6.yaml");
  expectTeamsArrivedWithoutTalking(s, r, 0);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);  // and every robot in its slot at the goal
  EXPECT_EQ(r.report["teams"][0]["final_leader"], 1);
  EXPECT_EQ(r.report["perception"]["views_lost"], 0);
}

TEST_F(MultiProcess, ATeamWhoseLeaderIsKilledHalfwayAgreesOnTheNextAndArrives) {
  // Halfway through the corridor run (96 ticks fault-free): the leader's process is killed,
  // its body stays where its log ends, the first member sees it dead and leads the rest.
  const auto r = run("team-corridor-6.yaml", 75, "--comm-off --kill 1:48");
  const auto s = scenario("team-corridor-6.yaml");
  expectTeamsArrivedWithoutTalking(s, r, 1);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir, false), 0u);
  const auto& team = r.report["teams"][0];
  EXPECT_EQ(team["alive"], 5);
  EXPECT_EQ(team["final_leader"], 2);
  EXPECT_FALSE(fs::exists(r.log_dir / "robot-1.summary.json"));  // it died, it did not leave
}

TEST_F(MultiProcess, TwoTeamsCrossInOppositeDirectionsWithoutCommunication) {
  const auto r = run("team-crossing.yaml", 76, "--comm-off");
  const auto s = scenario("team-crossing.yaml");
  expectTeamsArrivedWithoutTalking(s, r, 0);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir, false), 0u);
  EXPECT_EQ(r.report["teams"].size(), 2u);
}

TEST_F(MultiProcess, WithCommunicationTheTeamElectsTheNextLeaderOverDdsByMajority) {
  // Communication on: the members learn the leader's death from DDS (its state writer's
  // liveliness) even where their sensors cannot see it, vote for robot 2 on mrp/team_votes,
  // and a quorum of the team elects it.
  const auto r = run("team-corridor-6.yaml", 79, "--kill 1:48");
  const auto s = scenario("team-corridor-6.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_FALSE(r.report["comm_off"].get<bool>());
  EXPECT_EQ(collisionsInLogs(s, r.log_dir, false), 0u);
  EXPECT_EQ(r.report["teams"][0]["arrived"], 5);
  EXPECT_EQ(r.report["teams"][0]["final_leader"], 2);
  for (const auto& robot : s.robots) {
    if (robot.id == 1) continue;
    const auto summary = summaryOf(r.log_dir, static_cast<int>(robot.id));
    EXPECT_EQ(summary["elected"], 2) << "robot " << robot.id;
    const auto dead = summary["believed_dead"].get<std::vector<int>>();
    EXPECT_NE(std::find(dead.begin(), dead.end(), 1), dead.end()) << "robot " << robot.id;
  }
}

TEST_F(MultiProcess, WithCommunicationTheSecondLeaderPlansAgainstTheFirstLeadersPlan) {
  // Communication on: leader 1 plans by SIPP and publishes its plan; leader 5 waits for it,
  // plans against it, and the runner starts the teams once both plans are out.
  const auto r = run("team-crossing.yaml", 90);
  const auto s = scenario("team-crossing.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir, false), 0u);
  for (const auto& t : r.report["teams"])
    EXPECT_EQ(t["arrived"], t["alive"]) << t.dump();
  EXPECT_EQ(summaryOf(r.log_dir, 1)["planned_against"], nlohmann::json::array());
  EXPECT_EQ(summaryOf(r.log_dir, 5)["planned_against"], nlohmann::json::array({1}));
  EXPECT_GT(summaryOf(r.log_dir, 5)["planned_arrival_tick"].get<int>(), 0);
  EXPECT_EQ(summaryOf(r.log_dir, 6)["planned_arrival_tick"], -1);  // members plan nothing
}

TEST_F(MultiProcess, ATeamAndPlanningRobotsCrossEachOthersWaysWithoutACollision) {
  // A team of 4 moving by what it sees, 6 planning robots across its way and head-on along
  // its row: each robot process is the one of its kind, and all arrive.
  const auto r = run("team-beside-planners.yaml", 86);
  const auto s = scenario("team-beside-planners.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["arrived"], 10);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir, false), 0u);
  EXPECT_EQ(r.report["teams"][0]["arrived"], 4);
  int waits = 0;  // ticks the planning robots 5 to 10 waited on account of a team robot
  for (int id = 5; id <= 10; ++id) {
    const auto w = summaryOf(r.log_dir, id)["waiting_by_reason"];
    waits += w.value("occupied", 0) + w.value("no view of the team robots yet", 0);
  }
  EXPECT_GT(waits, 0);  // they did meet
  // Its peers are the other planning robots only: the team leader's route is not a plan of
  // theirs.
  EXPECT_EQ(summaryOf(r.log_dir, 5)["peers_with_plans"], 5);
  EXPECT_EQ(summaryOf(r.log_dir, 2)["planned_arrival_tick"], -1);  // a member plans nothing
}

TEST_F(MultiProcess, MarketRobotsDoEveryTaskOnceOnTheWayOfATeam) {
  // 4 market robots share out 8 tasks, most of them on the team's way, do them and park; the
  // team robots do none.
  const auto r = run("team-beside-market.yaml", 88);
  const auto s = scenario("team-beside-market.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["tasks_done"], 8);
  EXPECT_EQ(r.report["tasks_lost"], 0);
  EXPECT_EQ(r.report["tasks_doubled"], 0);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir, false), 0u);
  EXPECT_EQ(r.report["teams"][0]["arrived"], 4);
  for (int id = 1; id <= 4; ++id)
    EXPECT_FALSE(fs::exists(r.log_dir / ("robot-" + std::to_string(id) + ".tasks.log"))) << id;
}

TEST_F(MultiProcess, ExplorersMapRoomsOffACorridorThatATeamCrosses) {
  // 3 explorers map the rooms and the corridor, the team crosses to the stub at its end; the
  // team robots give way to an explorer waiting beside them, and map nothing.
  const auto r = run("team-beside-explorers.yaml", 91);
  const auto s = scenario("team-beside-explorers.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["arrived"], 7);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir, false), 0u);
  EXPECT_EQ(r.report["teams"][0]["arrived"], 4);
  EXPECT_EQ(r.report["exploration"]["complete_and_correct"], true);
  EXPECT_EQ(r.report["exploration"]["survivors"].size(), 3u);  // the explorers only
}

TEST_F(MultiProcess, BesidePlanningRobotsATeamWithoutCommunicationLosesItsLeaderAndGoesOn) {
  // --comm-off cuts the team robots' datagrams to every robot; the planning robots still see
  // them. The leader dies at tick 12, a planning robot at tick 8.
  const auto r = run("team-beside-planners.yaml", 87, "--comm-off --kill 1:12 --kill 9:8");
  const auto s = scenario("team-beside-planners.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["killed"], 2);
  EXPECT_EQ(r.report["arrived"], 8);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir, false), 0u);
  EXPECT_EQ(r.report["teams"][0]["final_leader"], 2);
  EXPECT_GT(summaryOf(r.log_dir, 2)["rtps_messages_cut"].get<int>(), 0);
}

}  // namespace
