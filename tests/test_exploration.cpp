// The exploration core: the line-of-sight sensor, the belief merge and Greedy Mapping's target
// choice, with and without the claims of higher-priority robots.
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <random>

#include "mrp/explore/belief_map.hpp"
#include "mrp/explore/exploration_verdict.hpp"
#include "mrp/explore/greedy_mapping.hpp"
#include "mrp/explore/line_of_sight.hpp"
#include "mrp/explore/team_exploration.hpp"
#include "mrp/input_error.hpp"
#include "mrp/svg_writer.hpp"
#include "mrp/validator.hpp"
#include "random_instances.hpp"

namespace mrp::explore {
namespace {

Grid gridOf(const std::vector<std::string>& rows) {
  std::vector<std::uint8_t> passable;
  for (const auto& r : rows)
    for (const char ch : r)
      passable.push_back(ch == '.' ? 1 : 0);
  return Grid(static_cast<int>(rows.front().size()), static_cast<int>(rows.size()), passable);
}

bool sees(const Grid& g, Point from, Point to, int range) {
  const Observation o = sense(g, g.cellOf(from), SensorModel{range});
  const Cell c = g.cellOf(to);
  return std::count(o.free.begin(), o.free.end(), c) +
             std::count(o.blocked.begin(), o.blocked.end(), c) >
         0;
}

TEST(LineOfSight, AWallIsSeenAndWhatIsBehindItIsNot) {
  const Grid g = gridOf({".....", "..@..", "....."});
  EXPECT_TRUE(sees(g, {2, 0}, {2, 1}, 4));   // the wall
  EXPECT_FALSE(sees(g, {2, 0}, {2, 2}, 4));  // straight behind it
  EXPECT_TRUE(sees(g, {2, 0}, {0, 2}, 4));   // past its side
  EXPECT_TRUE(sees(g, {0, 0}, {4, 0}, 4));   // along the open row
}

TEST(LineOfSight, TheRangeIsAEuclideanDisc) {
  const Grid g = gridOf({"...........", "...........", "...........", "...........", "...........",
                         "...........", "..........."});
  const Observation o = sense(g, g.cellOf({5, 3}), SensorModel{3});
  EXPECT_TRUE(o.blocked.empty());
  for (Cell c = 0; c < g.size(); ++c) {
    const Point p = g.pointOf(c);
    const bool in = (p.x - 5) * (p.x - 5) + (p.y - 3) * (p.y - 3) <= 9;
    EXPECT_EQ(std::count(o.free.begin(), o.free.end(), c), in ? 1 : 0) << toString(p);
  }
}

TEST(LineOfSight, ObservationsAgreeWithTheTrueMapAndAlwaysIncludeTheNeighbours) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Grid g = test::randomGrid(12, 9, 0.3, rng);
    for (Cell c = 0; c < g.size(); ++c) {
      if (!g.passable(c)) continue;
      const Observation o = sense(g, c, SensorModel{3});
      for (const Cell f : o.free)
        EXPECT_TRUE(g.passable(f));
      for (const Cell b : o.blocked)
        EXPECT_FALSE(g.passable(b));
      EXPECT_TRUE(std::count(o.free.begin(), o.free.end(), c));
      const Point p = g.pointOf(c);
      for (const Point q :
           {Point{p.x + 1, p.y}, Point{p.x - 1, p.y}, Point{p.x, p.y + 1}, Point{p.x, p.y - 1}}) {
        if (g.inBounds(q)) {
          EXPECT_TRUE(sees(g, p, q, 3));
        }
      }
    }
  }
}

TEST(BeliefMap, MergingIsTheSameInAnyOrderAndAnyNumberOfTimes) {
  std::mt19937_64 rng(11);
  const Grid g = test::randomGrid(16, 16, 0.25, rng);
  std::vector<Observation> seen;
  for (int i = 0; i < 40; ++i) {
    Cell c = 0;
    do
      c = static_cast<Cell>(rng() % static_cast<std::uint64_t>(g.size()));
    while (!g.passable(c));
    seen.push_back(sense(g, c, SensorModel{3}));
  }
  BeliefMap reference(16, 16);
  for (const Observation& o : seen)
    reference.observe(o);
  for (int trial = 0; trial < 20; ++trial) {
    std::shuffle(seen.begin(), seen.end(), rng);
    // Split among three robots, each merging the others' maps at the end, one twice.
    std::vector<BeliefMap> robots(3, BeliefMap(16, 16));
    for (std::size_t i = 0; i < seen.size(); ++i)
      robots[rng() % 3].observe(seen[i]);
    BeliefMap merged = robots[2];
    merged.merge(robots[0]);
    merged.merge(robots[1]);
    EXPECT_FALSE(merged.merge(robots[0]));
    EXPECT_EQ(merged, reference);
    EXPECT_EQ(merged.knownCount(), reference.knownCount());
  }
}

TEST(BeliefMap, FreeAndBlockedJoinToBlockedWhicheverComesFirst) {
  BeliefMap a(2, 1), b(2, 1);
  EXPECT_TRUE(a.observe(0, Belief::Free));
  EXPECT_TRUE(a.observe(0, Belief::Blocked));
  EXPECT_TRUE(b.observe(0, Belief::Blocked));
  EXPECT_FALSE(b.observe(0, Belief::Free));
  EXPECT_EQ(a, b);
  EXPECT_FALSE(a.observe(0, Belief::Unknown));
  EXPECT_FALSE(a.observe(7, Belief::Free));  // off the map
  EXPECT_EQ(a.knownCount(), 1);
}

// Greedy Mapping for one robot, walked on shortest paths through known-free cells.
BeliefMap greedyMapping(const Grid& g, Cell start, const SensorModel& sensor, int* moves) {
  BeliefMap belief(g.width(), g.height());
  belief.observe(sense(g, start, sensor));
  Cell at = start;
  *moves = 0;
  while (auto target = closestInformativeCell(belief, at, sensor, {})) {
    // Walk a shortest way there, sensing at every cell.
    const Grid free = belief.knownFreeGrid();
    std::vector<Cell> parent(static_cast<std::size_t>(g.size()), kNoCell);
    std::deque<Cell> open{at};
    parent[static_cast<std::size_t>(at)] = at;
    while (!open.empty()) {
      const Cell c = open.front();
      open.pop_front();
      for (const Cell n : free.neighbours(c)) {
        if (parent[static_cast<std::size_t>(n)] != kNoCell) continue;
        parent[static_cast<std::size_t>(n)] = c;
        open.push_back(n);
      }
    }
    std::vector<Cell> way;
    for (Cell c = target->cell; c != at; c = parent[static_cast<std::size_t>(c)])
      way.push_back(c);
    EXPECT_EQ(static_cast<int>(way.size()), target->distance);
    std::reverse(way.begin(), way.end());
    for (const Cell c : way) {
      EXPECT_TRUE(g.passable(c));
      belief.observe(sense(g, c, sensor));
      ++*moves;
    }
    at = target->cell;
  }
  return belief;
}

TEST(GreedyMapping, OneRobotMapsEverythingItCanReachAndNothingWrong) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 30; ++trial) {
    const Grid g = trial % 2 ? test::randomGrid(20, 14, 0.3, rng) : test::roomsGrid(3, 2, 5, rng);
    Cell start = 0;
    while (!g.passable(start))
      ++start;
    int moves = 0;
    const BeliefMap belief = greedyMapping(g, start, SensorModel{2}, &moves);
    // Every cell is unknown or as it is; every free cell is known (the generators connect them).
    for (Cell c = 0; c < g.size(); ++c) {
      if (belief.known(c)) {
        EXPECT_EQ(belief.at(c), g.passable(c) ? Belief::Free : Belief::Blocked);
      }
      if (g.passable(c)) {
        EXPECT_TRUE(belief.knownFree(c)) << "trial " << trial << " cell " << c;
      }
    }
    EXPECT_GT(moves, 0);
  }
}

TEST(GreedyMapping, TheClosestInformativeCellIsChosenTiesToTheSmallerCell) {
  // Known: the middle row; unknown: everything else. From the middle, both ends are as close.
  BeliefMap belief(7, 3);
  for (int x = 0; x < 7; ++x)
    belief.observe(7 + x, Belief::Free);
  for (int x = 0; x < 7; ++x)
    belief.observe(x, Belief::Blocked);
  for (int x = 1; x < 6; ++x)
    belief.observe(14 + x, Belief::Blocked);
  // Row 2 keeps two unknown cells, under x = 0 and x = 6.
  const SensorModel sensor{1};
  const auto t = closestInformativeCell(belief, 10, sensor, {});
  ASSERT_TRUE(t);
  EXPECT_EQ(t->cell, 7);  // (0, 1): 3 moves, as (6, 1), and the smaller cell
  EXPECT_EQ(t->distance, 3);
  EXPECT_EQ(t->gain, 1);
}

TEST(GreedyMapping, AViewpointIsNoTargetEvenWithUnknownCellsInRange) {
  // A sensor that looked from a cell saw all it can from there: unknown cells that the belief
  // predicts in its range are hidden from it.
  BeliefMap belief(3, 2);
  belief.observe(0, Belief::Free);
  belief.observe(1, Belief::Free);
  belief.observe(3, Belief::Free);
  const SensorModel sensor{2};
  ASSERT_TRUE(closestInformativeCell(belief, 0, sensor, {}));
  EXPECT_EQ(closestInformativeCell(belief, 0, sensor, {})->cell, 0);
  belief.markViewpoint(0);
  const auto t = closestInformativeCell(belief, 0, sensor, {});
  ASSERT_TRUE(t);
  EXPECT_NE(t->cell, 0);
  EXPECT_TRUE(belief.viewpoint(0));
  BeliefMap other(3, 2);
  EXPECT_TRUE(other.merge(belief));
  EXPECT_TRUE(other.viewpoint(0));
  EXPECT_EQ(other, belief);
}

TEST(DistributedGreedyMapping, ARobotLeavesOutWhatAHigherPriorityPathWillSee) {
  // A corridor with unknown at both ends; the higher-priority robot heads for the left end.
  BeliefMap belief(9, 1);
  for (int x = 1; x < 8; ++x)
    belief.observe(x, Belief::Free);
  const SensorModel sensor{1};
  const auto first = closestInformativeCell(belief, 3, sensor, {});
  ASSERT_TRUE(first);
  EXPECT_EQ(first->cell, 1);
  std::vector<std::uint8_t> claimed;
  claimSightings(belief, {3, 2, 1}, sensor, claimed);
  EXPECT_EQ(claimed[0], 1);
  const auto second = closestInformativeCell(belief, 3, sensor, claimed);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->cell, 7);  // the other end, farther but new
  // With both ends claimed nothing is left for it.
  claimSightings(belief, {5, 6, 7}, sensor, claimed);
  EXPECT_FALSE(closestInformativeCell(belief, 3, sensor, claimed));
  // A cell another robot ends at is not chosen.
  std::vector<std::uint8_t> avoid(9, 0);
  avoid[1] = 1;
  EXPECT_EQ(closestInformativeCell(belief, 3, SensorModel{2}, {}, avoid)->cell, 2);
  EXPECT_TRUE(explorationLeft(belief, 3, sensor));
}

std::vector<Cell> distinctStarts(const Grid& g, std::size_t n, std::mt19937_64& rng) {
  std::vector<Cell> free;
  for (Cell c = 0; c < g.size(); ++c)
    if (g.passable(c)) free.push_back(c);
  std::shuffle(free.begin(), free.end(), rng);
  free.resize(std::min(n, free.size()));
  return free;
}

TEST(TeamExploration, EveryTeamMapsTheWholeMapCorrectlyWithoutACollision) {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 24; ++trial) {
    const Grid g = trial % 3 == 0   ? test::roomsGrid(3, 3, 5, rng)
                   : trial % 3 == 1 ? test::randomGrid(18, 14, 0.25, rng)
                                    : test::warehouseGrid(3, 3, 4);
    const std::vector<Cell> starts = distinctStarts(g, 1 + trial % 6, rng);
    TeamExplorationSettings s;
    s.sensor.range = 1 + trial % 4;
    s.coordination = trial % 2 ? Coordination::Distributed : Coordination::Uncoordinated;
    const TeamExplorationResult r = exploreAsTeam(g, starts, s);
    ASSERT_TRUE(r.complete) << "trial " << trial;
    EXPECT_EQ(r.coverage.size(), static_cast<std::size_t>(r.exploration_ticks + 1));
    EXPECT_TRUE(std::is_sorted(r.coverage.begin(), r.coverage.end()));
    EXPECT_GE(r.cells_known, g.passableCount());
    Instance instance{g, {}};
    for (std::size_t i = 0; i < starts.size(); ++i)
      instance.agents.push_back({static_cast<RobotId>(i), starts[i], r.executed[i].back()});
    const ValidationReport v = validateSolution(instance, r.executed);
    EXPECT_TRUE(v.valid()) << "trial " << trial << ": "
                           << (v.errors.empty() ? "conflict" : v.errors.front());
    int moves = 0;
    for (std::size_t i = 0; i < starts.size(); ++i)
      moves += r.distance[i];
    EXPECT_GT(moves, 0);
  }
}

TEST(TeamExploration, AStartCutOffFromTheRestMapsItsOwnPartOnly) {
  const Grid g = gridOf({"..@....", "..@....", "..@...."});
  TeamExplorationSettings s;
  s.sensor.range = 2;
  const TeamExplorationResult r = exploreAsTeam(g, {0}, s);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(reachableCells(g, {0}), (std::vector<Cell>{0, 1, 7, 8, 14, 15}));
  EXPECT_EQ(reachableCells(g, {0, 6}).size(), 18u);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

TEST(FogOfWar, EachCellClearsWhenTheFleetFirstKnewItAndTheUnknownStayFogged) {
  const Instance instance{gridOf({"..."}), {{1, 0, 0}}};
  SvgOptions o;
  o.revealed_at = {0, -1, 3};
  const std::string animated = renderSvg(instance, {{0, 1, 2}}, o);
  EXPECT_EQ(count(animated, "opacity=\"0.8\""), 3u);            // every cell starts fogged
  EXPECT_EQ(count(animated, "attributeName=\"opacity\""), 2u);  // two of them clear
  o.animate = false;
  const std::string still = renderSvg(instance, {{0, 1, 2}}, o);
  EXPECT_EQ(count(still, "opacity=\"0.8\""), 1u);  // the end: only the never-known cell
  o.revealed_at.clear();
  EXPECT_EQ(count(renderSvg(instance, {{0, 1, 2}}, o), "opacity=\"0.8\""), 0u);
  EXPECT_EQ(revealedAt({nlohmann::json{{"explore", {{"known_since", {4, -1, 3}}}}},
                        nlohmann::json{{"explore", {{"known_since", {2, -1, 5}}}}},
                        nlohmann::json(nullptr)},
                       3, 1),
            (std::vector<int>{2, -1, 3}));
}

TEST(ExplorationVerdict, SurvivorsMustKnowTrulyWhatTheyReachPastTheDead) {
  // A corridor; a dead robot may be at cell 3, so the survivor at 1 reaches 0 to 2 only.
  const Grid truth = gridOf({".....", "@@@@."});
  BeliefMap belief(5, 2);
  for (const Cell c : {0, 1, 2})
    belief.observe(c, Belief::Free);
  ExplorationEvidence e;
  e.beliefs.emplace(7, belief);
  e.survivor_cells = {1};
  e.believed_dead = {3};
  e.known_since = {0, 0, 2, -1, -1, -1, -1, -1, -1, -1};
  e.final_tick = 4;
  ExplorationVerdict v = judgeExploration(truth, e);
  EXPECT_EQ(v.reachable, (std::vector<Cell>{0, 1, 2}));
  EXPECT_TRUE(v.ok);
  EXPECT_EQ(v.explored_tick, 2);
  EXPECT_EQ(v.coverage, (std::vector<int>{2, 2, 3, 3, 3}));
  // Without the dead the rest is theirs too; and a wrong cell fails a belief.
  e.believed_dead.clear();
  EXPECT_FALSE(judgeExploration(truth, e).ok);
  e.believed_dead = {3};
  e.beliefs.at(7).observe(5, Belief::Free);  // a wall believed free
  v = judgeExploration(truth, e);
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.survivors.front().check.wrongly_free, 1);
  // Redundancy and traffic from the robots' summaries: cells 1 and 2 were seen by both.
  EXPECT_EQ(markRows({1, 1, 1, 0, 0, 0, 0, 0, 0, 0}, 5),
            (std::vector<std::string>{"11100", "00000"}));
  addSummary(e,
             {{"explore",
               {{"sensed", markRows({1, 1, 1, 0, 0, 0, 0, 0, 0, 0}, 5)},
                {"repeated_visits", 2},
                {"observations_sent", 3},
                {"observation_bytes", 60}}}},
             5, 2);
  addSummary(e, {{"explore", {{"sensed", {"01100", "00000"}}, {"repeated_visits", 1}}}}, 5, 2);
  addSummary(e, {{"explore", {{"sensed", {"0110"}}}}}, 5, 2);  // the wrong size: left out
  addSummary(e, nlohmann::json(nullptr), 5, 2);                // killed before its summary
  v = judgeExploration(truth, e);
  EXPECT_EQ(v.cells_seen_by_several, 2);
  EXPECT_EQ(v.repeated_visits, 3);
  EXPECT_EQ(v.observations, 3);
  EXPECT_EQ(v.observation_bytes, 60);
  // Distances: moves between cells, not waits; a robot off the map (kNoCell) has none then.
  addDistances(e, {7, 9}, {Path{1, 1, 2, 1, 0}, Path{kNoCell, kNoCell, 4, 4}});
  v = judgeExploration(truth, e);
  EXPECT_EQ(v.distance, (std::map<RobotId, int>{{7, 3}, {9, 0}}));
  EXPECT_EQ(v.toJson()["distance"]["7"], 3);
}

TEST(ExplorationVerdict, BeliefRowsRoundTripAndBadRowsAreInputErrors) {
  BeliefMap b(3, 2);
  b.observe(0, Belief::Free);
  b.observe(4, Belief::Blocked);
  const auto rows = beliefRows(b);
  EXPECT_EQ(rows, (std::vector<std::string>{".??", "?@?"}));
  EXPECT_EQ(beliefFromRows(rows, 3, 2).at(4), Belief::Blocked);
  EXPECT_EQ(beliefFromRows(rows, 3, 2).knownCount(), 2);
  EXPECT_THROW(beliefFromRows({".??"}, 3, 2), InputError);
  EXPECT_THROW(beliefFromRows({".?", "?@?"}, 3, 2), InputError);
  EXPECT_THROW(beliefFromRows({".x?", "?@?"}, 3, 2), InputError);
}

}  // namespace
}  // namespace mrp::explore
