// When the fleet may start (mrp::fleetReadyToStart): every robot executes its newest, settled
// plan, every other robot has seen that plan, and the plans are pairwise conflict-free.
#include <gtest/gtest.h>

#include "mrp/start_gate.hpp"

namespace {

using mrp::FleetPeers;
using mrp::PeerView;
using mrp::RobotId;

/// A robot that executes plan version 1 along `cells`, settled, having seen version
/// `seen_version` of each robot in `others`.
PeerView ready(RobotId id, mrp::Path cells, std::vector<RobotId> others,
               std::uint32_t seen_version = 1) {
  PeerView p;
  p.id = id;
  p.has_state = true;
  p.plans[1] = mrp::TimedPath{0, std::move(cells)};
  p.executing_version = 1;
  p.reported_latest_version = 1;
  p.settled = true;
  std::vector<std::pair<RobotId, mrp::SeenOf>> seen;
  for (const RobotId o : others)
    seen.push_back({o, {seen_version, 0, -1}});
  p.setSeen(std::move(seen));
  return p;
}

const std::vector<RobotId> kFleet{1, 2};

FleetPeers twoRobots() {
  return {{1, ready(1, {0, 1, 2}, {2})}, {2, ready(2, {10, 11, 12}, {1})}};
}

TEST(StartGate, OpensWhenEveryPlanIsSettledSeenAndConflictFree) {
  const FleetPeers peers = twoRobots();
  EXPECT_TRUE(mrp::fleetDiscovered(peers, kFleet));
  EXPECT_TRUE(mrp::fleetReadyToStart(peers, kFleet));
  EXPECT_EQ(mrp::startReadiness(peers, kFleet), (mrp::StartReadiness{2, 2, 2}));
  EXPECT_EQ(mrp::startBlocker(peers, kFleet), "");
}

TEST(StartGate, StaysShutWhileAPlanIsUnseenByAnotherRobot) {
  FleetPeers peers = twoRobots();
  peers.at(2).setSeen({{1, {0, 0, -1}}});  // robot 2 has not received robot 1's plan
  EXPECT_FALSE(mrp::fleetReadyToStart(peers, kFleet));
  EXPECT_EQ(mrp::startReadiness(peers, kFleet), (mrp::StartReadiness{2, 2, 1}));
  EXPECT_EQ(mrp::startBlocker(peers, kFleet), "robot 2 has not received plan 1 of robot 1");
  EXPECT_TRUE(mrp::fleetDiscovered(peers, kFleet));
}

TEST(StartGate, StaysShutWhileARobotIsUnsettledOrNotExecutingItsNewestPlan) {
  FleetPeers peers = twoRobots();
  peers.at(1).settled = false;
  EXPECT_FALSE(mrp::fleetReadyToStart(peers, kFleet));
  EXPECT_EQ(mrp::startReadiness(peers, kFleet).settled, 1);
  EXPECT_EQ(mrp::startBlocker(peers, kFleet),
            "robot 1's plan 1 is not settled (made before the plans above it were final)");
  peers = twoRobots();
  peers.at(1).plans[2] = mrp::TimedPath{0, {0, 1}};  // newer than the one it executes
  peers.at(2).setSeen({{1, {2, 0, -1}}});
  EXPECT_FALSE(mrp::fleetReadyToStart(peers, kFleet));
  EXPECT_EQ(mrp::startBlocker(peers, kFleet), "robot 1 executes plan 1, not its newest (2)");
}

TEST(StartGate, StaysShutWhenPlansConflict) {
  FleetPeers peers = twoRobots();
  peers.at(2).plans[1] = mrp::TimedPath{0, {3, 2, 1}};  // meets robot 1 on the way
  EXPECT_EQ(mrp::startReadiness(peers, kFleet), (mrp::StartReadiness{2, 2, 2}));
  EXPECT_FALSE(mrp::fleetReadyToStart(peers, kFleet));
  EXPECT_EQ(mrp::startBlocker(peers, kFleet),
            "the plans of robot 1 and robot 2 conflict (swap at tick 1)");
}

TEST(StartGate, DiscoveryNeedsAStateAndEveryOtherRobotSeen) {
  FleetPeers peers = twoRobots();
  peers.at(1).setSeen({});
  EXPECT_FALSE(mrp::fleetDiscovered(peers, kFleet));
  peers = twoRobots();
  peers.at(2).has_state = false;
  EXPECT_FALSE(mrp::fleetDiscovered(peers, kFleet));
  EXPECT_FALSE(mrp::fleetReadyToStart(peers, kFleet));
  // Only the robots asked about count: a late robot does not hold the start up.
  peers = twoRobots();
  peers[3].id = 3;
  EXPECT_TRUE(mrp::fleetReadyToStart(peers, kFleet));
}

}  // namespace
