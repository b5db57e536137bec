// Deadlock detection and joint repair without DDS (mrp/agent/wait_for.hpp,
// mrp/agent/joint_repair.hpp): wait-for chains and cycles from the peers' reports, who leads the
// repair, the repair protocol's transitions, and the joint solve checked by the validator.
#include <gtest/gtest.h>

#include "mrp/agent/joint_repair.hpp"
#include "mrp/agent/peer_updates.hpp"
#include "mrp/agent/sample_checks.hpp"
#include "mrp/agent/wait_for.hpp"
#include "mrp/rotation.hpp"
#include "mrp/validator.hpp"

namespace mrp::agent {
namespace {

using std::chrono::milliseconds;

const Time t0 = Time(std::chrono::seconds(1767225600));

StateMsg waitingState(RobotId id, Cell cell, WaitInfo waiting, RepairId frozen = {}) {
  StateMsg s;
  s.robot = id;
  s.tick = 5;
  s.cell = cell;
  s.waiting = waiting;
  s.frozen_for = frozen;
  s.target = cell;
  s.seen = std::make_shared<SeenList>();
  return s;
}

class WaitFor : public ::testing::Test {
 protected:
  FleetIds fleet_{{1, 2, 3, 4}};
  PeerTable peers_{1, fleet_, {0, 1}};
  WaitBounds bounds_{8, 24};

  void report(RobotId id, WaitInfo w, RepairId frozen = {}) {
    recordState(peers_.peer(id), waitingState(id, static_cast<Cell>(id), w, frozen), t0);
  }
};

TEST_F(WaitFor, ACycleOfWaitsIsADeadlockOnceEveryRobotOfItWaitedLongEnough) {
  // 1 waits for 2, 2 for 3, 3 for 1: a ring of robots each in the next one's way.
  report(2, {3, 3, WaitReason::Occupied, 8});
  report(3, {1, 1, WaitReason::Precedence, 7});
  const WaitInfo own{2, 2, WaitReason::Occupied, 9};
  EXPECT_EQ(waitChain(1, own, peers_), (std::vector<RobotId>{1, 2, 3, 1}));
  EXPECT_FALSE(detectDeadlock(1, own, peers_, bounds_)) << "robot 3 waited 7 < 8 ticks";
  report(3, {1, 1, WaitReason::Precedence, 8});
  const auto d = detectDeadlock(1, own, peers_, bounds_);
  ASSERT_TRUE(d);
  EXPECT_TRUE(d->cycle);
  EXPECT_EQ(d->chain, (std::vector<RobotId>{1, 2, 3}));
  EXPECT_EQ(d->seeing, (std::vector<RobotId>{1, 2, 3}));
  EXPECT_TRUE(leadsRepair(1, *d));
  EXPECT_FALSE(leadsRepair(2, *d));
}

TEST_F(WaitFor, AChainEndingAtARobotThatWaitsForNobodyNeedsTheLongBound) {
  // 1 waits for 2, which stands parked on its goal and waits for nobody.
  report(2, {});
  WaitInfo own{2, 2, WaitReason::Occupied, 23};
  EXPECT_EQ(waitChain(1, own, peers_), (std::vector<RobotId>{1, 2}));
  EXPECT_FALSE(detectDeadlock(1, own, peers_, bounds_));
  own.ticks = 24;
  const auto d = detectDeadlock(1, own, peers_, bounds_);
  ASSERT_TRUE(d);
  EXPECT_FALSE(d->cycle);
  EXPECT_EQ(d->seeing, std::vector<RobotId>{1});
  EXPECT_TRUE(leadsRepair(1, *d));
}

TEST_F(WaitFor, BehindACycleTheSmallestIdThatSeesItLeads) {
  // We (1) wait for 2, which is in a cycle with 3; we do not close it.
  report(2, {3, 3, WaitReason::Occupied, 30});
  report(3, {2, 2, WaitReason::Occupied, 30});
  const WaitInfo own{2, 2, WaitReason::Occupied, 24};
  EXPECT_EQ(waitChain(1, own, peers_), (std::vector<RobotId>{1, 2, 3}));
  const auto d = detectDeadlock(1, own, peers_, bounds_);
  ASSERT_TRUE(d);
  EXPECT_FALSE(d->cycle);
  EXPECT_EQ(d->seeing, (std::vector<RobotId>{1, 2, 3}));
}

TEST_F(WaitFor, CommunicationWaitsAndHeldStillRobotsAreNoDeadlock) {
  EXPECT_FALSE(detectDeadlock(1, {0, kNoCell, WaitReason::NoQuorum, 100}, peers_, bounds_));
  EXPECT_FALSE(detectDeadlock(1, {2, 2, WaitReason::Unconfirmed, 100}, peers_, bounds_));
  EXPECT_FALSE(detectDeadlock(1, {2, kNoCell, WaitReason::Frozen, 100}, peers_, bounds_));
  // A chain stops at a robot held still for a repair: it waits for that repair, not for us.
  report(2, {4, kNoCell, WaitReason::Frozen, 0}, {4, 1});
  EXPECT_EQ(waitChain(1, {2, 2, WaitReason::Occupied, 9}, peers_), (std::vector<RobotId>{1, 2}));
}

TEST_F(WaitFor, AChainEndsAtADeadRobot) {
  report(2, {3, 3, WaitReason::Occupied, 30});
  peers_.peer(2).alive = false;
  EXPECT_EQ(waitChain(1, {2, 2, WaitReason::DeadCell, 30}, peers_), (std::vector<RobotId>{1, 2}));
  const auto d = detectDeadlock(1, {2, 2, WaitReason::DeadCell, 30}, peers_, bounds_);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->seeing, std::vector<RobotId>{1}) << "the dead lead nothing";
}

class Repair : public ::testing::Test {
 protected:
  FleetIds fleet_{{1, 2, 3}};
  PeerTable peers_{2, fleet_, {0, 2}};
  JointRepair::Timeouts timeouts_{milliseconds(1000), milliseconds(2000)};

  RepairMsg freeze(RobotId resolver, std::uint32_t seq, std::vector<RobotId> members) {
    RepairMsg m;
    m.kind = RepairKind::Freeze;
    m.id = {resolver, seq};
    m.members = std::move(members);
    return m;
  }
  void report(RobotId id, RepairId frozen) {
    recordState(peers_.peer(id), waitingState(id, static_cast<Cell>(id), {}, frozen), t0);
  }
};

TEST_F(Repair, AMemberHoldsStillUntilItsPlanComes) {
  JointRepair member(2, timeouts_);
  EXPECT_FALSE(member.receive(freeze(3, 1, {1, 3}), t0).changed) << "not a member";
  EXPECT_TRUE(member.receive(freeze(3, 1, {1, 2, 3}), t0).changed);
  EXPECT_EQ(member.frozenFor(), (RepairId{3, 1}));
  EXPECT_FALSE(member.receive(freeze(3, 1, {1, 2, 3}), t0).changed) << "a repeat";
  RepairMsg plan;
  plan.kind = RepairKind::Plan;
  plan.id = {3, 1};
  plan.first_tick = 12;
  plan.paths = {{1, {1, 2}}, {2, {2, 5, 8}}};
  const auto order = member.receive(plan, t0);
  EXPECT_TRUE(order.changed && order.plan);
  ASSERT_TRUE(order.path);
  EXPECT_EQ(order.path->cells, (std::vector<Cell>{2, 5, 8}));
  EXPECT_EQ(order.first_tick, 12);
  EXPECT_FALSE(member.frozen());
}

TEST_F(Repair, OfTwoRepairsTheOneLedByTheSmallerIdWins) {
  JointRepair member(2, timeouts_);
  member.receive(freeze(3, 1, {1, 2, 3}), t0);
  member.receive(freeze(1, 4, {1, 2, 3}), t0);
  EXPECT_EQ(member.frozenFor(), (RepairId{1, 4}));
  member.receive(freeze(3, 2, {1, 2, 3}), t0);
  EXPECT_EQ(member.frozenFor(), (RepairId{1, 4})) << "3 > 1";
  RepairMsg release;
  release.kind = RepairKind::Release;
  release.id = {3, 2};
  EXPECT_FALSE(member.receive(release, t0).changed) << "not the repair we hold still for";
  release.id = {1, 4};
  EXPECT_TRUE(member.receive(release, t0).changed);
  EXPECT_FALSE(member.frozen());
}

TEST_F(Repair, AMemberLetsGoWhenItsResolverDiesOrTakesTooLong) {
  JointRepair member(2, timeouts_);
  member.receive(freeze(3, 1, {1, 2, 3}), t0);
  EXPECT_FALSE(member.expire(peers_, t0 + milliseconds(1999)));
  EXPECT_TRUE(member.expire(peers_, t0 + milliseconds(2001)));
  member.receive(freeze(3, 2, {1, 2, 3}), t0);
  peers_.peer(3).alive = false;
  EXPECT_TRUE(member.expire(peers_, t0 + milliseconds(1)));
}

TEST_F(Repair, TheResolverIsReadyOnceEveryLiveMemberHoldsStillForIt) {
  JointRepair resolver(2, timeouts_);
  const RepairMsg m = resolver.start({1, 2, 3}, t0);
  EXPECT_EQ(m.kind, RepairKind::Freeze);
  EXPECT_TRUE(resolver.frozen() && resolver.leading());
  report(1, {});
  report(3, m.id);
  EXPECT_EQ(resolver.gather(peers_, t0), JointRepair::Gather::Waiting);
  report(1, m.id);
  EXPECT_EQ(resolver.gather(peers_, t0), JointRepair::Gather::Ready);
  report(1, {});
  peers_.peer(1).alive = false;  // the dead are obstacles, not members
  EXPECT_EQ(resolver.gather(peers_, t0), JointRepair::Gather::Ready);
  EXPECT_EQ(resolver.liveMembers(peers_), (std::vector<RobotId>{2, 3}));
  EXPECT_EQ(resolver.gather(peers_, t0 + milliseconds(1001)), JointRepair::Gather::Abort);
  EXPECT_EQ(resolver.release().kind, RepairKind::Release);
  EXPECT_FALSE(resolver.frozen() || resolver.leading());
}

TEST_F(Repair, TheResolverGivesUpToARepairLedByASmallerId) {
  JointRepair resolver(2, timeouts_);
  resolver.start({1, 2, 3}, t0);
  report(3, {1, 7});
  EXPECT_EQ(resolver.gather(peers_, t0), JointRepair::Gather::Abort);
  JointRepair again(2, timeouts_);
  again.start({1, 2, 3}, t0);
  again.receive(freeze(1, 7, {1, 2, 3}), t0);  // we hold still for robot 1's repair now
  EXPECT_EQ(again.gather(peers_, t0), JointRepair::Gather::Abort);
  EXPECT_EQ(again.release().id, (RepairId{2, 1}));
  EXPECT_EQ(again.frozenFor(), (RepairId{1, 7})) << "our release does not end robot 1's repair";
}

Grid gridOf(const std::vector<std::string>& rows) {
  std::vector<std::uint8_t> passable;
  for (const auto& r : rows)
    for (const char c : r)
      passable.push_back(c == '.');
  return Grid(static_cast<int>(rows.front().size()), static_cast<int>(rows.size()), passable);
}

/// Checks `paths` against the validator and returns each robot's last cell.
std::map<RobotId, Cell> checkedEnds(const Grid& grid, const std::vector<RepairAgent>& agents,
                                    const std::vector<RepairPath>& paths) {
  Instance instance{grid, {}};
  std::vector<Path> ps;
  std::map<RobotId, Cell> ends;
  for (const RepairPath& p : paths) {
    const auto a = std::find_if(agents.begin(), agents.end(),
                                [&](const RepairAgent& x) { return x.id == p.robot; });
    EXPECT_NE(a, agents.end());
    instance.agents.push_back({p.robot, a->from, p.cells.back()});
    ps.push_back(p.cells);
    ends[p.robot] = p.cells.back();
  }
  const ValidationReport report = validateSolution(instance, ps);
  EXPECT_TRUE(report.valid()) << (report.errors.empty() ? "" : report.errors.front());
  return ends;
}

TEST(SolveRepair, RobotsFacingEachOtherInACorridorPassThroughTheBay) {
  const Grid grid = gridOf({".........", "#####.###"});
  // Robot 1 at x = 3 wants x = 8, robot 2 at x = 4 wants x = 0: head-on.
  const std::vector<RepairAgent> agents{{1, 3, 8}, {2, 4, 0}};
  const auto paths = solveRepair(grid, agents, 1000, Deadline::never());
  ASSERT_TRUE(paths);
  const auto ends = checkedEnds(grid, agents, *paths);
  EXPECT_EQ(ends.at(1), 8);
  EXPECT_EQ(ends.at(2), 0);
}

TEST(SolveRepair, ARobotParkedOnWhereALateRobotEntersStepsAside) {
  const Grid grid = gridOf({"....."});
  // Robot 1 stands on its goal 0, where robot 2 (not on the map) enters.
  const std::vector<RepairAgent> agents{{1, 0, 0}, {2, kNoCell, 0}};
  const auto paths = solveRepair(grid, agents, 1000, Deadline::never());
  ASSERT_TRUE(paths);
  ASSERT_EQ(paths->size(), 1u);
  EXPECT_EQ(checkedEnds(grid, agents, *paths).at(1), 1) << "the nearest free cell";
}

TEST(SolveRepair, ARobotParkedOnTheWayOfALateRobotParksOffIt) {
  // A corridor 0..4 with bays 6 and 8 below it. Robot 2, not on the map, enters at 0 bound for
  // 4; robot 1 at 3 wants 2, on that way: parked there, it would keep robot 2 from its goal
  // for good. It parks in a bay, off the way.
  const Grid grid = gridOf({".....", "#.#.#"});
  const std::vector<RepairAgent> agents{{1, 3, 2}, {2, kNoCell, 0, 4}};
  const auto paths = solveRepair(grid, agents, 1000, Deadline::never());
  ASSERT_TRUE(paths);
  const Cell end = checkedEnds(grid, agents, *paths).at(1);
  EXPECT_TRUE(end == 6 || end == 8) << end;
  // With no cell off the way, it only keeps off where robot 2 enters.
  const auto squeezed = solveRepair(gridOf({"....."}), agents, 1000, Deadline::never());
  ASSERT_TRUE(squeezed);
  EXPECT_EQ(checkedEnds(gridOf({"....."}), agents, *squeezed).at(1), 2);
}

TEST(SolveRepair, TakenAndUnreachableTargetsAreReplaced) {
  const Grid grid = gridOf({"...#.", "....."});
  // Robots 1 and 2 both want cell 2; robot 3 wants a blocked cell.
  const std::vector<RepairAgent> agents{{1, 0, 2}, {2, 5, 2}, {3, 9, 3}};
  const auto paths = solveRepair(grid, agents, 1000, Deadline::never());
  ASSERT_TRUE(paths);
  const auto ends = checkedEnds(grid, agents, *paths);
  EXPECT_EQ(ends.at(1), 2);
  EXPECT_NE(ends.at(2), 2);
  EXPECT_EQ(ends.at(3), 9) << "stays where it stands";
  EXPECT_FALSE(solveRepair(grid, {{1, 0, 2}, {2, 0, 4}}, 1000, Deadline::never()))
      << "two robots in one cell";
}

TEST(Rotation, RobotsFollowingEachOtherRoundACycleRotate) {
  // Cells of a 2 x 2 square: 0 1 / 2 3.
  EXPECT_TRUE(hasRotation({0, 1, 3, 2}, {1, 3, 2, 0}));   // round the square
  EXPECT_TRUE(hasRotation({0, 1}, {1, 0}));               // a swap is a cycle of two
  EXPECT_FALSE(hasRotation({0, 1, 3}, {1, 3, 2}));        // a chain into a free cell
  EXPECT_FALSE(hasRotation({0, 1, 3, 2}, {0, 1, 3, 2}));  // nobody moves
  EXPECT_FALSE(hasRotation({kNoCell, 1}, {0, 0}));
  EXPECT_EQ(firstRotation({{0, 0, 1}, {1, 1, 3}, {3, 3, 2}, {2, 2, 0}}), 1);
  EXPECT_EQ(firstRotation({{0, 1}, {1, 2}}), -1);
}

TEST(Rotation, TheRobotsOfEveryCycleAreNamedAndMayWaitInstead) {
  // Cells of a 3 x 2 room: 0 1 2 / 3 4 5. Robots 0 to 3 go round the square 0 1 4 3, and
  // robots 4 and 5 swap cells 2 and 5 (a cycle of two).
  const std::vector<Cell> from{0, 1, 4, 3, 2, 5};
  const std::vector<Cell> to{1, 4, 3, 0, 5, 2};
  EXPECT_EQ(rotatingRobots(from, to), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_TRUE(rotatingRobots(from, from).empty());
  // Robot 4 moves on into the free cell 5: a chain, not a cycle.
  const std::vector<Cell> five_from{0, 1, 4, 3, 2};
  const std::vector<Cell> five_to{1, 4, 3, 0, 5};
  const std::vector<std::size_t> rotating = rotatingRobots(five_from, five_to);
  EXPECT_EQ(rotating, (std::vector<std::size_t>{0, 1, 2, 3}));
  // The rotating robots wait instead: no robot enters a cell one of them keeps.
  std::vector<Cell> waiting = five_to;
  for (const std::size_t i : rotating)
    waiting[i] = five_from[i];
  EXPECT_EQ(waiting, (std::vector<Cell>{0, 1, 4, 3, 5}));
  EXPECT_FALSE(hasRotation(five_from, waiting));
}

TEST(SolveRepair, TheJointPlanNeverMakesRobotsRotate) {
  // Four robots on a square of a 3 x 2 room, each bound for the next corner clockwise: in one
  // tick as a rotation, which precedence-based execution never starts (each waits for the
  // next to leave). The joint plan goes round through the free cells instead.
  const Grid grid = gridOf({"...", "..."});
  const std::vector<RepairAgent> agents{{1, 0, 1}, {2, 1, 4}, {3, 4, 3}, {4, 3, 0}};
  const auto paths = solveRepair(grid, agents, 1000, Deadline::never());
  ASSERT_TRUE(paths);
  const auto ends = checkedEnds(grid, agents, *paths);
  EXPECT_EQ(ends.at(1), 1);
  EXPECT_EQ(ends.at(3), 3);
  std::vector<Path> cells;
  for (const RepairPath& p : *paths)
    cells.push_back(p.cells);
  EXPECT_EQ(firstRotation(cells), -1);
  // With no free cell, only a rotation would do: no joint plan.
  EXPECT_FALSE(solveRepair(gridOf({"..", ".."}), {{1, 0, 1}, {2, 1, 3}, {3, 3, 2}, {4, 2, 0}}, 1000,
                           Deadline::never()));
}

TEST(CheckRepair, ImplausibleRepairsAreRejected) {
  const Grid grid = gridOf({"....."});
  const FleetIds fleet{{1, 2}};
  const SampleLimits limits{&grid, &fleet, 100, 1000};
  RepairMsg m;
  m.kind = RepairKind::Plan;
  m.id = {1, 1};
  m.paths = {{2, {0, 1, 2}}};
  EXPECT_FALSE(checkRepair(m, limits, 3));
  m.id.seq = 0;
  EXPECT_TRUE(checkRepair(m, limits, 3));
  m.id = {9, 1};
  EXPECT_EQ(checkRepair(m, limits, 3), "unknown robot id");
  m.id = {1, 1};
  m.paths = {{2, {0, 2}}};
  EXPECT_EQ(checkRepair(m, limits, 3), "plan jumps between non-adjacent cells");
  m.paths = {{2, {0}}, {2, {1}}};
  EXPECT_EQ(checkRepair(m, limits, 3), "two paths for one robot");
  m.kind = RepairKind::Freeze;
  m.members = {2, 1};
  EXPECT_EQ(checkRepair(m, limits, 3), "members not sorted");
  m.kind = static_cast<RepairKind>(7);
  EXPECT_EQ(checkRepair(m, limits, 3), "unknown kind");
}

}  // namespace
}  // namespace mrp::agent
