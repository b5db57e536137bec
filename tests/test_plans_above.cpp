// mrp::plansAboveAreFinal: the pre-start rule that lets a robot replan once the plans above it
// are a fixed point of prioritized planning, read from the reservations' bases (compared by
// fingerprint; the test's oracle compares them entry by entry).
#include <gtest/gtest.h>

#include <random>

#include "mrp/fleet_view.hpp"

namespace mrp {
namespace {

using Basis = std::map<RobotId, std::uint32_t>;

struct Peer {
  PeerView view;
  Basis basis;  // what the view holds only the fingerprint of
};

/// A peer of priority `id` (smaller is higher) holding plan `version`, made against `basis`.
Peer peer(RobotId id, std::uint32_t version, Basis basis) {
  PeerView p;
  p.id = id;
  p.priority = {id, id};
  p.plans[version] = TimedPath{0, {0}};
  p.latest_basis_size = basis.size();
  p.latest_basis_fingerprint = basisFingerprint(basis);
  p.reported_latest_version = version;
  return {p, std::move(basis)};
}

/// The rule, entry by entry.
bool finalByTheBases(const std::vector<Peer>& peers, const PriorityKey& below) {
  std::vector<const Peer*> above;
  for (const Peer& p : peers) {
    if (!p.view.alive || !(p.view.priority < below) || p.view.plans.empty()) continue;
    if (p.view.reported_latest_version > p.view.latestVersion()) return false;
    above.push_back(&p);
  }
  std::sort(above.begin(), above.end(),
            [](const Peer* a, const Peer* b) { return a->view.priority < b->view.priority; });
  Basis versions_above;
  for (const Peer* p : above) {
    if (p->basis != versions_above && !p->view.latest_joint) return false;
    versions_above[p->view.id] = p->view.latestVersion();
  }
  return true;
}

bool finalAbove(const std::vector<Peer>& peers, RobotId below) {
  std::vector<const PeerView*> view;
  for (const Peer& p : peers)
    view.push_back(&p.view);
  const bool decided = plansAboveAreFinal(view, {below, below});
  EXPECT_EQ(decided, finalByTheBases(peers, {below, below}));
  return decided;
}

TEST(PlansAbove, FinalWhenEachWasMadeAgainstTheCurrentPlansAboveIt) {
  EXPECT_TRUE(finalAbove({}, 1));
  EXPECT_TRUE(finalAbove({peer(1, 3, {})}, 2));
  EXPECT_TRUE(finalAbove({peer(3, 1, {{1, 3}, {2, 5}}), peer(1, 3, {}), peer(2, 5, {{1, 3}})}, 4));
}

TEST(PlansAbove, NotFinalWhileOneWasMadeAgainstAnOlderOrMissingPlan) {
  // Robot 3 planned against version 4 of robot 2, which now has version 5.
  EXPECT_FALSE(finalAbove({peer(1, 3, {}), peer(2, 5, {{1, 3}}), peer(3, 1, {{1, 3}, {2, 4}})}, 4));
  // Robot 2 planned before it knew robot 1.
  EXPECT_FALSE(finalAbove({peer(1, 3, {}), peer(2, 5, {})}, 4));
  // Robot 2 planned against a robot 1 we have not heard of: it may come, or be dead for us.
  EXPECT_FALSE(finalAbove({peer(2, 5, {{1, 3}})}, 4));
}

TEST(PlansAbove, AJointPlanIsFinalWhateverItsBasis) {
  // Robots 1 and 2 adopted a repair's joint plans (versions 4 and 6), each made with the
  // other's plan it replaced as its basis; robot 3 planned against both.
  Peer one = peer(1, 4, {});
  Peer two = peer(2, 6, {{1, 3}});
  Peer three = peer(3, 2, {{1, 4}, {2, 6}});
  EXPECT_FALSE(finalAbove({one, two, three}, 4));
  two.view.latest_joint = true;
  EXPECT_TRUE(finalAbove({one, two, three}, 4));
  // A robot below a joint plan must still have planned against it.
  EXPECT_FALSE(finalAbove({one, two, peer(3, 2, {{1, 4}, {2, 5}})}, 4));
}

TEST(PlansAbove, NotFinalWhileARobotAboveReportsAPlanWeDoNotHold) {
  Peer top = peer(1, 3, {});
  top.view.reported_latest_version = 4;
  EXPECT_FALSE(finalAbove({top}, 2));
  top.view.reported_latest_version = 2;  // a stale state: the plan we hold is newer
  EXPECT_TRUE(finalAbove({top}, 2));
}

TEST(PlansAbove, OnlyLiveRobotsAboveCount) {
  Peer dead = peer(2, 5, {});
  dead.view.alive = false;
  EXPECT_TRUE(finalAbove({peer(1, 3, {}), dead, peer(3, 1, {{1, 3}})}, 4));
  // Robots at or below us may hold anything.
  EXPECT_TRUE(finalAbove({peer(1, 3, {}), peer(5, 1, {})}, 4));
  EXPECT_FALSE(finalAbove({peer(1, 3, {}), peer(5, 1, {})}, 6));
}

TEST(PlansAbove, FingerprintsDecideAsTheBasesThemselves) {
  // Random fleets where each basis is right, or off by one entry: both rules agree every time.
  std::mt19937_64 rng(5);
  int finals = 0;
  for (int run = 0; run < 2000; ++run) {
    const int n = std::uniform_int_distribution<int>(1, 8)(rng);
    std::vector<Peer> peers;
    Basis above;
    for (RobotId id = 1; id <= static_cast<RobotId>(n); ++id) {
      const std::uint32_t version = std::uniform_int_distribution<std::uint32_t>(1, 3)(rng);
      Basis basis = above;
      switch (std::uniform_int_distribution<int>(0, 9)(rng)) {
        case 0:
          if (!basis.empty()) basis.erase(basis.begin());
          break;
        case 1:
          if (!basis.empty()) ++basis.begin()->second;
          break;
        case 2:
          basis[id + 20] = 1;
          break;
        default:
          break;
      }
      peers.push_back(peer(id, version, basis));
      peers.back().view.latest_joint = std::uniform_int_distribution<int>(0, 9)(rng) == 0;
      above[id] = version;
    }
    finals += finalAbove(peers, static_cast<RobotId>(n + 1));
  }
  EXPECT_GT(finals, 100);
  EXPECT_LT(finals, 1900);
}

}  // namespace
}  // namespace mrp
