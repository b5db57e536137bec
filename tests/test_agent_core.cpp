// The agent core's parts without DDS and without a clock (mrp/agent/): failure detection with
// quorum and dead reports, acknowledged plan switches, the execution gate, the reservation
// table a robot plans against, and the whole core driven by hand.
#include <gtest/gtest.h>

#include <random>

#include "mrp/agent/agent_core.hpp"
#include "mrp/agent/delivery_watch.hpp"
#include "mrp/agent/execution_gate.hpp"
#include "mrp/agent/failure_detector.hpp"
#include "mrp/agent/peer_updates.hpp"
#include "mrp/agent/plan_switch.hpp"
#include "mrp/agent/reservation_builder.hpp"
#include "mrp/agent/team_robots.hpp"

namespace mrp::agent {
namespace {

/// A fleet of `n` whose quorum is a strict majority (no tie broken by id).
Quorum majorityOf(std::size_t n) {
  return {n, std::nullopt};
}

using std::chrono::milliseconds;

const Time t0 = Time(std::chrono::seconds(1767225600));

/// A state sample of robot `id` at `tick` in `cell`, having seen `seen`.
StateMsg state(RobotId id, int tick, Cell cell, std::vector<std::pair<RobotId, SeenOf>> seen = {},
               std::uint32_t executing = 0, int step = -1) {
  StateMsg s;
  s.robot = id;
  s.tick = tick;
  s.cell = cell;
  s.plan_version = executing;
  s.latest_plan_version = executing;
  s.step_index = step;
  auto list = std::make_shared<SeenList>();
  list->entries = std::move(seen);
  s.seen = std::move(list);
  return s;
}

class Detector : public ::testing::Test {
 protected:
  // Robot 1 of a fleet of 5; the lease on states is 1 s (three before the start).
  FleetIds fleet_{{1, 2, 3, 4, 5}};
  PeerTable peers_{1, fleet_, {0, 1}};
  FailureDetector detector_{1, majorityOf(5), milliseconds(1000)};

  void hear(RobotId id, Time at, std::vector<std::pair<RobotId, SeenOf>> seen = {}) {
    recordState(peers_.peer(id), state(id, 3, static_cast<Cell>(id), std::move(seen)), at);
  }
};

TEST_F(Detector, APeerSilentForALeaseIsDeadWhileTheMajorityIsHeard) {
  for (RobotId id = 2; id <= 5; ++id)
    hear(id, t0);
  EXPECT_TRUE(detector_.detect(peers_, t0, true).empty());
  for (RobotId id = 2; id <= 4; ++id)
    hear(id, t0 + milliseconds(900));
  EXPECT_TRUE(detector_.detect(peers_, t0 + milliseconds(999), true).empty());
  EXPECT_EQ(detector_.detect(peers_, t0 + milliseconds(1001), true), std::vector<RobotId>{5});
  EXPECT_FALSE(peers_.find(5)->alive);
  EXPECT_TRUE(peers_.changed().count(5));
}

TEST_F(Detector, TheMinorityOfAPartitionDeclaresNobodyDead) {
  // We hear robot 2 only: 2 of 5 is no majority, so robots 3-5 may be alive on the other side.
  for (RobotId id = 2; id <= 5; ++id)
    hear(id, t0);
  hear(2, t0 + milliseconds(1500));
  EXPECT_FALSE(detector_.hearsMajority(peers_, t0 + milliseconds(1600), true));
  EXPECT_TRUE(detector_.detect(peers_, t0 + milliseconds(5000), true).empty());
  for (RobotId id = 3; id <= 5; ++id)
    EXPECT_TRUE(peers_.find(id)->alive);
}

TEST_F(Detector, AWriterLostWhileCutOffIsNotDeadUntilAFreshLeaseAfterTheHeal) {
  // Cut off (we hear robot 2 only), robot 4's writer is lost; then the majority is heard again.
  // The transport's late loss of robot 4 does not make it dead yet: it gets a fresh lease from
  // the heal, and reports within it keep it alive.
  for (RobotId id = 2; id <= 5; ++id)
    hear(id, t0);
  EXPECT_TRUE(detector_.detect(peers_, t0, true).empty());
  hear(2, t0 + milliseconds(1500));
  EXPECT_TRUE(detector_.detect(peers_, t0 + milliseconds(1600), true).empty());
  const Time heal = t0 + milliseconds(2000);
  hear(2, heal);
  hear(3, heal);
  hear(5, heal);
  EXPECT_FALSE(detector_.writerLost(peers_, 4, heal + milliseconds(10), true));
  EXPECT_TRUE(detector_.detect(peers_, heal + milliseconds(500), true).empty());
  EXPECT_TRUE(peers_.find(4)->alive);
  // Still silent a lease after the heal: now it is dead, by the transport or the lease.
  for (RobotId id : {2, 3, 5})
    hear(id, heal + milliseconds(900));
  EXPECT_TRUE(detector_.writerLost(peers_, 4, heal + milliseconds(1100), true));
  EXPECT_FALSE(peers_.find(4)->alive);
}

TEST_F(Detector, BeforeTheStartTheLeaseIsLonger) {
  // Three leases (and at least 2 s + 100 ms a robot).
  for (RobotId id = 2; id <= 5; ++id)
    hear(id, t0);
  EXPECT_TRUE(detector_.detect(peers_, t0, false).empty());
  for (RobotId id = 2; id <= 4; ++id)
    hear(id, t0 + milliseconds(2500));
  EXPECT_TRUE(detector_.detect(peers_, t0 + milliseconds(2900), false).empty());
  EXPECT_EQ(detector_.detect(peers_, t0 + milliseconds(3100), false), std::vector<RobotId>{5});
}

TEST_F(Detector, ADeathWaitsForTheReportOfAPeerWithMoreNewsOfIt) {
  // Robot 2 saw robot 5 executing plan 1 at step 4; we last heard it before it started.
  for (RobotId id = 2; id <= 5; ++id)
    hear(id, t0);
  EXPECT_TRUE(detector_.detect(peers_, t0, true).empty());
  const Time later = t0 + milliseconds(1500);
  for (RobotId id = 3; id <= 4; ++id)
    hear(id, later);
  hear(2, later, {{5, SeenOf{1, 1, 4}}});
  EXPECT_TRUE(detector_.detect(peers_, later, true).empty());
  EXPECT_TRUE(detector_.deathsAwaitingReports().count(5));
  // Its report comes: robot 5 may be in cells 7 or 8.
  peers_.peer(5).reported_dead.record(2, SeenOf{1, 1, 4}, {7, 8});
  EXPECT_EQ(detector_.detect(peers_, later, true), std::vector<RobotId>{5});
  const std::vector<Cell> dead = peers_.find(5)->deadCells();
  EXPECT_NE(std::find(dead.begin(), dead.end(), 8), dead.end());
}

TEST_F(Detector, SilentPeersAreReportedAfterHalfALeaseAndOnlyWhenThatChanges) {
  for (RobotId id = 2; id <= 5; ++id)
    hear(id, t0);
  for (RobotId id = 2; id <= 4; ++id)
    hear(id, t0 + milliseconds(400));
  EXPECT_FALSE(detector_.report(peers_, t0 + milliseconds(450), true));
  const auto report = detector_.report(peers_, t0 + milliseconds(600), true);
  ASSERT_TRUE(report);
  ASSERT_EQ(report->dead.size(), 1u);
  EXPECT_EQ(report->dead[0].robot, 5u);
  EXPECT_FALSE(detector_.report(peers_, t0 + milliseconds(700), true));  // nothing new
}

TEST(PlanSwitchTest, ANewPlanIsExecutedOnlyOnceEveryLivePeerHoldsIt) {
  const FleetIds fleet({1, 2, 3});
  PeerTable peers(1, fleet, {0, 1});
  PlanSwitch plans;
  const OwnPlan& p = plans.propose(OwnPlan{1, {0, 1}, 0, TimedPath{0, {0, 1, 2}}});
  EXPECT_EQ(p.version, 1u);
  // Peers never heard of do not count; a heard peer must acknowledge.
  EXPECT_TRUE(plans.acknowledgedByAll(peers, 1, 1));
  recordState(peers.peer(2), state(2, -1, 5), t0);
  EXPECT_FALSE(plans.switchIfAcknowledged(peers, 1));
  recordState(peers.peer(2), state(2, -1, 5, {{1, SeenOf{1, 0, -1}}}), t0);
  recordState(peers.peer(3), state(3, -1, 6), t0);
  EXPECT_FALSE(plans.switchIfAcknowledged(peers, 1));
  peers.peer(3).alive = false;  // a dead peer is not waited for
  EXPECT_TRUE(plans.switchIfAcknowledged(peers, 1));
  ASSERT_TRUE(plans.executing());
  EXPECT_EQ(plans.executing()->version, 1u);
  EXPECT_FALSE(plans.pending());
}

TEST(PlanSwitchTest, TheFirstPeerNotHoldingOurPendingPlanIsNamed) {
  const FleetIds fleet({1, 2, 3, 4});
  PeerTable peers(1, fleet, {0, 1});
  PlanSwitch plans;
  EXPECT_EQ(plans.firstUnacknowledging(peers, 1), 0u);  // nothing pending
  plans.propose(OwnPlan{1, {0, 1}, 0, TimedPath{0, {0, 1}}});
  recordState(peers.peer(4), state(4, -1, 6), t0);
  recordState(peers.peer(3), state(3, -1, 5), t0);
  recordState(peers.peer(2), state(2, -1, 7, {{1, SeenOf{1, 0, -1}}}), t0);
  EXPECT_EQ(plans.firstUnacknowledging(peers, 1), 3u);
  peers.peer(3).alive = false;
  EXPECT_EQ(plans.firstUnacknowledging(peers, 1), 4u);
  recordState(peers.peer(4), state(4, -1, 6, {{1, SeenOf{1, 0, -1}}}), t0);
  EXPECT_EQ(plans.firstUnacknowledging(peers, 1), 0u);
}

/// Robot 2 reports (in its state at `at`) that its latest plan is `version`.
void reportsPlan(PeerTable& peers, std::uint32_t version, Time at) {
  StateMsg s = state(2, 5, 7);
  s.latest_plan_version = version;
  recordState(peers.peer(2), s, at);
}

TEST(DeliveryWatchTest, APlanReportedButNeverReceivedRenewsTheSubscriptionsWithBackoff) {
  const FleetIds fleet({1, 2});
  PeerTable peers(1, fleet, {0, 1});
  DeliveryWatch watch(milliseconds(2000));
  const Duration recent = milliseconds(1000);
  Time now = t0;
  const auto advance = [&](int ms) {
    now += milliseconds(ms);
    reportsPlan(peers, 3, now);  // its states keep coming
    return watch.renewDue(peers, now, recent, 10);
  };
  reportsPlan(peers, 3, now);
  EXPECT_FALSE(watch.renewDue(peers, now, recent, 10));
  EXPECT_FALSE(advance(1999));
  EXPECT_TRUE(advance(1));
  EXPECT_EQ(watch.renewals(), 1);
  // Still missing: the next renewal waits twice as long.
  EXPECT_FALSE(advance(3999));
  EXPECT_TRUE(advance(1));
  EXPECT_EQ(watch.renewals(), 2);
}

TEST(DeliveryWatchTest, APlanThatArrivesOrAPeerGoneSilentRenewsNothing) {
  const FleetIds fleet({1, 2});
  PeerTable peers(1, fleet, {0, 1});
  DeliveryWatch watch(milliseconds(2000));
  const Duration recent = milliseconds(1000);
  reportsPlan(peers, 3, t0);
  EXPECT_FALSE(watch.renewDue(peers, t0, recent, 10));
  // Its plan 3 arrives late but within the patience: the clock starts again at the next miss.
  peers.peer(2).plans[3] = TimedPath{0, {7, 8}};
  EXPECT_FALSE(watch.renewDue(peers, t0 + milliseconds(1500), recent, 10));
  reportsPlan(peers, 4, t0 + milliseconds(1500));
  EXPECT_FALSE(watch.renewDue(peers, t0 + milliseconds(3000), recent, 10));
  // Silent (a partition, or dead): its plans cannot come, and nothing is stuck.
  EXPECT_FALSE(watch.renewDue(peers, t0 + milliseconds(9000), recent, 10));
  EXPECT_EQ(watch.renewals(), 0);
}

TEST(DeliveryWatchTest, APeerSilentToUsThatAnotherHearsRenewsTheSubscriptions) {
  // Robot 1 last heard robot 2 at tick 3; robot 3 keeps hearing it (its seen list says when).
  const FleetIds fleet({1, 2, 3});
  PeerTable peers(1, fleet, {0, 1});
  DeliveryWatch watch(milliseconds(2000));
  const Duration recent = milliseconds(1000);
  recordState(peers.peer(2), state(2, 3, 7), t0);
  const auto robot3Heard = [&](int heard_tick, Time at) {
    recordState(peers.peer(3), state(3, heard_tick, 5, {{2, SeenOf{0, 0, -1, heard_tick}}}), at);
    return watch.renewDue(peers, at, recent, 10);
  };
  // Within a lease of our last news (10 ticks), robot 3's is no sign: we may have lost a few.
  EXPECT_FALSE(robot3Heard(13, t0 + milliseconds(2000)));
  EXPECT_FALSE(robot3Heard(14, t0 + milliseconds(2200)));
  EXPECT_FALSE(robot3Heard(24, t0 + milliseconds(4199)));
  EXPECT_TRUE(robot3Heard(25, t0 + milliseconds(4200)));
  EXPECT_EQ(watch.renewals(), 1);
  // Taken for dead by us, and still heard by robot 3: the same sign.
  peers.peer(2).alive = false;
  EXPECT_FALSE(robot3Heard(44, t0 + milliseconds(8199)));
  EXPECT_TRUE(robot3Heard(45, t0 + milliseconds(8200)));
}

TEST(DeliveryWatchTest, ADeadPeerWhoseLastStatesOnlyOthersGotRenewsNothing) {
  const FleetIds fleet({1, 2, 3});
  PeerTable peers(1, fleet, {0, 1});
  DeliveryWatch watch(milliseconds(2000));
  const Duration recent = milliseconds(1000);
  recordState(peers.peer(2), state(2, 3, 7), t0);
  peers.peer(2).alive = false;
  // Robot 3 got robot 2's states up to tick 12; robot 2 died there, robot 3 goes on.
  for (int tick = 13; tick < 100; ++tick) {
    const Time at = t0 + milliseconds(200 * tick);
    recordState(peers.peer(3), state(3, tick, 5, {{2, SeenOf{0, 0, -1, 12}}}), at);
    EXPECT_FALSE(watch.renewDue(peers, at, recent, 10)) << tick;
  }
  // A peer we do not hear any more is no witness either.
  recordState(peers.peer(3), state(3, 100, 5, {{2, SeenOf{0, 0, -1, 99}}}), t0);
  EXPECT_FALSE(watch.renewDue(peers, t0 + milliseconds(30000), recent, 10));
  EXPECT_EQ(watch.renewals(), 0);
}

/// Robot 2 as robot 1 sees it: heard, reported in `cell`, having seen robot 1's plan 1 executed
/// up to `seen_step`.
PeerView heardPeer(Cell cell, int seen_step) {
  PeerView p;
  p.id = 2;
  p.priority = {0, 2};
  p.has_state = true;
  p.cell = cell;
  p.setSeen({{1, SeenOf{1, 1, seen_step}}});
  return p;
}

/// Robot 2 in cell 2 of the corridor 0-1-2-3, executing its plan 1: it leaves for 3 at tick 1.
PeerView leaderInCell2() {
  PeerView leader = heardPeer(2, 0);
  leader.plans[1] = TimedPath{0, {2, 2, 3}};
  leader.executing_version = 1;
  leader.step_index = 0;
  return leader;
}

TEST(ExecutionGateTest, AMoveWaitsForPrecedenceAndPlannedWaitsCostNoTime) {
  // We plan to wait in cell 1, then enter 2.
  const OwnPlan own{1, {0, 1}, 1, TimedPath{0, {0, 1, 1, 2, 3}}};
  PeerView leader = leaderInCell2();
  Progress progress;
  progress.cell = 0;
  std::optional<MoveBlock> block;
  EXPECT_TRUE(tryAdvance(progress, own, 1, {&leader}, majorityOf(2), false, block));  // to cell 1
  EXPECT_EQ(progress.cell, 1);
  // At tick 3 the planned wait at 1 (step 2) is due already: the move to 2 is considered, and
  // blocked while the leader is reported in 2.
  EXPECT_FALSE(tryAdvance(progress, own, 3, {&leader}, majorityOf(2), false, block));
  ASSERT_TRUE(block);
  EXPECT_EQ(block->reason(), "occupied");
  EXPECT_EQ(progress.step, 2);
  leader.step_index = 2;
  leader.cell = 3;
  leader.setSeen({{1, SeenOf{1, 1, 2}}});
  EXPECT_FALSE(
      tryAdvance(progress, own, 3, {&leader}, majorityOf(2), true, block));  // the tick is over
  EXPECT_EQ(block->reason(), "late: the tick was over");
  EXPECT_TRUE(tryAdvance(progress, own, 3, {&leader}, majorityOf(2), false, block));
  EXPECT_EQ(progress.cell, 2);
}

TEST(ExecutionGateTest, ALateRobotEntersItsStartOnlyWhenNobodyIsThere) {
  const OwnPlan own{1, {0, 1}, 1, TimedPath{4, {5, 6}}};
  PeerView other = heardPeer(5, -1);
  Progress progress;
  progress.entered = false;
  progress.cell = kNoCell;
  std::optional<MoveBlock> block;
  EXPECT_FALSE(
      tryAdvance(progress, own, 3, {&other}, majorityOf(2), false, block));  // before its tick
  EXPECT_FALSE(tryAdvance(progress, own, 4, {&other}, majorityOf(2), false, block));
  EXPECT_EQ(block->reason(), "occupied");
  other.cell = 7;
  EXPECT_TRUE(tryAdvance(progress, own, 4, {&other}, majorityOf(2), false, block));
  EXPECT_TRUE(progress.entered);
  EXPECT_EQ(progress.cell, 5);
}

TEST(ExecutionGateTest, NoMoveWhileAPeerExecutesAPlanWeHaveNotReceived) {
  // The peer switched to version 2 before it heard us (we joined late); we hold only its
  // state. Where version 2 goes we do not know, so no cell is safe to enter.
  const OwnPlan own{1, {0, 1}, 1, TimedPath{0, {0, 1}}};
  PeerView other = heardPeer(3, 0);
  other.executing_version = 2;
  other.step_index = 0;
  Progress progress;
  progress.cell = 0;
  std::optional<MoveBlock> block;
  EXPECT_FALSE(tryAdvance(progress, own, 1, {&other}, majorityOf(2), false, block));
  ASSERT_TRUE(block);
  EXPECT_EQ(block->kind, WaitReason::PlanUnknown);
  EXPECT_EQ(block->peer, 2u);
  other.plans[2] = TimedPath{0, {3, 4}};  // it arrives: it goes the other way
  EXPECT_TRUE(tryAdvance(progress, own, 1, {&other}, majorityOf(2), false, block));
  EXPECT_EQ(progress.cell, 1);
}

TEST(ExecutionGateTest, ABlockIsRecalledOnlyWhileTheRobotBehindItLooksTheSame) {
  const OwnPlan own{1, {0, 1}, 1, TimedPath{0, {0, 1, 2, 3}}};
  const PeerView leader = leaderInCell2();
  Progress progress;
  progress.step = 1;
  progress.cell = 1;
  std::optional<MoveBlock> block;
  ASSERT_FALSE(tryAdvance(progress, own, 2, {&leader}, majorityOf(2), false, block));
  BlockMemo memo;
  memo.remember(2, own, progress, block, &leader);
  EXPECT_EQ(memo.peer(), 2u);
  ASSERT_TRUE(memo.recall(2, own, progress, leader));
  EXPECT_EQ(memo.recall(2, own, progress, leader)->kind, WaitReason::Occupied);
  EXPECT_FALSE(memo.recall(3, own, progress, leader));  // another tick
  const auto changed = [&](auto change) {
    PeerView p = leader;
    change(p);
    return !memo.recall(2, own, progress, p).has_value();
  };
  EXPECT_TRUE(changed([](PeerView& p) { p.cell = 3; }));
  EXPECT_TRUE(changed([](PeerView& p) { p.step_index = 1; }));
  EXPECT_TRUE(changed([](PeerView& p) { p.alive = false; }));
  EXPECT_TRUE(changed([](PeerView& p) { p.plans[2] = TimedPath{3, {3}}; }));
  EXPECT_TRUE(changed([](PeerView& p) { p.setSeen({{1, SeenOf{1, 1, 1}}}); }));
  EXPECT_TRUE(changed([](PeerView& p) { p.reported_dead.record(3, SeenOf{}, {9}); }));
  EXPECT_TRUE(changed([](PeerView& p) { p.priority = {5, 2}; }));
  // No quorum rests on every peer, not one: never kept.
  memo.remember(2, own, progress, MoveBlock{0, WaitReason::NoQuorum}, nullptr);
  EXPECT_EQ(memo.peer(), 0u);
}

TEST(ExecutionGateTest, ARecalledBlockIsOneTheFullCheckFindsToo) {
  // A peer on a 3 x 3 grid changes at random between the checks of one waiting robot: every
  // block the memo recalls must be one tryAdvance itself still finds.
  std::mt19937 rng(7);
  const auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  int recalled = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const OwnPlan own{1, {0, 1}, 1, TimedPath{0, {0, 1, 2, 5, 8}}};
    PeerView peer = heardPeer(pick(9), 0);
    peer.plans[1] = TimedPath{0, {4, 1, 2, 5}};
    peer.executing_version = 1;
    peer.step_index = 0;
    BlockMemo memo;
    for (int round = 0; round < 30; ++round) {
      switch (pick(7)) {
        case 0:
          peer.cell = pick(9);
          break;
        case 1:
          peer.step_index = pick(4);
          break;
        case 2:
          peer.plans[peer.latestVersion() + 1] = TimedPath{pick(4), {pick(9), pick(9)}};
          break;
        case 3:
          peer.executing_version = std::min(peer.latestVersion(), 1u + pick(2));
          break;
        case 4:
          peer.setSeen({{1, SeenOf{1, 1, pick(4) - 1}}});
          break;
        case 5:
          peer.alive = !peer.alive;
          break;
        default:
          break;  // news of another robot: this one is as it was
      }
      for (int step = 1; step <= 3; ++step) {
        Progress progress;
        progress.step = step - 1;
        progress.cell = own.path.cells[static_cast<std::size_t>(step - 1)];
        const int tick = step;
        Progress fresh = progress;
        std::optional<MoveBlock> block;
        const bool moved = tryAdvance(fresh, own, tick, {&peer}, majorityOf(2), false, block);
        if (const auto kept = memo.recall(tick, own, progress, peer)) {
          ++recalled;
          EXPECT_FALSE(moved) << "trial " << trial << " round " << round << " step " << step;
        }
        if (!moved) memo.remember(tick, own, fresh, block, block ? &peer : nullptr);
      }
    }
  }
  EXPECT_GT(recalled, 100);  // the property was exercised
}

/// An open 6 x 2 grid: robot 1 plans, robot 2 leads a team of one from (1, 0) to (5, 0).
Scenario besideATeam() {
  Scenario s;
  s.grid = Grid(6, 2, std::vector<std::uint8_t>(12, 1));
  s.robots = {{1, {0, 1}, {5, 1}}, {2, {1, 0}, {5, 0}}};
  s.step_ms = 100;
  TeamSpec team;
  team.leader = 2;
  s.teams = {team};
  return s;
}

/// What robot 1 sees at `tick`: team robot 2 in `cells`.
team::Perception robot2In(int tick, std::vector<Cell> cells, bool alive = true) {
  return {tick, {{2, std::move(cells), alive, true}}};
}

TEST(TeamRobotsTest, ATeamRobotMayBeWhereTheViewOfTheTickBeforeSaysAndNothingIsFreeWithoutIt) {
  const Scenario s = besideATeam();
  const auto at = [&](int x, int y) { return s.grid.cellOf({x, y}); };
  TeamRobots teams(s);
  EXPECT_TRUE(teams.contains(2));
  EXPECT_FALSE(teams.contains(1));  // the planning robot
  // No view yet: no cell is known free.
  ASSERT_TRUE(teams.mayStandIn(at(4, 1), 0));
  EXPECT_TRUE(teams.mayStandIn(at(4, 1), 0)->no_view);
  teams.see(robot2In(3, {at(3, 0), at(4, 0)}));  // its report of tick 3 was late
  teams.see(robot2In(2, {at(1, 0)}));            // an older view: ignored
  EXPECT_EQ(teams.mayStandIn(at(3, 0), 3)->robot, 2u);
  EXPECT_EQ(teams.mayStandIn(at(4, 0), 3)->robot, 2u);
  EXPECT_FALSE(teams.mayStandIn(at(1, 0), 3));
  EXPECT_TRUE(teams.mayStandIn(at(1, 0), 4)->no_view);  // the view of tick 4 has not come
  // A planning robot in a view is heard over DDS, not seen.
  teams.see({5, {{1, {at(2, 1)}, true, false}}});
  EXPECT_FALSE(teams.mayStandIn(at(2, 1), 5));
}

TEST(ExecutionGateTest, APlanningRobotEntersNoCellATeamRobotMayStandIn) {
  const Scenario s = besideATeam();
  const auto at = [&](int x, int y) { return s.grid.cellOf({x, y}); };
  TeamRobots teams(s);
  // We stand below the team robot and plan to enter its start cell at tick 1, then go east.
  const OwnPlan own{1, {}, 1, TimedPath{0, {at(1, 1), at(1, 0), at(2, 0)}}};
  Progress progress;
  progress.cell = at(1, 1);
  std::optional<MoveBlock> block;
  EXPECT_FALSE(tryAdvance(progress, own, 1, {}, majorityOf(1), false, block, &teams));
  EXPECT_EQ(block->reason(), "no view of the team robots yet");
  teams.see(robot2In(0, {at(1, 0)}));
  EXPECT_FALSE(tryAdvance(progress, own, 1, {}, majorityOf(1), false, block, &teams));
  EXPECT_EQ(block->peer, 2u);
  EXPECT_EQ(block->reason(), "occupied");
  EXPECT_TRUE(tryAdvance(progress, own, 1, {}, majorityOf(1), false, block));  // blind to it
  progress = Progress{};
  progress.cell = at(1, 1);
  // It moved west at tick 1: at tick 2 the cell is free of it.
  teams.see(robot2In(1, {at(0, 0)}));
  EXPECT_TRUE(tryAdvance(progress, own, 2, {}, majorityOf(1), false, block, &teams));
  // Its report of tick 2 was late: it may be in any cell next to (0, 0), not in (2, 0).
  teams.see(robot2In(2, {at(0, 0), at(1, 0), at(0, 1)}));
  EXPECT_TRUE(tryAdvance(progress, own, 3, {}, majorityOf(1), false, block, &teams));
}

TEST(ReservationsTest, APlanningRobotPlansAroundTheTeamRobotsItSees) {
  // A hint only: those alive hold their cells for the patience window, the dead for ever.
  const Scenario s = besideATeam();
  const auto at = [&](int x, int y) { return s.grid.cellOf({x, y}); };
  TeamRobots teams(s);
  teams.see({4, {{2, {at(3, 0)}, true, true}}});
  const FleetIds fleet({1});
  PeerTable peers(1, fleet, {0, 1});
  ReservationRequest r;
  r.now = 4;
  r.anchor_tick = 4;
  r.team_robots = &teams;
  r.goal = at(5, 1);
  EXPECT_FALSE(buildReservations(s.grid, peers, r).vertexFree(at(3, 0), 12));
  EXPECT_TRUE(buildReservations(s.grid, peers, r).vertexFree(at(3, 0), 13));
  teams.see({5, {{2, {at(3, 0)}, false, true}}});
  EXPECT_FALSE(buildReservations(s.grid, peers, r).vertexFree(at(3, 0), 500));
  // Not on our goal: there we wait for it instead.
  teams.see({6, {{2, {at(5, 1)}, false, true}}});
  EXPECT_TRUE(buildReservations(s.grid, peers, r).vertexFree(at(5, 1), 500));
}

TEST(AgentCoreTest, ATeamRobotIsNoPeerOfAPlanningRobot) {
  const Scenario s = besideATeam();
  AgentOptions o;
  o.plan_time_limit_s = 0.0;
  AgentCore core(s, 1, o, t0);
  EXPECT_EQ(core.peers().all().size(), 0u);  // robot 2 is not in the planning fleet
  core.receive(state(2, -1, s.grid.cellOf({1, 0})), {5, false}, t0);  // not a peer's: ignored
  ReservationMsg route;  // a team leader's route, for the other leaders
  route.robot = 2;
  route.plan_version = 1;
  route.cells = {s.grid.cellOf({1, 0})};
  core.receive(route, {6, false}, t0);
  EXPECT_EQ(core.summary()["rejected_samples"], 0);
  // Views: ours is taken, another robot's ignored, one naming a stranger rejected.
  core.see({1, robot2In(0, {s.grid.cellOf({1, 0})})});
  core.see({2, robot2In(0, {s.grid.cellOf({1, 0})})});
  EXPECT_EQ(core.summary()["rejected_samples"], 0);
  core.see({1, {1, {{9, {s.grid.cellOf({1, 0})}, true, true}}}});
  EXPECT_EQ(core.summary()["rejected_samples"], 1);
  // Alone in the planning fleet, it switches to its plan at tick 0 without waiting for robot
  // 2's acknowledgement (robot 2 reported a state: as a peer, it would be waited for).
  core.receive(ControlMsg{ControlCommand::Go, unixMs(t0 + milliseconds(100))}, {100, false}, t0);
  for (Time now = t0; now < t0 + milliseconds(300); now += milliseconds(5)) {
    core.step(now);
    core.takeOutput();
  }
  EXPECT_TRUE(core.plans().executing().has_value());
}

/// A fleet of four on an open 6 x 2 grid; robot 3 joins late at (5, 0), bound for (1, 0), and
/// robot 4 later still.
class LateJoiner : public ::testing::Test {
 protected:
  void SetUp() override { make(9); }

  void make(int launch_of_4) {
    scenario_.grid = Grid(6, 2, std::vector<std::uint8_t>(12, 1));
    scenario_.robots = {
        {1, {0, 0}, {0, 1}}, {2, {1, 0}, {3, 0}}, {3, {5, 0}, {1, 0}}, {4, {5, 1}, {4, 1}}};
    scenario_.robots[2].launch_tick = 3;
    scenario_.robots[3].launch_tick = launch_of_4;
    scenario_.step_ms = 100;
    AgentOptions o;
    o.plan_time_limit_s = 0.0;
    o.join_late = true;
    late_ = std::make_unique<AgentCore>(scenario_, 3, o, t0);
    late_->receive(ControlMsg{ControlCommand::Go, unixMs(t0)}, {100, false}, t0);
  }

  /// Robot `id`'s state at tick 2, executing version 1 of a plan it parks on in `cell`.
  void hear(RobotId id, Cell cell, bool with_plan) {
    if (with_plan) {
      ReservationMsg r;
      r.robot = id;
      r.priority = 0;
      r.plan_version = 1;
      r.first_tick = 0;
      r.cells = {cell};
      late_->receive(r, {id, false}, now_);
    }
    late_->receive(state(id, 2, cell, {{3, SeenOf{}}}, 1, 0), {id, false}, now_);
  }

  void stepTo(Time t) {
    for (; now_ < t; now_ += milliseconds(5)) {
      late_->step(now_);
      late_->takeOutput();
    }
  }

  Scenario scenario_;
  std::unique_ptr<AgentCore> late_;
  Time now_ = t0 + milliseconds(250);
};

TEST_F(LateJoiner, PlansOnlyOnceItKnowsWhereEveryOtherRobotIs) {
  // Robot 1 and we make a majority of three, but robot 2 may be anywhere.
  hear(1, 6, true);
  stepTo(now_ + milliseconds(300));
  EXPECT_FALSE(late_->plans().hasPlan());
  hear(2, 3, false);  // its state, not yet its plan
  stepTo(now_ + milliseconds(300));
  EXPECT_FALSE(late_->plans().hasPlan());
  hear(2, 3, true);
  stepTo(now_ + milliseconds(300));
  EXPECT_TRUE(late_->plans().hasPlan());
}

TEST_F(LateJoiner, ARobotLaunchedAtTheSameTickMustBeHeardToo) {
  // Robot 4 launched later enters only once we confirmed its plan; one launched with us may
  // not wait for us, so we wait for it.
  make(3);
  hear(1, 6, true);
  hear(2, 3, true);
  stepTo(now_ + milliseconds(300));
  EXPECT_FALSE(late_->plans().hasPlan());
  hear(4, 11, true);
  stepTo(now_ + milliseconds(300));
  EXPECT_TRUE(late_->plans().hasPlan());
}

TEST_F(LateJoiner, ARobotReportedDeadBeforeWeHeardItIsPlannedAround) {
  hear(1, 6, true);
  DeadReportMsg report;
  report.reporter = 1;
  report.dead = {{2, 1, SeenOf{1, 1, 0}, {3}}};
  late_->receive(report, {1, false}, now_);
  EXPECT_FALSE(late_->peers().find(2)->alive);
  stepTo(now_ + milliseconds(300));
  ASSERT_TRUE(late_->plans().hasPlan());
  // Its reported cell 3, on the straight way, is closed for ever: we go round by row 1.
  const TimedPath& path = late_->plans().newest()->path;
  for (const Cell c : path.cells)
    EXPECT_NE(c, 3);
}

TEST(ReservationBuilderTest, PlansAboveTheDeadAndLowerStartsAreReserved) {
  const Grid grid(5, 1, std::vector<std::uint8_t>(5, 1));
  const FleetIds fleet({1, 2, 3, 4});
  PeerTable peers(2, fleet, {0, 2});
  PeerView& above = peers.peer(1);
  above.priority = {0, 1};
  above.plans[1] = TimedPath{0, {0, 1, 2}};
  PeerView& below = peers.peer(3);
  below.priority = {0, 3};
  below.plans[1] = TimedPath{0, {4, 3}};
  PeerView& dead = peers.peer(4);
  dead.alive = false;
  dead.cell = 3;
  ReservationRequest request;
  request.self = {0, 2};
  request.avoid_lower_priority_starts = true;
  const ReservationTable table = buildReservations(grid, peers, request);
  EXPECT_FALSE(table.vertexFree(1, 1));  // robot 1's plan
  EXPECT_TRUE(table.blockedForever(2));  // robot 1 stays at its goal
  EXPECT_TRUE(table.blockedForever(3));  // where the dead robot may be
  EXPECT_TRUE(table.blockedForever(4));  // robot 3's start (RPP)
  request.avoid_lower_priority_starts = false;
  EXPECT_FALSE(buildReservations(grid, peers, request).blockedForever(4));
}

/// Two cores wired by hand: every output of one is given to the other at once.
class TwoRobots : public ::testing::Test {
 protected:
  void SetUp() override {
    // A corridor of 9 cells with a passing bay below cell 5: the robots swap ends.
    scenario_.grid = Grid(9, 2, {1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0});
    scenario_.robots = {{1, {0, 0}, {8, 0}}, {2, {8, 0}, {0, 0}}};
    scenario_.step_ms = 100;
    AgentOptions o;
    o.plan_time_limit_s = 0.0;
    a_ = std::make_unique<AgentCore>(scenario_, 1, o, t0);
    b_ = std::make_unique<AgentCore>(scenario_, 2, o, t0);
  }

  /// Steps both until `until`, every millisecond, passing messages; returns robot 1's outputs.
  void runUntil(Time until) {
    for (; now_ < until; now_ += milliseconds(1)) {
      for (auto [self, other] : {std::pair{a_.get(), b_.get()}, std::pair{b_.get(), a_.get()}}) {
        self->step(now_);
        for (const Output& o : self->takeOutput()) {
          if (const auto* m = std::get_if<Message>(&o))
            other->receive(*m, {self->id(), false}, now_);
          if (const auto* t = std::get_if<ExecutedTick>(&o); t && self == a_.get())
            executed_a_.push_back(*t);
        }
      }
    }
  }

  void go(Time epoch) {
    const ControlMsg go{ControlCommand::Go, unixMs(epoch)};
    a_->receive(go, {100, false}, now_);
    b_->receive(go, {100, false}, now_);
  }

  Scenario scenario_;
  std::unique_ptr<AgentCore> a_, b_;
  Time now_ = t0;
  std::vector<ExecutedTick> executed_a_;
};

TEST_F(TwoRobots, TheyAgreeOnPlansBeforeTheStartAndSwapThroughTheBay) {
  runUntil(t0 + milliseconds(3000));
  ASSERT_TRUE(a_->plans().executing());
  ASSERT_TRUE(b_->plans().executing());
  EXPECT_TRUE(a_->peers().find(2)->settled);
  EXPECT_FALSE(firstConflict(a_->plans().executing()->path, b_->plans().executing()->path, 0));
  go(now_ + milliseconds(500));
  runUntil(now_ + milliseconds(500 + 30 * 100));
  EXPECT_TRUE(a_->arrived());
  EXPECT_TRUE(b_->arrived());
  ASSERT_FALSE(executed_a_.empty());
  EXPECT_EQ(executed_a_.back().cell, 8);
  EXPECT_EQ(a_->stats().rejected_samples, 0);
}

TEST_F(TwoRobots, ForgedAndImplausibleSamplesAreRejectedAndCounted) {
  a_->receive(state(1, -1, 0), {7, false}, t0);                     // our id from a writer not ours
  a_->receive(state(2, -1, 99), {8, false}, t0);                    // a cell outside the map
  a_->receive(state(9, -1, 0), {9, false}, t0);                     // a stranger
  a_->receive(ControlMsg{ControlCommand::Go, 5}, {10, false}, t0);  // an epoch in 1970
  const auto& why = a_->stats().rejected_by_reason;
  EXPECT_EQ(why.at("forged own id"), 1);
  EXPECT_EQ(why.at("cell outside the map or blocked"), 1);
  EXPECT_EQ(why.at("unknown robot id"), 1);
  EXPECT_EQ(why.at("implausible epoch"), 1);
  EXPECT_FALSE(a_->clock());
}

TEST_F(TwoRobots, StopEndsTheRobot) {
  EXPECT_FALSE(a_->finished());
  a_->receive(ControlMsg{ControlCommand::Stop, 0}, {10, false}, t0);
  EXPECT_TRUE(a_->finished());
}

}  // namespace
}  // namespace mrp::agent
