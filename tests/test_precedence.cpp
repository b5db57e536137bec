// The execution rule (docs/design.md section 4): who may enter a cell, from what a robot knows.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <random>

#include "mrp/fleet_view.hpp"

namespace mrp {
namespace {

/// A fleet of `n` whose quorum is a strict majority (no tie broken by id).
Quorum majorityOf(std::size_t n) {
  return {n, std::nullopt};
}

PeerView peer(RobotId id, TimedPath plan, int step, Cell cell, std::uint32_t version = 1) {
  PeerView p;
  p.id = id;
  p.priority = {0, id};
  p.plans[version] = std::move(plan);
  p.executing_version = version;
  p.step_index = step;
  p.cell = cell;
  p.has_state = true;
  return p;
}

// Corridor cells 0 1 2 3 4.
TEST(Precedence, FollowerWaitsUntilLeaderReportsLeaving) {
  const OwnPlan me{2, {0, 2}, 1, {0, {0, 1, 2, 3}}};   // enters 1 at tick 1
  PeerView leader = peer(1, {0, {1, 2, 3, 4}}, 0, 1);  // in 1 at tick 0, leaves at tick 1
  EXPECT_TRUE(moveBlockedBy(me, 1, {&leader}));        // still reported in cell 1
  leader.step_index = 1;
  leader.cell = 2;
  EXPECT_FALSE(moveBlockedBy(me, 1, {&leader}));
}

TEST(Precedence, LaterVisitMustWaitForEarlierOneEvenWhenCellLooksFree) {
  const OwnPlan me{2, {0, 2}, 1, {0, {0, 0, 0, 1}}};     // enters 1 at tick 3
  PeerView early = peer(1, {0, {3, 2, 1, 1, 5}}, 0, 3);  // planned in 1 at ticks 2 and 3... then 5
  // Its visit to 1 is planned before ours and not finished (it is still at its first step).
  EXPECT_TRUE(moveBlockedBy(me, 3, {&early}));
  early.step_index = 4;
  early.cell = 5;
  EXPECT_FALSE(moveBlockedBy(me, 3, {&early}));
}

TEST(Precedence, EarlierVisitDoesNotWaitForLaterOne) {
  const OwnPlan me{2, {0, 2}, 1, {0, {0, 1, 2}}};          // in 1 at tick 1
  const PeerView late = peer(1, {0, {4, 3, 2, 1}}, 0, 4);  // in 1 at tick 3, after us
  EXPECT_FALSE(moveBlockedBy(me, 1, {&late}));
}

TEST(Precedence, TiesGoToHigherPriority) {
  const OwnPlan me{2, {0, 2}, 1, {0, {0, 1}}};        // enters 1 at tick 1
  const PeerView rival = peer(1, {0, {2, 1}}, 0, 2);  // also enters 1 at tick 1, higher priority
  EXPECT_TRUE(moveBlockedBy(me, 1, {&rival}));
  const OwnPlan boss{1, {0, 1}, 1, {0, {2, 1}}};
  const PeerView low = peer(2, {0, {0, 1}}, 0, 0);
  EXPECT_FALSE(moveBlockedBy(boss, 1, {&low}));
}

TEST(Precedence, NewerPublishedPlanCountsUntilThePeerReportsItsSwitch) {
  const OwnPlan me{2, {0, 2}, 1, {0, {0, 0, 0, 1}}};  // enters 1 at tick 3
  PeerView p = peer(1, {0, {4, 4, 4, 4, 4}}, 0, 4);   // executing v1: never near 1
  EXPECT_FALSE(moveBlockedBy(me, 3, {&p}));
  p.plans[2] = TimedPath{0, {4, 3, 2, 1, 0}};  // v2 published, in 1 at tick 3 too
  EXPECT_TRUE(moveBlockedBy(me, 3, {&p}));     // it may switch any moment
}

TEST(Precedence, DeadRobotBlocksWhereItMayBeWithoutOurConfirmation) {
  const OwnPlan me{2, {0, 2}, 1, {0, {0, 1, 2, 3, 4, 5, 6}}};
  PeerView dead = peer(1, {0, {2, 3, 4, 5, 6}}, 0, 2);
  dead.alive = false;
  EXPECT_FALSE(moveBlockedBy(me, 1, {&dead}));
  EXPECT_TRUE(moveBlockedBy(me, 2, {&dead}));  // its last reported cell
  EXPECT_TRUE(moveBlockedBy(me, 3, {&dead}));  // steps it may have taken unconfirmed
  EXPECT_TRUE(moveBlockedBy(me, 4, {&dead}));
  EXPECT_FALSE(moveBlockedBy(me, 5, {&dead}));  // beyond what it may do unconfirmed
  static_assert(kUnconfirmedSteps == 1, "the cells below assume one unconfirmed step");
  EXPECT_EQ(dead.deadCells(), (std::vector<Cell>{2, 3, 4}));
  // A newer plan it may have switched to: its first steps too.
  dead.plans[2] = TimedPath{3, {2, 1, 0}};
  EXPECT_EQ(dead.deadCells(), (std::vector<Cell>{2, 3, 4, 1, 0}));
}

TEST(Precedence, DeadRobotBlocksWhereOthersReportItMayBe) {
  // Robot 3 heard robot 1 later than we did (step 2 at tick 6) and reports where it may be.
  const OwnPlan me{2, {0, 2}, 1, {0, {7, 6, 5, 4, 3}}};
  PeerView dead = peer(1, {0, {2, 3, 4, 5, 6}}, 0, 2);
  dead.state_tick = 4;
  dead.alive = false;
  dead.reported_dead.record(3, SeenOf{1, 1, 2}, {4, 5, 6});
  EXPECT_EQ(dead.deadCellsFromOurNews(), (std::vector<Cell>{2, 3, 4}));
  EXPECT_EQ(dead.deadCells(), (std::vector<Cell>{2, 3, 4, 5, 6}));
  EXPECT_TRUE(moveBlockedBy(me, 1, {&dead}));  // cell 6: only in robot 3's report
  // Also a report made on an older state than ours: it may hold a plan we never received.
  dead.state_tick = 7;
  EXPECT_EQ(dead.deadCells(), (std::vector<Cell>{2, 3, 4, 5, 6}));
  dead.reported_dead.erase(3);
  EXPECT_FALSE(moveBlockedBy(me, 1, {&dead}));
}

TEST(DeathReports, TheUnionOfCellsFollowsEachReportersLatestReport) {
  DeathReports reports;
  reports.record(3, SeenOf{1, 1, 2}, {4, 5, 6});
  reports.record(7, SeenOf{1, 1, 3}, {6, 8, 8});
  EXPECT_EQ(reports.cells(), (std::vector<Cell>{4, 5, 6, 8}));
  EXPECT_TRUE(reports.record(3, SeenOf{1, 1, 3}, {5}));  // replaces robot 3's first report
  EXPECT_EQ(reports.cells(), (std::vector<Cell>{5, 6, 8}));
  EXPECT_FALSE(reports.record(3, SeenOf{1, 1, 3}, {5}));  // the same again: nothing new
  EXPECT_TRUE(reports.record(3, SeenOf{1, 1, 4}, {5}));   // knows more, same cells
  EXPECT_EQ(reports.find(3)->knowledge, (SeenOf{1, 1, 4}));
  EXPECT_TRUE(reports.record(3, SeenOf{1, 1, 3}, {5}));
  EXPECT_TRUE(reports.names(6));  // still in robot 7's
  EXPECT_TRUE(reports.erase(7));
  EXPECT_FALSE(reports.erase(7));
  EXPECT_EQ(reports.cells(), (std::vector<Cell>{5}));
  EXPECT_FALSE(reports.names(8));
  ASSERT_NE(reports.find(3), nullptr);
  EXPECT_EQ(reports.find(3)->knowledge, (SeenOf{1, 1, 3}));
  EXPECT_EQ(reports.find(7), nullptr);
  reports.erase(3);
  EXPECT_TRUE(reports.empty());
  EXPECT_TRUE(reports.cells().empty());
}

TEST(Precedence, MayBeDeadAtIsMembershipOfTheDeadCells) {
  PeerView dead = peer(1, {0, {2, 3, 4, 5, 6}}, 0, 2);
  dead.plans[2] = TimedPath{3, {9, 10, 11, 12}};
  dead.alive = false;
  dead.reported_dead.record(3, SeenOf{1, 1, 2}, {20, 21});
  const std::vector<Cell> cells = dead.deadCells();
  for (Cell c = 0; c < 30; ++c)
    EXPECT_EQ(dead.mayBeDeadAt(c), std::find(cells.begin(), cells.end(), c) != cells.end()) << c;
  EXPECT_FALSE(dead.mayBeDeadAt(kNoCell));
}

TEST(Precedence, KnowingAsMuchNeedsTheNewestPlanAndTheFurthestStep) {
  EXPECT_TRUE(knowsAsMuch({2, 1, 5}, {2, 1, 5}));
  EXPECT_TRUE(knowsAsMuch({3, 2, 0}, {2, 1, 5}));   // it switched plans since
  EXPECT_FALSE(knowsAsMuch({2, 1, 4}, {2, 1, 5}));  // not as far
  EXPECT_FALSE(knowsAsMuch({2, 2, 9}, {3, 2, 0}));  // a plan we never received
  EXPECT_FALSE(knowsAsMuch({2, 1, 9}, {2, 2, 0}));  // it switched, we did not hear
}

TEST(Precedence, ParkedRobotBlocksForEver) {
  const OwnPlan me{2, {0, 2}, 1, {0, {0, 0, 0, 1, 2}}};  // passes 1 at tick 3
  const PeerView parked = peer(1, {0, {2, 1}}, 1, 1);    // arrived at 1 at tick 1 and stays
  const auto block = moveBlockedBy(me, 3, {&parked});
  ASSERT_TRUE(block);
  EXPECT_EQ(block->peer, 1u);
}

/// The rule as written in docs/design.md section 4, visit by visit over whole plans: the
/// oracle of the windowed check (live peers that report the plan they execute).
bool blockedByTheRule(const OwnPlan& own, int step, const std::vector<const PeerView*>& peers) {
  const Cell target = own.path.cells[static_cast<std::size_t>(step)];
  const int my_start = own.path.first_tick + step;
  for (const PeerView* peer : peers) {
    if (peer->cell == target) return true;
    for (const auto& [version, plan] : peer->candidatePlans()) {
      const int n = static_cast<int>(plan.cells.size());
      for (int k = 0; k < n; ++k) {
        if (plan.cells[static_cast<std::size_t>(k)] != target) continue;
        int end = k;
        while (end + 1 < n && plan.cells[static_cast<std::size_t>(end + 1)] == target)
          ++end;
        const int last = end + 1 == n ? std::numeric_limits<int>::max() : end;
        const int their_start = plan.first_tick + k;
        const bool first =
            their_start < my_start || (their_start == my_start && peer->priority < own.priority);
        const bool finished = version == peer->executing_version && peer->step_index > last;
        if (first && !finished) return true;
        k = end;
      }
    }
  }
  return false;
}

TEST(Precedence, TheWindowedCheckDecidesAsTheRuleOnRandomViews) {
  std::mt19937_64 rng(11);
  const auto uniform = [&](int lo, int hi) {
    return std::uniform_int_distribution<int>(lo, hi)(rng);
  };
  const auto walk = [&](int length) {
    std::vector<Cell> cells;
    for (int k = 0; k < length; ++k)
      cells.push_back(k > 0 && uniform(0, 2) == 0 ? cells.back() : uniform(0, 5));  // waits too
    return cells;
  };
  int blocked = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const OwnPlan own{9, {0, 9}, 1, TimedPath{uniform(0, 6), walk(uniform(2, 8))}};
    std::vector<PeerView> views(static_cast<std::size_t>(uniform(1, 3)));
    std::vector<const PeerView*> peers;
    for (std::size_t i = 0; i < views.size(); ++i) {
      PeerView& p = views[i];
      p.id = static_cast<RobotId>(i + 1);
      p.priority = {static_cast<std::uint64_t>(uniform(0, 1)), p.id};
      p.has_state = true;
      p.executing_version = static_cast<std::uint32_t>(uniform(1, 2));
      for (std::uint32_t v = p.executing_version; v <= 3; ++v) {
        if (v == p.executing_version || uniform(0, 1) == 1)
          p.plans[v] = TimedPath{uniform(0, 8), walk(uniform(1, 9))};
      }
      // A state names the cell of the step it reports (or none before it enters).
      const TimedPath& executing = p.plans.at(p.executing_version);
      p.step_index = uniform(-1, static_cast<int>(executing.cells.size()) - 1);
      p.cell = p.step_index < 0 ? kNoCell : executing.cells[static_cast<std::size_t>(p.step_index)];
      peers.push_back(&p);
    }
    const int step = uniform(0, static_cast<int>(own.path.cells.size()) - 1);
    const bool expected = blockedByTheRule(own, step, peers);
    ASSERT_EQ(moveBlockedBy(own, step, peers).has_value(), expected) << "trial " << trial;
    blocked += expected;
  }
  EXPECT_GT(blocked, 2000);
  EXPECT_LT(blocked, 18000);
}

TEST(TimedPath, ConflictsIncludeWaitingBeforeStartAndStayingAtTheEnd) {
  const TimedPath a{0, {0, 1, 2}};
  const TimedPath b{5, {2, 3}};  // waits at 2 until tick 5: meets a, which arrives at 2 at tick 2
  const auto c = firstConflict(a, b, 0);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->tick, 2);
  const TimedPath swap_a{0, {0, 1}};
  const TimedPath swap_b{0, {1, 0}};
  const auto s = firstConflict(swap_a, swap_b, 0);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->swap);
  EXPECT_FALSE(firstConflict(TimedPath{0, {0, 1, 2}}, TimedPath{0, {3, 4}}, 0));
}

// Fencing: a robot moves only as far as every peer it hears has confirmed, and only with a
// majority of the fleet heard, so a robot others declare dead is within its deadCells().
TEST(Fencing, MoveNeedsEveryLivePeersConfirmationOfOurStep) {
  const OwnPlan me{2, {0, 2}, 3, {0, {0, 1, 2, 3, 4}}};
  PeerView other = peer(1, {0, {9, 9}}, 0, 9);
  EXPECT_TRUE(progressUnconfirmed(me, 1, {&other}, majorityOf(2)));  // it has never seen our state
  other.setSeen({{2, {2, 2, 4}}});  // saw us executing plan 2, but not our plan 3
  EXPECT_TRUE(progressUnconfirmed(me, 1, {&other}, majorityOf(2)));
  // Holds our plan 3 but saw us executing plan 2: it takes us to be in plan 3's first steps
  // (PeerView::deadCells), as if it had seen us at its step 0.
  other.setSeen({{2, {3, 2, 4}}});
  EXPECT_FALSE(progressUnconfirmed(me, 1, {&other}, majorityOf(2)));
  EXPECT_FALSE(progressUnconfirmed(me, 2, {&other}, majorityOf(2)));
  EXPECT_TRUE(progressUnconfirmed(me, 3, {&other}, majorityOf(2)));
  other.setSeen({{2, {3, 3, 0}}});  // saw us at step 0 of plan 3
  EXPECT_FALSE(progressUnconfirmed(me, 1, {&other}, majorityOf(2)));
  EXPECT_FALSE(progressUnconfirmed(me, 2, {&other}, majorityOf(2)));  // one step beyond what it saw
  EXPECT_TRUE(
      progressUnconfirmed(me, 3, {&other}, majorityOf(2)));  // two: wait for its confirmation
  other.alive = false;                                       // declared dead: not waited for...
  EXPECT_TRUE(progressUnconfirmed(me, 3, {&other}, majorityOf(2)));  // ...but 1 of 2 is no majority
  EXPECT_FALSE(progressUnconfirmed(me, 3, {&other, &other}, majorityOf(1)));
  // Half of the fleet goes on when it holds the fleet's smallest id: here, us (robot 2).
  EXPECT_FALSE(progressUnconfirmed(me, 3, {&other}, Quorum{2, 2}));
  EXPECT_TRUE(progressUnconfirmed(me, 3, {&other}, Quorum{2, 1}));
}

TEST(Fencing, EveryStepTakenUnconfirmedIsWhereThePeerWouldBlockUsIfWeDied) {
  // Robot 1 holds our plans e..h, saw us executing e at step s; we execute v (e <= v <= h, the
  // plans it holds) or one it does not hold yet. Whatever it confirmed, every cell we may enter
  // is one that robot 1 blocks for us (PeerView::deadCells) should it declare us dead then.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    PeerView us;  // robot 1's view of us, robot 2
    us.id = 2;
    us.priority = {0, 2};
    const std::uint32_t e = 1 + rng() % 3;
    const std::uint32_t h = e + rng() % 3;
    for (std::uint32_t v = e; v <= h + 1; ++v) {
      std::vector<Cell> cells(2 + rng() % 6);
      for (Cell& c : cells)
        c = static_cast<Cell>(rng() % 40);
      us.plans[v] = TimedPath{static_cast<int>(rng() % 5), cells};
    }
    us.executing_version = e;
    us.step_index = static_cast<int>(rng() % us.plans[e].cells.size());
    us.cell = us.plans[e].cells[static_cast<std::size_t>(us.step_index)];
    const std::uint32_t v = e + rng() % (h - e + 2);  // h + 1: a plan robot 1 has not received
    const OwnPlan me{2, {0, 2}, v, us.plans[v]};
    PeerView other = peer(1, {0, {99}}, 0, 99);
    other.setSeen({{2, SeenOf{h, e, us.step_index}}});
    us.plans.erase(h + 1);
    const std::vector<Cell> blocked = us.deadCells();
    // We are past the step it saw of a plan it saw us execute.
    const int first = v == e ? us.step_index + 1 : 1;
    for (int step = first; step < static_cast<int>(me.path.cells.size()); ++step) {
      if (progressUnconfirmed(me, step, {&other}, majorityOf(2))) continue;
      const Cell c = me.path.cells[static_cast<std::size_t>(step)];
      EXPECT_NE(std::find(blocked.begin(), blocked.end(), c), blocked.end())
          << "trial " << trial << ": plan " << v << " step " << step;
    }
  }
}

TEST(Quorum, TwoDisjointSetsOfRobotsAreNeverBothAQuorum) {
  // Every pair of disjoint subsets of fleets of 1 to 8 robots (ids 1..n): the two sides of a
  // partition never both move on. A robot alone in a fleet of two is one only with id 1.
  for (std::size_t n = 1; n <= 8; ++n) {
    const Quorum q{n, 1};
    const auto holds = [&](unsigned set) {
      return q.heldBy(static_cast<std::size_t>(std::popcount(set)), (set & 1u) != 0);
    };
    for (unsigned a = 1; a < (1u << n); ++a) {
      for (unsigned b = 1; b < (1u << n); ++b) {
        if ((a & b) == 0) {
          EXPECT_FALSE(holds(a) && holds(b)) << n << " " << a << " " << b;
        }
      }
    }
  }
  EXPECT_TRUE(Quorum({2, 1}).heldBy(1, true));
  EXPECT_FALSE(Quorum({2, 1}).heldBy(1, false));
  EXPECT_FALSE(Quorum({2, std::nullopt}).heldBy(1, true));
  EXPECT_TRUE(Quorum({5, 1}).heldBy(3, false));
}

TEST(Fencing, MinorityDoesNotMove) {
  const OwnPlan me{1, {0, 1}, 1, {0, {0, 1}}};
  PeerView a = peer(2, {0, {9}}, 0, 9);
  a.setSeen({{1, {1, 1, 0}}});
  PeerView b = a;
  b.id = 3;
  EXPECT_FALSE(progressUnconfirmed(me, 1, {&a, &b}, majorityOf(5)));  // 3 of 5 heard
  b.alive = false;
  const auto block = progressUnconfirmed(me, 1, {&a, &b}, majorityOf(5));  // 2 of 5
  ASSERT_TRUE(block);
  EXPECT_EQ(block->reason(), "no quorum");
}

}  // namespace
}  // namespace mrp
