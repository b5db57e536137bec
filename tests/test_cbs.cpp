// CBS and ECBS against the joint state-space A* oracle on tiny random instances, plus unit tests
// of the pieces (constraint tables, MDDs, weighted vertex cover).
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "mrp/cbs.hpp"
#include "mrp/cbs_corridor.hpp"
#include "mrp/cbs_low_level.hpp"
#include "mrp/joint_astar.hpp"
#include "mrp/mdd.hpp"
#include "mrp/validator.hpp"
#include "mrp/weighted_vertex_cover.hpp"
#include "plan_check.hpp"
#include "random_instances.hpp"

namespace mrp {
namespace {

Grid gridFromRows(const std::vector<std::string>& rows) {
  std::vector<std::uint8_t> cells;
  for (const auto& r : rows) {
    for (const char ch : r)
      cells.push_back(Grid::isPassableChar(ch) ? 1 : 0);
  }
  return Grid(static_cast<int>(rows.front().size()), static_cast<int>(rows.size()), cells);
}

Instance makeInstance(const Grid& grid, const std::vector<std::pair<Point, Point>>& agents) {
  Instance instance{grid, {}};
  for (std::size_t i = 0; i < agents.size(); ++i) {
    instance.agents.push_back(
        {static_cast<RobotId>(i), grid.cellOf(agents[i].first), grid.cellOf(agents[i].second)});
  }
  return instance;
}

std::string check(const Instance& instance, const MultiAgentResult& r) {
  return test::planError(instance, r);
}

TEST(JointAStar, SwapInTwoRowsCostsSix) {
  // Parity: the robot that leaves the top row needs 4 moves, the other 2.
  const Instance instance =
      makeInstance(gridFromRows({"...", "..."}), {{{0, 0}, {2, 0}}, {{2, 0}, {0, 0}}});
  DistanceCache d(instance.grid);
  const auto joint = planJointAStar(instance, d);
  ASSERT_TRUE(joint.solved());
  EXPECT_EQ(joint.sum_of_costs, 6);
  EXPECT_EQ(check(instance, joint), "");
  const auto cbs = solveCbs(instance, d);
  ASSERT_TRUE(cbs.plan.solved());
  EXPECT_EQ(cbs.plan.sum_of_costs, 6);
}

TEST(JointAStar, LeavingTheGoalChargesTheWaitsThere) {
  // Robot 0 starts on its goal, the middle of a corridor with one side pocket; robot 1 must pass
  // through it, so robot 0 steps into the pocket and back: cost 3 (not 0), robot 1 cost 4.
  const Instance instance =
      makeInstance(gridFromRows({".....", "@@.@@"}), {{{2, 0}, {2, 0}}, {{0, 0}, {4, 0}}});
  DistanceCache d(instance.grid);
  const auto joint = planJointAStar(instance, d);
  ASSERT_TRUE(joint.solved());
  EXPECT_EQ(joint.sum_of_costs, 3 + 4);  // robot 0 leaves at tick 1 and is back at tick 3
  EXPECT_EQ(check(instance, joint), "");
  for (const auto& options : {CbsOptions{}, CbsOptions::none()}) {
    const auto cbs = solveCbs(instance, d, options);
    ASSERT_TRUE(cbs.plan.solved());
    EXPECT_EQ(cbs.plan.sum_of_costs, joint.sum_of_costs);
    EXPECT_EQ(check(instance, cbs.plan), "");
  }
}

TEST(JointAStar, UnsolvableCorridorSwapIsNoPath) {
  const Instance instance =
      makeInstance(gridFromRows({"...."}), {{{0, 0}, {3, 0}}, {{3, 0}, {0, 0}}});
  DistanceCache d(instance.grid);
  EXPECT_EQ(planJointAStar(instance, d).status, PlanStatus::NoPath);
  CbsOptions options;
  options.max_hl_nodes = 500;
  EXPECT_FALSE(solveCbs(instance, d, options).plan.solved());
}

TEST(ConstraintTable, LengthAtLeastIsNotMetByWaitingAtTheGoal) {
  const Grid grid = gridFromRows({"...."});
  cbs::ConstraintTable t(0, 3);
  t.add(cbs::Constraint::lengthAtLeast(0, 3, 5));
  EXPECT_FALSE(t.satisfiedBy({0, 1, 2, 3, 3, 3}));  // arrives at tick 3 and waits
  EXPECT_TRUE(t.satisfiedBy({0, 1, 2, 3, 2, 3}));
  DistanceTable h(grid, 3);
  const auto r = cbs::planAgent(grid, h, 0, t, nullptr, 1.0, Deadline::never());
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(pathCost(r.path), 5);
  EXPECT_TRUE(t.satisfiedBy(r.path));
}

TEST(ConstraintTable, OthersLengthAtMostBansTheirGoalForEver) {
  cbs::ConstraintTable t(1, 0);
  t.add(cbs::Constraint::lengthAtMost(0, 2, 4));
  EXPECT_FALSE(t.vertexBlocked(2, 3));
  EXPECT_TRUE(t.vertexBlocked(2, 4));
  EXPECT_TRUE(t.vertexBlocked(2, 1000));
  EXPECT_EQ(t.latestArrival(), cbs::kForever);
}

TEST(Mdd, CorridorIsSingletonAndOpenGridIsNot) {
  const Grid corridor = gridFromRows({"...."});
  DistanceTable h(corridor, 3);
  const cbs::ConstraintTable none(0, 3);
  const cbs::Mdd m(corridor, h, 0, none, 3);
  for (int t = 0; t <= 3; ++t)
    EXPECT_TRUE(m.singleton(t, t));
  const Grid open = gridFromRows({"..", ".."});
  DistanceTable h2(open, 3);
  const cbs::ConstraintTable none2(0, 3);
  const cbs::Mdd m2(open, h2, 0, none2, 2);
  EXPECT_TRUE(m2.singleton(0, 0));
  EXPECT_EQ(m2.level(1).size(), 2u);
  EXPECT_TRUE(m2.singleton(2, 3));
}

TEST(ConflictAvoidanceTable, CountsAndTakesBackPaths) {
  // 4x1 corridor cells 0..3: a sits at 0 then moves right to park at 2; b moves 3 -> 1.
  const Path a{0, 0, 1, 2};
  const Path b{3, 2, 1};
  cbs::ConflictAvoidanceTable cat;
  cat.reset(4);
  cat.addPath(a);
  EXPECT_EQ(cat.conflicts(1, 0, 0), 1);  // into a's cell at tick 1
  EXPECT_EQ(cat.conflicts(1, 2, 2), 1);  // a parks at 2 from tick 3
  EXPECT_EQ(cat.conflicts(1, 0, 2), 0);
  EXPECT_EQ(cat.conflicts(3, 2, 5), 1);  // a is parked at 2 from tick 3 on
  EXPECT_EQ(cat.conflicts(3, 2, 1), 0);
  cat.addPath(b);
  EXPECT_EQ(cat.conflicts(3, 2, 0), 1);  // b is in 2 at tick 1
  EXPECT_EQ(cat.conflicts(1, 2, 1), 1);  // swap with b's move 2 -> 1 between ticks 1 and 2
  EXPECT_EQ(cat.conflicts(0, 1, 1), 2);  // a is in 1 at tick 2, and b parks there from tick 2
  cat.removePath(b);
  cbs::ConflictAvoidanceTable only_a;
  only_a.reset(4);
  only_a.addPath(a);
  for (Cell from = 0; from < 4; ++from) {
    for (Cell to = std::max(0, from - 1); to <= std::min(3, from + 1); ++to) {
      for (int t = 0; t < 6; ++t)
        EXPECT_EQ(cat.conflicts(from, to, t), only_a.conflicts(from, to, t)) << from << to << t;
    }
  }
}

TEST(WeightedVertexCover, SmallGraphs) {
  using cbs::WeightedEdge;
  EXPECT_EQ(cbs::minWeightedVertexCover(3, {}), 0);
  EXPECT_EQ(cbs::minWeightedVertexCover(2, {{0, 1, 3}}), 3);
  // Triangle of weight-1 edges: two vertices of value 1 are needed.
  EXPECT_EQ(cbs::minWeightedVertexCover(3, {{0, 1, 1}, {1, 2, 1}, {0, 2, 1}}), 2);
  // Star: the centre covers all.
  EXPECT_EQ(cbs::minWeightedVertexCover(4, {{0, 1, 2}, {0, 2, 2}, {0, 3, 1}}), 2);
  // Path a-b-c with weights 2 and 3: x_b = 3.
  EXPECT_EQ(cbs::minWeightedVertexCover(3, {{0, 1, 2}, {1, 2, 3}}), 3);
  // Greedy matching bound beyond the exact limit is still a lower bound.
  EXPECT_LE(cbs::minWeightedVertexCover(3, {{0, 1, 1}, {1, 2, 1}, {0, 2, 1}}, 2), 2);
}

struct Variant {
  std::string name;
  CbsOptions options;
};

std::vector<Variant> ablations() {
  std::vector<Variant> v{{"all", CbsOptions{}}, {"none", CbsOptions::none()}};
  auto off = [&](const std::string& name, bool CbsOptions::*field) {
    CbsOptions o;
    o.*field = false;
    v.push_back({"no-" + name, o});
  };
  off("icbs", &CbsOptions::prioritize_conflicts);
  off("bypass", &CbsOptions::bypass);
  off("cat", &CbsOptions::conflict_avoidance);
  off("wdg", &CbsOptions::wdg_heuristic);
  off("target", &CbsOptions::target_reasoning);
  off("rectangle", &CbsOptions::rectangle_reasoning);
  off("corridor", &CbsOptions::corridor_reasoning);
  off("disjoint", &CbsOptions::disjoint_splitting);
  CbsOptions only_disjoint = CbsOptions::none();
  only_disjoint.disjoint_splitting = true;
  v.push_back({"only-disjoint", only_disjoint});
  return v;
}

TEST(Cbs, MatchesJointAStarOnRandomTinyInstances) {
  std::mt19937_64 rng(2024);
  const auto variants = ablations();
  int compared = 0;
  int unsolvable = 0;
  int skipped = 0;
  int waits_needed = 0;  // instances whose optimum exceeds the sum of distances
  int variant_timeouts = 0;
  std::array<std::int64_t, cbs::kConflictKinds> splits{};  // of the full solver
  std::int64_t inner_rectangle_splits = 0;                 // of the full solver
  std::int64_t pseudo_corridor_splits = 0;                 // of the full solver
  constexpr std::int64_t kNodeBudget = 20000;
  for (int iter = 0; compared < 320 && iter < 2000; ++iter) {
    std::uniform_int_distribution<int> side(3, 6);
    std::uniform_int_distribution<int> robots(2, 4);
    std::uniform_real_distribution<double> density(0.0, 0.3);
    const int w = side(rng);
    const int h = side(rng);
    const Grid grid = test::randomGrid(w, h, density(rng), rng);
    const auto k = static_cast<std::size_t>(robots(rng));
    if (static_cast<std::size_t>(grid.passableCount()) < k + 1) continue;
    const Instance instance = test::randomInstance(grid, k, rng);
    DistanceCache d(grid);
    // Budgets are node counts, not time, so the compared set does not depend on machine load.
    const auto joint = planJointAStar(instance, d, Deadline::never(), 300000);
    if (joint.status == PlanStatus::Timeout) {
      ++skipped;
      continue;
    }
    const std::string where = std::to_string(w) + "x" + std::to_string(h) +
                              " k=" + std::to_string(k) + " iter=" + std::to_string(iter);
    if (joint.status == PlanStatus::NoPath) {
      ++unsolvable;
      CbsOptions options;
      options.max_hl_nodes = 200;
      const auto cbs = solveCbs(instance, d, options);
      EXPECT_FALSE(cbs.plan.solved()) << where;
      continue;
    }
    ASSERT_EQ(check(instance, joint), "") << where;
    std::int64_t distances = 0;
    for (const Agent& a : instance.agents)
      distances += d.get(a.goal).at(a.start);
    waits_needed += joint.sum_of_costs > distances;
    ++compared;
    for (const Variant& v : variants) {
      CbsOptions options = v.options;
      options.max_hl_nodes = kNodeBudget;
      const auto cbs = solveCbs(instance, d, options);
      if (v.name != "all" && cbs.plan.status == PlanStatus::Timeout) {
        // Weaker variants may need far more nodes on a few instances; the full solver may not.
        ++variant_timeouts;
        continue;
      }
      if (v.name == "all") {
        inner_rectangle_splits += cbs.stats.inner_rectangle_splits;
        pseudo_corridor_splits += cbs.stats.pseudo_corridor_splits;
        for (int i = 0; i < cbs::kConflictKinds; ++i)
          splits[static_cast<std::size_t>(i)] +=
              cbs.stats.conflicts_split[static_cast<std::size_t>(i)];
      }
      EXPECT_TRUE(cbs.plan.solved())
          << v.name << " " << where << " " << toString(cbs.plan.status) << " hl "
          << cbs.stats.hl_expanded << " opt " << joint.sum_of_costs;
      if (!cbs.plan.solved()) continue;
      EXPECT_EQ(check(instance, cbs.plan), "") << v.name << " " << where;
      EXPECT_EQ(cbs.plan.sum_of_costs, joint.sum_of_costs) << v.name << " " << where;
      EXPECT_LE(cbs.stats.root_lower_bound, joint.sum_of_costs) << v.name << " " << where;
      EXPECT_EQ(cbs.stats.lower_bound, joint.sum_of_costs) << v.name << " " << where;
    }
    for (const double weight : {1.2, 1.5, 2.0}) {
      for (CbsOptions options : {CbsOptions::ecbs(weight), CbsOptions::eecbs(weight)}) {
        const std::string name = options.explicit_estimation ? "eecbs " : "ecbs ";
        options.max_hl_nodes = kNodeBudget;
        const auto ecbs = solveCbs(instance, d, options);
        if (ecbs.plan.status == PlanStatus::Timeout) {
          ++variant_timeouts;
          continue;
        }
        ASSERT_TRUE(ecbs.plan.solved()) << name << weight << " " << where;
        EXPECT_EQ(check(instance, ecbs.plan), "") << name << weight << " " << where;
        EXPECT_GE(ecbs.plan.sum_of_costs, joint.sum_of_costs) << where;
        EXPECT_LE(static_cast<double>(ecbs.plan.sum_of_costs),
                  weight * static_cast<double>(joint.sum_of_costs) + 1e-9)
            << name << weight << " " << where;
        EXPECT_LE(ecbs.stats.lower_bound, joint.sum_of_costs) << name << where;
        EXPECT_LE(ecbs.stats.root_lower_bound, joint.sum_of_costs) << name << where;
      }
    }
  }
  EXPECT_GE(compared, 300) << "skipped (oracle timeout) " << skipped;
  // The instances must exercise coordination, not just independent shortest paths.
  EXPECT_GE(waits_needed, 30);
  // The reasoning techniques must actually fire, or switching them off tests nothing.
  EXPECT_GT(splits[static_cast<std::size_t>(cbs::ConflictKind::Target)], 0);
  EXPECT_GT(splits[static_cast<std::size_t>(cbs::ConflictKind::Rectangle)], 0);
  EXPECT_GT(inner_rectangle_splits, 0);  // the generalised rule, with its dominator check
  EXPECT_GT(splits[static_cast<std::size_t>(cbs::ConflictKind::Corridor)], 0);
  EXPECT_GT(pseudo_corridor_splits, 0);
  // Out of 320 * 17 runs of the weaker variants, ECBS and EECBS, only a handful may hit the
  // budget.
  EXPECT_LE(variant_timeouts, 10);
  RecordProperty("compared", compared);
  RecordProperty("unsolvable", unsolvable);
  RecordProperty("skipped", skipped);
  std::cout << "compared " << compared << ", coordination needed " << waits_needed
            << ", unsolvable " << unsolvable << ", oracle over budget " << skipped
            << ", variant runs over budget " << variant_timeouts << "; full solver split "
            << splits[0] << " vertex, " << splits[1] << " edge, " << splits[2] << " target, "
            << splits[3] << " rectangle (" << inner_rectangle_splits
            << " entered after the start), " << splits[4] << " corridor conflicts ("
            << pseudo_corridor_splits << " pseudo-corridors)\n";
}

TEST(Cbs, CorridorReasoningMatchesJointAStarOnDenseGrids) {
  // Dense obstacles leave many chains of degree-2 cells, so corridor splits are frequent here;
  // with and without them (and with everything else on or off) CBS must find the optimum.
  std::mt19937_64 rng(77);
  int compared = 0;
  std::int64_t corridor_splits = 0;
  int timeouts = 0;
  for (int iter = 0; compared < 150 && iter < 2000; ++iter) {
    std::uniform_int_distribution<int> side(4, 7);
    std::uniform_int_distribution<int> robots(2, 4);
    std::uniform_real_distribution<double> density(0.3, 0.5);
    const Grid grid = test::randomGrid(side(rng), side(rng), density(rng), rng);
    const auto k = static_cast<std::size_t>(robots(rng));
    if (static_cast<std::size_t>(grid.passableCount()) < k + 2) continue;
    const Instance instance = test::randomInstance(grid, k, rng);
    DistanceCache d(grid);
    const auto joint = planJointAStar(instance, d, Deadline::never(), 300000);
    if (joint.status != PlanStatus::Solved) continue;
    CbsOptions no_corridor;
    no_corridor.corridor_reasoning = false;
    no_corridor.max_hl_nodes = 5000;
    // Instances too hard for CBS without corridor reasoning (trees of dead ends, say) are
    // skipped: they say nothing about it.
    const auto reference = solveCbs(instance, d, no_corridor);
    if (reference.plan.status == PlanStatus::Timeout) continue;
    ++compared;
    ASSERT_TRUE(reference.plan.solved()) << "iter " << iter;
    EXPECT_EQ(reference.plan.sum_of_costs, joint.sum_of_costs) << "iter " << iter;
    CbsOptions only_corridor = CbsOptions::none();
    only_corridor.corridor_reasoning = true;
    for (CbsOptions options : {CbsOptions{}, only_corridor}) {
      // The full solver gets the same budget as the reference; plain CBS may need more.
      options.max_hl_nodes = 5000;
      const auto cbs = solveCbs(instance, d, options);
      if (cbs.plan.status == PlanStatus::Timeout && !options.wdg_heuristic) {
        ++timeouts;
        continue;
      }
      ASSERT_TRUE(cbs.plan.solved())
          << "iter " << iter << " opt " << joint.sum_of_costs << " " << toString(cbs.plan.status)
          << " corridor " << options.corridor_reasoning << " wdg " << options.wdg_heuristic
          << " hl " << cbs.stats.hl_expanded << " lb " << cbs.stats.lower_bound;
      EXPECT_EQ(check(instance, cbs.plan), "") << "iter " << iter;
      EXPECT_EQ(cbs.plan.sum_of_costs, joint.sum_of_costs) << "iter " << iter;
      EXPECT_EQ(cbs.stats.lower_bound, joint.sum_of_costs) << "iter " << iter;
      corridor_splits +=
          cbs.stats.conflicts_split[static_cast<std::size_t>(cbs::ConflictKind::Corridor)];
    }
  }
  EXPECT_GE(compared, 150);
  EXPECT_GE(corridor_splits, 20);
  EXPECT_LE(timeouts, 15);
  std::cout << "dense grids: compared " << compared << ", corridor splits " << corridor_splits
            << ", plain-variant runs over budget " << timeouts << "\n";
}

struct OnOff {
  CbsStats with;
  CbsStats without;
};

/// Solves `instance` with `with`, once with the switch `reasoning` on and once off: both find
/// `optimum`, the plan with it is valid and takes fewer HL nodes.
OnOff expectReasoningHelps(const Instance& instance, DistanceCache& d, CbsOptions with,
                           bool CbsOptions::*reasoning, std::int64_t optimum) {
  with.*reasoning = true;
  CbsOptions without = with;
  without.*reasoning = false;
  const auto r = solveCbs(instance, d, with);
  const auto plain = solveCbs(instance, d, without);
  EXPECT_TRUE(r.plan.solved());
  EXPECT_TRUE(plain.plan.solved());
  EXPECT_EQ(r.plan.sum_of_costs, optimum);
  EXPECT_EQ(plain.plan.sum_of_costs, optimum);
  if (r.plan.solved()) {
    EXPECT_EQ(check(instance, r.plan), "");
  }
  EXPECT_LT(r.stats.hl_expanded, plain.stats.hl_expanded);
  return {r.stats, plain.stats};
}

TEST(Cbs, RectangleConflictIsSplitOnceWithBarriers) {
  // Any pair of shortest paths crosses in the rectangle [2,3] x [2,3] at the same tick, so one
  // agent must wait once: 6 + 7. Plain CBS splits on many symmetric vertex conflicts.
  const Grid grid = gridFromRows({"......", "......", "......", "......", "......", "......"});
  const Instance instance = makeInstance(grid, {{{2, 0}, {3, 5}}, {{0, 2}, {5, 3}}});
  DistanceCache d(grid);
  const auto joint = planJointAStar(instance, d);
  ASSERT_TRUE(joint.solved());
  EXPECT_EQ(joint.sum_of_costs, 13);
  CbsOptions with;
  with.wdg_heuristic = false;  // so the root is split on a conflict, not solved by the bound
  const CbsStats stats =
      expectReasoningHelps(instance, d, with, &CbsOptions::rectangle_reasoning, 13).with;
  EXPECT_GE(stats.conflicts_split[static_cast<std::size_t>(cbs::ConflictKind::Rectangle)], 1);
}

TEST(Cbs, RectangleEnteredThroughADoorIsSplitOnce) {
  // q leaves its dead end upwards, then turns right at (1,3): its run into the room starts
  // there, not at its start, and every shortest path of q passes that door. p comes down the
  // corridor at x = 3. Every pair of shortest paths meets in [3,5] x [3,5] at one tick.
  const Grid grid =
      gridFromRows({"@@@.@@@", "@@@.@@@", "@@@....", "@......", "@.@....", "@@@....", "@@@...."});
  const Instance instance = makeInstance(grid, {{{3, 0}, {5, 6}}, {{1, 4}, {6, 5}}});
  DistanceCache d(grid);
  const auto joint = planJointAStar(instance, d);
  ASSERT_TRUE(joint.solved());
  EXPECT_EQ(joint.sum_of_costs, 17);
  for (const bool icbs : {true, false}) {
    SCOPED_TRACE(icbs ? "with ICBS" : "without ICBS");
    CbsOptions with = CbsOptions::none();
    with.prioritize_conflicts = icbs;
    const OnOff runs =
        expectReasoningHelps(instance, d, with, &CbsOptions::rectangle_reasoning, 17);
    EXPECT_GE(runs.with.inner_rectangle_splits, 1);
  }
}

TEST(Cbs, RectangleReasoningMatchesJointAStarInRooms) {
  // Rooms joined by doors: agents enter rooms through doors, so rectangles with entries after
  // the start (the generalised rule and its dominator check) are frequent here.
  std::mt19937_64 rng(4242);
  int compared = 0;
  std::int64_t rectangle_splits = 0;
  std::int64_t inner_splits = 0;
  for (int iter = 0; compared < 120 && iter < 2000; ++iter) {
    const Grid grid = test::roomsGrid(2, 2, 3, rng);
    std::uniform_int_distribution<int> robots(2, 3);
    const Instance instance =
        test::randomInstance(grid, static_cast<std::size_t>(robots(rng)), rng);
    DistanceCache d(grid);
    const auto joint = planJointAStar(instance, d, Deadline::never(), 300000);
    if (joint.status != PlanStatus::Solved) continue;
    ++compared;
    CbsOptions only_rectangle = CbsOptions::none();
    only_rectangle.rectangle_reasoning = true;
    CbsOptions icbs_rectangle = only_rectangle;
    icbs_rectangle.prioritize_conflicts = true;
    for (CbsOptions options : {CbsOptions{}, only_rectangle, icbs_rectangle}) {
      options.max_hl_nodes = 20000;
      const auto cbs = solveCbs(instance, d, options);
      ASSERT_TRUE(cbs.plan.solved()) << "iter " << iter << " " << toString(cbs.plan.status);
      EXPECT_EQ(check(instance, cbs.plan), "") << "iter " << iter;
      EXPECT_EQ(cbs.plan.sum_of_costs, joint.sum_of_costs) << "iter " << iter;
      EXPECT_EQ(cbs.stats.lower_bound, joint.sum_of_costs) << "iter " << iter;
      rectangle_splits +=
          cbs.stats.conflicts_split[static_cast<std::size_t>(cbs::ConflictKind::Rectangle)];
      inner_splits += cbs.stats.inner_rectangle_splits;
    }
  }
  EXPECT_GE(compared, 120);
  EXPECT_GE(inner_splits, 20);
  std::cout << "rooms: compared " << compared << ", rectangle splits " << rectangle_splits
            << ", with an entry after the start " << inner_splits << "\n";
}

TEST(Corridor, FindsTheChainAndItsEnds) {
  const Grid grid = gridFromRows({"..@@@@@..", ".........", "..@@@@@.."});
  cbs::Corridor c;
  ASSERT_TRUE(cbs::findCorridor(grid, grid.cellOf({4, 1}), c));
  ASSERT_EQ(c.interior.size(), 5u);
  const std::array<Cell, 2> ends = {c.end[0], c.end[1]};
  EXPECT_TRUE((ends == std::array<Cell, 2>{grid.cellOf({1, 1}), grid.cellOf({7, 1})}) ||
              (ends == std::array<Cell, 2>{grid.cellOf({7, 1}), grid.cellOf({1, 1})}));
  EXPECT_FALSE(cbs::findCorridor(grid, grid.cellOf({1, 1}), c));  // degree 3
  // A ring of degree-2 cells has no ends.
  const Grid ring = gridFromRows({"...", ".@.", "..."});
  EXPECT_FALSE(cbs::findCorridor(ring, ring.cellOf({1, 0}), c));
}

TEST(Corridor, EarliestVisitAvoidingTheCorridorGoesAround) {
  // From (0,1) to (8,1): 8 through the corridor; entering (8,1) not from (7,1) costs 10 (via row 0
  // or 2 at the right end); a range ban on the target until tick 8 delays it to 9.
  const Grid grid = gridFromRows({"..@@@@@..", ".........", "..@@@@@.."});
  const Cell target = grid.cellOf({8, 1});
  DistanceTable h(grid, target);
  cbs::ConstraintTable t(0, target);
  EXPECT_EQ(cbs::earliestVisit(grid, h, grid.cellOf({0, 1}), t, kNoCell, 100), 8);
  EXPECT_EQ(cbs::earliestVisit(grid, h, grid.cellOf({0, 1}), t, grid.cellOf({7, 1}), 100), 10);
  EXPECT_EQ(cbs::earliestVisit(grid, h, grid.cellOf({0, 1}), t, kNoCell, 5), 6);  // over bound
  t.add(cbs::Constraint::range(0, target, 0, 8));
  EXPECT_EQ(cbs::earliestVisit(grid, h, grid.cellOf({0, 1}), t, kNoCell, 100), 9);
}

TEST(Cbs, CorridorConflictIsSplitOnceOnTheExits) {
  // Two robots swap ends of a corridor of 5 cells; one must let the other through first. Plain
  // CBS splits on one vertex or swap conflict at a time along the corridor.
  const Grid grid = gridFromRows({"..@@@@@..", ".........", "..@@@@@.."});
  const Instance instance = makeInstance(grid, {{{0, 1}, {8, 1}}, {{8, 1}, {0, 1}}});
  DistanceCache d(grid);
  const auto joint = planJointAStar(instance, d);
  ASSERT_TRUE(joint.solved());
  CbsOptions with;
  with.wdg_heuristic = false;  // so that nodes are split, not solved by the root bound
  const OnOff runs =
      expectReasoningHelps(instance, d, with, &CbsOptions::corridor_reasoning, joint.sum_of_costs);
  EXPECT_GE(runs.with.conflicts_split[static_cast<std::size_t>(cbs::ConflictKind::Corridor)], 1);
  std::cout << "corridor: HL expanded " << runs.with.hl_expanded << " with, "
            << runs.without.hl_expanded << " without corridor reasoning (SOC " << joint.sum_of_costs
            << ")\n";
  const auto full = solveCbs(instance, d);
  ASSERT_TRUE(full.plan.solved());
  EXPECT_EQ(full.plan.sum_of_costs, joint.sum_of_costs);
}

}  // namespace
}  // namespace mrp
