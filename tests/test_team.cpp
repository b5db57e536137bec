// Teams without communication (docs/teams.md): the local move rule, checked exhaustively on small
// maps against what it must never allow (two robots in one cell, a swap), and for its liveness.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <functional>
#include <map>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "mrp/explore/line_of_sight.hpp"
#include "mrp/team/formation.hpp"
#include "mrp/team/leader_election.hpp"
#include "mrp/team/leader_route.hpp"
#include "mrp/team/local_rule.hpp"
#include "mrp/team/member.hpp"
#include "mrp/team/succession.hpp"
#include "mrp/team/world_view.hpp"
#include "mrp/validator.hpp"

namespace mrp::team {
namespace {

Grid gridOf(const std::vector<std::string>& rows) {
  std::vector<std::uint8_t> cells;
  for (const std::string& row : rows)
    for (const char c : row)
      cells.push_back(c == '.' ? 1 : 0);
  return Grid(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()), std::move(cells));
}

/// The cells a sensor of range 2, the smallest a team may have, sees from `from`.
std::set<Cell> viewFrom(const Grid& g, Cell from) {
  std::set<Cell> view;
  explore::forEachVisible(
      g.width(), g.height(), g.pointOf(from), explore::SensorModel{2},
      [&](Point p) { return !g.passable(p); }, [&](Cell c) { view.insert(c); });
  return view;
}

/// One robot of a test fleet: where it is, the cells a sensor reports it may be in (its own
/// cell, or more when its report is late), whether it is alive, and whether it is a team robot
/// (false: a planning robot, which moves as it wants into any cell no team robot stands in).
struct TestRobot {
  Cell cell = kNoCell;
  std::vector<Cell> reported;
  bool alive = true;
  bool follows_rule = true;
};

/// What robot `self` perceives: every other robot with a reported cell in its view, those cells.
Perception perceive(const std::vector<TestRobot>& fleet, std::size_t self,
                    const std::set<Cell>& view, int tick) {
  Perception p;
  p.tick = tick;
  for (std::size_t i = 0; i < fleet.size(); ++i) {
    if (i == self) continue;
    SeenRobot r{static_cast<RobotId>(i + 1), {}, fleet[i].alive, fleet[i].follows_rule};
    for (const Cell c : fleet[i].reported)
      if (view.count(c)) r.cells.push_back(c);
    if (!r.cells.empty()) p.robots.push_back(std::move(r));
  }
  return p;
}

/// Every robot decides its move of `tick` from the sensor's view of tick - 1 and wants `wanted`
/// (a dead robot stays); the cells they end in.
std::vector<Cell> stepAll(const Grid& g, const std::vector<TestRobot>& fleet,
                          const std::vector<Cell>& wanted, int tick) {
  std::vector<Cell> next;
  for (std::size_t i = 0; i < fleet.size(); ++i) {
    if (!fleet[i].alive) {
      next.push_back(fleet[i].cell);
      continue;
    }
    if (!fleet[i].follows_rule) {
      // A planning robot (mrp/agent/team_robots.hpp): it enters any cell where no team robot
      // may stand (it hears their states); planning robots keep apart by their own protocol,
      // so a test fleet has one.
      const bool taken = std::any_of(fleet.begin(), fleet.end(), [&](const TestRobot& r) {
        return r.follows_rule && std::count(r.reported.begin(), r.reported.end(), wanted[i]);
      });
      next.push_back(taken ? fleet[i].cell : wanted[i]);
      continue;
    }
    const std::set<Cell> view = viewFrom(g, fleet[i].cell);
    const Perception seen = perceive(fleet, i, view, tick - 1);
    next.push_back(localMove(g, static_cast<RobotId>(i + 1), fleet[i].cell, {wanted[i]}, tick, seen,
                             [&](Cell c) { return view.count(c) > 0; }));
  }
  return next;
}

/// The first conflict between the moves from `before` to `after`, or "".
std::string conflict(const std::vector<TestRobot>& before, const std::vector<Cell>& after) {
  for (std::size_t i = 0; i < after.size(); ++i) {
    for (std::size_t j = i + 1; j < after.size(); ++j) {
      if (after[i] == after[j])
        return "robots " + std::to_string(i + 1) + " and " + std::to_string(j + 1) + " in cell " +
               std::to_string(after[i]);
      if (after[i] == before[j].cell && after[j] == before[i].cell)
        return "robots " + std::to_string(i + 1) + " and " + std::to_string(j + 1) + " swap";
    }
  }
  return "";
}

/// Calls `visit` with every choice of one cell per robot: staying or any passable neighbour.
void forEachWish(const Grid& g, const std::vector<TestRobot>& fleet,
                 const std::function<void(const std::vector<Cell>&)>& visit) {
  std::vector<Cell> wanted(fleet.size());
  std::function<void(std::size_t)> choose = [&](std::size_t i) {
    if (i == fleet.size()) return visit(wanted);
    wanted[i] = fleet[i].cell;
    choose(i + 1);
    for (const Cell n : g.neighbours(fleet[i].cell)) {
      wanted[i] = n;
      choose(i + 1);
    }
  };
  choose(0);
}

/// Calls `visit` with every set of `k` distinct free cells of `g`, in increasing order.
void forEachPlacement(const Grid& g, std::size_t k,
                      const std::function<void(const std::vector<Cell>&)>& visit) {
  std::vector<Cell> cells;
  std::function<void(Cell)> place = [&](Cell from) {
    if (cells.size() == k) return visit(cells);
    for (Cell c = from; c < g.size(); ++c) {
      if (!g.passable(c)) continue;
      cells.push_back(c);
      place(c + 1);
      cells.pop_back();
    }
  };
  place(0);
}

const std::vector<std::vector<std::string>> kMaps = {
    {"....", "....", "...."},  // open
    {"....", ".#..", "...."},  // a pillar
    {"..#.", "....", ".#.."},  // two
};

TEST(LocalRule, NoTwoRobotsEverShareACellOrSwapWhereverTheyAreAndWhateverTheyWant) {
  // Every placement of 2, 3 and 4 robots on three 4 x 3 maps, every wish of every robot, every
  // phase of the priority order: some 3 million moves of robots that see each other exactly.
  std::size_t moves = 0;
  for (const auto& rows : kMaps) {
    const Grid g = gridOf(rows);
    for (std::size_t k = 2; k <= 4; ++k) {
      forEachPlacement(g, k, [&](const std::vector<Cell>& cells) {
        std::vector<TestRobot> fleet;
        for (const Cell c : cells)
          fleet.push_back({c, {c}, true});
        for (int tick = 1; tick <= 4; ++tick) {
          forEachWish(g, fleet, [&](const std::vector<Cell>& wanted) {
            const std::vector<Cell> after = stepAll(g, fleet, wanted, tick);
            moves += after.size();
            const std::string why = conflict(fleet, after);
            ASSERT_EQ(why, "") << "map " << rows[0] << "/" << rows[1] << "/" << rows[2] << ", tick "
                               << tick;
          });
        }
      });
    }
  }
  EXPECT_GT(moves, 1000000u);
}

TEST(LocalRule, ARobotWhosePlaceIsUncertainOrThatIsDeadIsKeptClearOf) {
  // Robot 1's report is late: the sensor reports it in its last cell or any cell next to it, and
  // it may be in any of them, deciding on its own exact view. Robot 3 may be dead (stays).
  const Grid g = gridOf(kMaps[1]);
  std::size_t moves = 0;
  forEachPlacement(g, 3, [&](const std::vector<Cell>& cells) {
    for (int dead = 0; dead < 2; ++dead) {
      std::vector<Cell> last{cells[0]};
      for (const Cell n : g.neighbours(cells[0]))
        last.push_back(n);
      for (const Cell truth : last) {
        if (truth == cells[1] || truth == cells[2]) continue;
        std::vector<TestRobot> fleet{
            {truth, last, true}, {cells[1], {cells[1]}, true}, {cells[2], {cells[2]}, dead == 0}};
        for (int tick = 1; tick <= 4; ++tick) {
          forEachWish(g, fleet, [&](const std::vector<Cell>& wanted) {
            const std::vector<Cell> after = stepAll(g, fleet, wanted, tick);
            moves += after.size();
            ASSERT_EQ(conflict(fleet, after), "") << "tick " << tick;
          });
        }
      }
    }
  });
  EXPECT_GT(moves, 100000u);
}

TEST(LocalRule, TeamRobotsAndAPlanningRobotNeverShareACellOrSwap) {
  // Every placement of 2 and 3 robots on the three maps, each robot in turn the planning one
  // (which goes where it wants unless a team robot stands there), every wish of every robot,
  // every phase: the team robots keep out of the cells next to it, so neither side needs to
  // know what the other will do.
  std::size_t moves = 0;
  for (const auto& rows : kMaps) {
    const Grid g = gridOf(rows);
    for (std::size_t k = 2; k <= 3; ++k) {
      forEachPlacement(g, k, [&](const std::vector<Cell>& cells) {
        for (std::size_t planner = 0; planner < k; ++planner) {
          std::vector<TestRobot> fleet;
          for (const Cell c : cells)
            fleet.push_back({c, {c}, true, fleet.size() != planner});
          for (int tick = 1; tick <= 4; ++tick) {
            forEachWish(g, fleet, [&](const std::vector<Cell>& wanted) {
              const std::vector<Cell> after = stepAll(g, fleet, wanted, tick);
              moves += after.size();
              ASSERT_EQ(conflict(fleet, after), "")
                  << "map " << rows[0] << "/" << rows[1] << "/" << rows[2] << ", planner "
                  << planner + 1 << ", tick " << tick;
            });
          }
        }
      });
    }
  }
  EXPECT_GT(moves, 100000u);
}

TEST(TeamMemberTest, ItGivesWayToAPlanningRobotStandingBesideItForThreeTicks) {
  // A leader alone at its goal (2, 1); a planning robot stands west of it from tick 0 on. From
  // the fourth view on the leader steps aside, out of the planning robot's line, and does not
  // come back next to it.
  const Grid g = gridOf({".....", ".....", "....."});
  const Cell goal = g.cellOf({2, 1});
  MemberSetup m;
  m.self = 1;
  m.line = {1};
  m.line_goals = {goal};
  m.line_offsets = {Offset(0, 0)};
  m.route = {goal};
  m.goal = goal;
  m.sensor_range = 2;
  m.pace_patience = 0;
  TeamMember leader(g, m, goal);
  const auto planner = [&](int tick, Cell at) {
    return Perception{tick, {{9, {at}, true, false}}};
  };
  const Cell beside = g.cellOf({1, 1});
  for (int tick = 1; tick <= 3; ++tick)
    EXPECT_EQ(leader.step(tick, planner(tick - 1, beside)), goal) << tick;
  const Cell aside = leader.step(4, planner(3, beside));
  EXPECT_TRUE(aside == g.cellOf({2, 0}) || aside == g.cellOf({2, 2}));
  EXPECT_EQ(leader.gaveWay(), 1);
  // The planning robot moves into the goal, next to the leader again: three ticks later the
  // leader gives way again, to a cell not next to it.
  for (int tick = 5; tick <= 7; ++tick)
    EXPECT_EQ(leader.step(tick, planner(tick - 1, goal)), aside) << tick;
  const Cell further = leader.step(8, planner(7, goal));
  EXPECT_NE(further, aside);
  EXPECT_FALSE(g.adjacent(further, goal));
  EXPECT_EQ(leader.gaveWay(), 2);
  // A team robot standing beside it is no reason to give way.
  TeamMember other(g, m, goal);
  for (int tick = 1; tick <= 8; ++tick)
    EXPECT_EQ(other.step(tick, Perception{tick - 1, {{9, {beside}, true, true}}}), goal);
}

TEST(LocalRule, AFreeCellIsEnteredWithinFourTicksWhateverStandsAroundIt) {
  // A robot on one side of cell c wants c; live robots stand on the three other sides and stay.
  // Each tick turns the order, so it enters c at the latest when its side comes first, from
  // whichever side and at whatever phase it starts.
  const Grid g = gridOf({"...", "...", "..."});
  const Cell c = g.cellOf({1, 1});
  const std::vector<Cell> sides{g.cellOf({0, 1}), g.cellOf({2, 1}), g.cellOf({1, 0}),
                                g.cellOf({1, 2})};
  for (std::size_t mover = 0; mover < sides.size(); ++mover) {
    for (int start = 1; start <= 4; ++start) {
      std::vector<TestRobot> fleet;
      std::vector<Cell> wanted;
      for (std::size_t i = 0; i < sides.size(); ++i) {
        fleet.push_back({sides[i], {sides[i]}, true});
        wanted.push_back(i == mover ? c : sides[i]);
      }
      std::swap(fleet[0], fleet[mover]);
      std::swap(wanted[0], wanted[mover]);
      int entered_at = -1;
      for (int tick = start; tick < start + 4 && entered_at < 0; ++tick)
        if (stepAll(g, fleet, wanted, tick)[0] == c) entered_at = tick;
      ASSERT_GE(entered_at, start) << "side " << mover << ", from tick " << start;
      EXPECT_EQ(priorityRank(directionOf(g, sides[mover], c), entered_at), 0);
    }
  }
}

TEST(LocalRule, ALateSensorOrACellOutOfViewMeansStaying) {
  const Grid g = gridOf({"....", "....", "...."});
  const Cell from = g.cellOf({0, 1});
  const Cell to = g.cellOf({1, 1});
  Perception seen;
  seen.tick = 4;
  const auto all = [](Cell) { return true; };
  EXPECT_EQ(localMove(g, 1, from, {to}, 5, seen, all), to);
  EXPECT_EQ(localMove(g, 1, from, {to}, 6, seen, all), from);  // the view of tick 4 is stale
  // The cell beyond the target is hidden: a robot there could enter it too.
  const Cell beyond = g.cellOf({2, 1});
  EXPECT_EQ(refusal(g, 1, from, to, 5, seen, [&](Cell c) { return c != beyond; }),
            Refusal::NotInView);
  EXPECT_EQ(refusal(g, 1, from, g.cellOf({2, 2}), 5, seen, all), Refusal::NotAdjacent);
}

TEST(Formation, ASlotTurnsWithTheLeadersHeading) {
  // One cell behind and one to the left of a leader at (5, 5): the map is x right, y down.
  const Offset behind_left(-1, 1);
  EXPECT_EQ(slotPoint({5, 5}, Direction::East, behind_left), (Point{4, 4}));
  EXPECT_EQ(slotPoint({5, 5}, Direction::North, behind_left), (Point{4, 6}));
  EXPECT_EQ(slotPoint({5, 5}, Direction::West, behind_left), (Point{6, 6}));
  EXPECT_EQ(slotPoint({5, 5}, Direction::South, behind_left), (Point{6, 4}));
  // Each frame is the east one turned by a quarter turn per heading: orthonormal columns, and
  // the same handedness (-1: the map's y points down), so left stays left.
  // Orthonormal, so the inverse is the transpose.
  const Eigen::Matrix2i quarter = frameOf(Direction::North) * frameOf(Direction::East).transpose();
  Eigen::Matrix2i turned = frameOf(Direction::East);
  for (const Direction d : {Direction::East, Direction::North, Direction::West, Direction::South}) {
    const Eigen::Matrix2i m = frameOf(d);
    EXPECT_EQ(m.transpose() * m, Eigen::Matrix2i::Identity());
    EXPECT_EQ(m.determinant(), -1);
    EXPECT_EQ(m, turned);
    turned = quarter * turned;
    EXPECT_EQ(m.col(0), headingVector(d));
  }
}

TEST(Formation, PresetsGiveDistinctSlotsOffTheLeader) {
  for (const auto shape :
       {FormationShape::Line, FormationShape::Column, FormationShape::Wedge, FormationShape::Box}) {
    for (const int spacing : {1, 2}) {
      const auto offsets = presetOffsets(shape, 15, spacing);
      ASSERT_EQ(offsets.size(), 15u);
      std::set<std::pair<int, int>> distinct;
      for (const Offset& o : offsets) {
        EXPECT_FALSE(o.isZero()) << toString(shape);
        EXPECT_LE(o.x(), 0) << toString(shape) << ": slots are beside or behind the leader";
        distinct.insert({o.x(), o.y()});
      }
      EXPECT_EQ(distinct.size(), offsets.size()) << toString(shape);
    }
    EXPECT_EQ(formationShapeOf(toString(shape)), shape);
  }
  EXPECT_THROW(formationShapeOf("diamond"), std::invalid_argument);
  EXPECT_EQ(presetOffsets(FormationShape::Wedge, 2, 1),
            (std::vector<Offset>{Offset(-1, 1), Offset(-1, -1)}));
}

TEST(Formation, InANarrowPassageAMemberFallsInLineOnTheLeadersTrail) {
  // A corridor one cell wide: the wedge slots beside it are walls, so the members take the
  // cells 1 and 2 steps back on the leader's trail; in the open they take their slots again.
  const Grid g = gridOf({"#######.", "........", "#######."});
  const std::deque<Cell> trail{g.cellOf({1, 1}), g.cellOf({2, 1}), g.cellOf({3, 1}),
                               g.cellOf({4, 1})};
  const Cell leader = trail.back();
  EXPECT_EQ(slotTarget(g, leader, Direction::East, Offset(-1, 1), trail, 1, 1), trail[2]);
  EXPECT_EQ(slotTarget(g, leader, Direction::East, Offset(-1, -1), trail, 2, 1), trail[1]);
  EXPECT_EQ(slotTarget(g, leader, Direction::East, Offset(-1, 1), trail, 9, 1), trail.front());
  const Cell out = g.cellOf({7, 1});
  EXPECT_EQ(slotTarget(g, out, Direction::South, Offset(-1, 0), trail, 1, 1), g.cellOf({7, 0}));
  // A slot across a wall (free, but far around) is not the member's.
  const Grid wall = gridOf({"...", "##.", "..."});
  EXPECT_EQ(slotTarget(wall, wall.cellOf({0, 0}), Direction::East, Offset(0, -2),
                       {wall.cellOf({0, 0})}, 1, 1),
            wall.cellOf({0, 0}));
  EXPECT_EQ(slotTarget(g, leader, Direction::East, Offset(-1, 1), {}, 1, 1), kNoCell);
}

Perception sees(int tick, std::vector<SeenRobot> robots) {
  return Perception{tick, std::move(robots)};
}

TEST(LeaderRoute, ALeaderPlansAroundThePlanOfTheLeaderBeforeIt) {
  // Two leaders head-on along row 1 of a 9 x 3 room: the second plans by SIPP against the
  // first one's plan, steps aside, and its turns become its route.
  const Grid g = gridOf({".........", ".........", "........."});
  const LeaderPlan first = planLeaderRoute(g, g.cellOf({0, 1}), {g.cellOf({8, 1})}, {});
  ASSERT_EQ(first.path.size(), 9u);  // straight: no turn, the goal its route
  EXPECT_EQ(first.route, std::vector<Cell>{g.cellOf({8, 1})});
  const LeaderPlan second = planLeaderRoute(g, g.cellOf({8, 1}), {g.cellOf({0, 1})}, {first.path});
  ASSERT_FALSE(second.route.empty());
  EXPECT_EQ(second.route.back(), g.cellOf({0, 1}));
  EXPECT_GT(second.route.size(), 1u);
  EXPECT_TRUE(findConflicts({first.path, second.path}, g.size()).empty());
  // Alone, it would go straight at the first leader.
  const LeaderPlan alone = planLeaderRoute(g, g.cellOf({8, 1}), {g.cellOf({0, 1})}, {});
  EXPECT_EQ(alone.route.size(), 1u);
  EXPECT_FALSE(findConflicts({first.path, alone.path}, g.size()).empty());
  // A waypoint walled off: no plan (the leader then keeps the scenario's route).
  const Grid walled = gridOf({"...#.", "...#.", "...#."});
  EXPECT_TRUE(planLeaderRoute(walled, 0, {walled.cellOf({4, 1})}, {}).route.empty());
}

TEST(LeaderElection, AQuorumOfTheTeamElectsAndAMinorityNever) {
  // The line 1, 2, 3, 4: a quorum is 3 voters, or 2 with robot 1 among them.
  LeaderElection e({1, 2, 3, 4}, 3);
  EXPECT_EQ(e.vote(), (TeamVote{3, 1, 1}));
  EXPECT_EQ(e.elected(), std::nullopt);  // our vote alone
  e.receive({4, 1, 1});
  EXPECT_EQ(e.elected(), std::nullopt);  // half, without robot 1
  e.receive({1, 1, 1});
  EXPECT_EQ(e.elected(), 1u);
  // Robot 1 dies: its vote and every vote for it stop counting; we vote for robot 2.
  e.believeDead(1);
  EXPECT_EQ(e.vote().candidate, 2u);
  EXPECT_EQ(e.elected(), std::nullopt);  // robot 4 still votes 1
  e.receive({2, 1, 2});
  EXPECT_EQ(e.elected(), std::nullopt);  // 2 of 4, robot 1 not among them
  e.receive({4, 1, 2});
  EXPECT_EQ(e.elected(), 2u);
  // Robot 2 dies too: robots 3 and 4 are a minority of the team and elect nobody.
  e.believeDead(2);
  e.receive({4, 1, 3});
  EXPECT_EQ(e.vote().candidate, 3u);
  EXPECT_EQ(e.elected(), std::nullopt);
}

TEST(LeaderElection, VotesOfAnotherTeamOrForARobotOutsideTheLineDoNotCount) {
  LeaderElection e({1, 2, 3}, 2);
  e.receive({3, 7, 1});  // another team's vote
  e.receive({9, 1, 1});  // a voter outside the line
  e.receive({3, 1, 9});  // a candidate outside it
  e.receive({2, 1, 3});  // our own id, from elsewhere
  EXPECT_EQ(e.elected(), std::nullopt);
  e.receive({3, 1, 1});
  EXPECT_EQ(e.elected(), 1u);
  e.believeDead(2);  // never ourselves
  EXPECT_EQ(e.vote(), (TeamVote{2, 1, 1}));
}

TEST(Succession, TheFirstRobotOfTheLineNotSeenDeadOrLostLeads) {
  // Line: leader 1, then members 2, 3, 4. Robot 4 decides whom it follows.
  Succession s({1, 2, 3, 4}, 4, 5);
  EXPECT_EQ(s.leader(0), 1u);  // nothing seen yet: the scenario's leader
  s.observe(sees(0, {{1, {10}, true}, {2, {11}, true}, {3, {12}, true}}));
  EXPECT_EQ(s.leader(3), 1u);
  s.observe(sees(4, {{1, {10}, false}, {2, {11}, true}}));
  EXPECT_EQ(s.leader(4), 2u);  // 1 seen dead: the next in line
  EXPECT_TRUE(s.seenDead(1));
  s.observe(sees(8, {{1, {10}, true}}));  // a dead robot stays dead
  EXPECT_EQ(s.leader(8), 2u);
  // Robot 2 out of view for more than 5 ticks is lost: robot 4 goes on by itself, and does not
  // follow robot 3 (seen later than 2, but further down the line: it may be behind us).
  s.observe(sees(9, {{3, {12}, true}}));
  EXPECT_EQ(s.leader(9), 2u);
  EXPECT_EQ(s.leader(10), 4u);
  s.observe(sees(11, {{2, {11}, true}}));
  EXPECT_EQ(s.leader(11), 2u);  // in view again: it leads robot 4
  s.observe(sees(12, {{2, {11}, false}, {3, {12}, true}}));
  EXPECT_EQ(s.leader(12), 3u);  // 2 seen dead: the next in line
  EXPECT_THROW(Succession({1, 2}, 3, 5), std::invalid_argument);
  Succession first({1, 2, 3, 4}, 1, 5);
  EXPECT_EQ(first.leader(100), 1u);  // the leader leads whatever it sees
}

TEST(WorldView, EveryRobotIsWhereTheViewSaysItMayBe) {
  // Robots wander at random (the view does not care whether they collide); each report of a
  // robot's cell reaches the world model 0 to 3 ticks late, or never (20 %). At every tick the
  // view of the tick before must cover every robot's true cell, every robot whose true cell is
  // in an observer's view must be in its perception with that cell, and a dead robot stays.
  const Grid g = gridOf({"........", ".##..#..", "........", "..#.....", "........"});
  std::mt19937_64 rng(7);
  std::vector<Cell> free;
  for (Cell c = 0; c < g.size(); ++c)
    if (g.passable(c)) free.push_back(c);
  std::shuffle(free.begin(), free.end(), rng);
  std::map<RobotId, Cell> starts;
  std::vector<std::vector<Cell>> truth(5);
  for (RobotId id = 1; id <= 5; ++id) {
    starts[id] = free[id];
    truth[id - 1].push_back(free[id]);
  }
  WorldView view(g, starts);
  std::multimap<int, std::tuple<RobotId, int, Cell>> in_flight;  // arrival tick -> report
  std::size_t checked = 0;
  for (int t = 1; t <= 400; ++t) {
    for (RobotId id = 1; id <= 5; ++id) {
      std::vector<Cell>& path = truth[id - 1];
      Cell c = path.back();
      if (id == 5 && t > 200) {
        if (t == 201) view.died(5, c);  // killed: it stays where it was last
      } else {
        const auto near = g.neighbours(c);
        const std::size_t pick = rng() % (near.size() + 1);
        if (pick < near.size()) c = near[pick];
      }
      path.push_back(c);
      if (rng() % 5 != 0) in_flight.emplace(t + static_cast<int>(rng() % 4), std::tuple{id, t, c});
    }
    for (auto it = in_flight.begin(); it != in_flight.end() && it->first <= t;) {
      const auto [id, tick, cell] = it->second;
      view.report(id, tick, cell);
      it = in_flight.erase(it);
    }
    for (RobotId id = 1; id <= 5; ++id) {
      const std::vector<Cell> cells = view.cellsAt(id, t - 1);
      ASSERT_NE(std::find(cells.begin(), cells.end(), truth[id - 1][t - 1]), cells.end())
          << "robot " << id << " tick " << t - 1;
      const auto seen = view.perceptionOf(id, t - 1, 3);
      if (!seen) continue;
      const std::vector<Cell> sight = visibleCells(g, truth[id - 1][t - 1], 3);
      for (RobotId other = 1; other <= 5; ++other) {
        const Cell at = truth[other - 1][t - 1];
        if (other == id || !std::binary_search(sight.begin(), sight.end(), at)) continue;
        const auto r = std::find_if(seen->robots.begin(), seen->robots.end(),
                                    [&](const SeenRobot& s) { return s.id == other; });
        ASSERT_NE(r, seen->robots.end()) << "robot " << other << " unseen by " << id;
        EXPECT_NE(std::find(r->cells.begin(), r->cells.end(), at), r->cells.end());
        // Killed when tick 201 starts, it is dead in the view of tick 200 sent then: it will not
        // move again, which is what the rule needs to know.
        EXPECT_EQ(r->alive, other != 5 || t <= 200);
        ++checked;
      }
    }
  }
  EXPECT_EQ(view.cellsAt(5, 390), (std::vector<Cell>{truth[4].back()}));
  EXPECT_GT(checked, 300u);
}

TEST(WorldView, AMissingReportWidensWhereARobotMayBeAndALaterOneNarrowsIt) {
  const Grid g = gridOf({".....", ".....", "....."});
  WorldView view(g, {{1, g.cellOf({2, 1})}});
  EXPECT_EQ(view.cellsAt(1, 0), (std::vector<Cell>{g.cellOf({2, 1})}));
  EXPECT_EQ(view.cellsAt(1, 1).size(), 5u);  // it may have moved one cell
  view.report(1, 2, g.cellOf({4, 1}));
  // Two cells east in two ticks: at tick 1 it was in the middle.
  EXPECT_EQ(view.cellsAt(1, 1), (std::vector<Cell>{g.cellOf({3, 1})}));
  EXPECT_TRUE(view.perceptionOf(1, 1, 2).has_value());
  EXPECT_FALSE(view.perceptionOf(1, 3, 2).has_value());  // its own cell at tick 3 is not known
  view.report(9, 3, 0);                                  // not a robot of the world: ignored
  EXPECT_TRUE(view.cellsAt(9, 3).empty());
}

}  // namespace
}  // namespace mrp::team
