// Teams in one process (mrp/team/team_sim.hpp): whole runs of robots that see but do not talk,
// checked by the validator. A corridor squeezes a formation into a column, a killed leader is
// succeeded, two teams cross, and random teams on random maps never collide.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <string>
#include <variant>

#include "mrp/input_error.hpp"
#include "mrp/scenario.hpp"
#include "mrp/team/perception_server.hpp"
#include "mrp/team/team_node.hpp"
#include "mrp/team/team_picture.hpp"
#include "mrp/team/team_sim.hpp"
#include "mrp/team/world_view.hpp"
#include "mrp/validator.hpp"

namespace mrp::team {
namespace {

std::string rowsYaml(const std::vector<std::string>& rows) {
  std::string out = "map:\n  rows:\n";
  for (const std::string& r : rows)
    out += "    - \"" + r + "\"\n";
  return out;
}

/// No collision, no illegal move (the validator), and every live robot where it ends.
void expectSafeAndArrived(const TeamSimResult& r) {
  EXPECT_EQ(r.collisions, 0u);
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_TRUE(r.all_arrived);
}

// Two rooms joined by a corridor one cell wide (x 8 to 15 on row 3).
const std::vector<std::string> kCorridor = {"........########........", "........########........",
                                            "........########........", "........................",
                                            "........########........", "........########........",
                                            "........########........"};

TEST(TeamSim, ACorridorSqueezesTheFormationIntoAColumnAndItReformsAfter) {
  const Scenario s = parseScenario(rowsYaml(kCorridor) +
                                       "robots:\n"
                                       "  - {id: 1, start: [4, 3], goal: [20, 3]}\n"
                                       "  - {id: 2, start: [4, 2]}\n"
                                       "  - {id: 3, start: [4, 4]}\n"
                                       "  - {id: 4, start: [3, 3]}\n"
                                       "teams:\n  - {leader: 1, members: [2, 3, 4], formation: "
                                       "box}\n",
                                   "corridor.yaml");
  const TeamSimResult r = simulateTeams(s, {});
  expectSafeAndArrived(r);
  EXPECT_GT(r.teams[0].arrival_tick, 0);
  // At some tick every robot was in the corridor's row, one behind the other.
  bool column = false;
  for (std::size_t t = 0; t < r.paths[0].size() && !column; ++t) {
    std::set<int> xs;
    for (const Path& p : r.paths) {
      const Point at = s.grid.pointOf(p[std::min(t, p.size() - 1)]);
      if (at.y == 3 && at.x >= 8 && at.x <= 15) xs.insert(at.x);
    }
    column = xs.size() == r.paths.size();
  }
  EXPECT_TRUE(column);
  // And they end in the box again: beside the leader and behind it.
  for (std::size_t i = 0; i < r.paths.size(); ++i)
    EXPECT_EQ(r.paths[i].back(), s.grid.cellOf(s.robots[i].goal)) << "robot " << s.robots[i].id;
}

const std::string kOpenTeam = rowsYaml(std::vector<std::string>(9, std::string(24, '.'))) +
                              "robots:\n"
                              "  - {id: 1, start: [4, 4], goal: [20, 4]}\n"
                              "  - {id: 2, start: [3, 3]}\n"
                              "  - {id: 3, start: [3, 5]}\n"
                              "  - {id: 4, start: [2, 2]}\n"
                              "teams:\n  - {leader: 1, members: [2, 3, 4]}\n";

TEST(TeamSim, ALeaderKilledHalfwayIsSucceededAndTheTeamArrives) {
  const Scenario s = parseScenario(kOpenTeam, "open.yaml");
  TeamSimOptions o;
  o.kills[1] = 8;
  const TeamSimResult r = simulateTeams(s, o);
  expectSafeAndArrived(r);
  EXPECT_EQ(r.teams[0].alive, 3u);
  EXPECT_EQ(r.teams[0].arrived, 3u);
  EXPECT_EQ(r.teams[0].final_leader, 2u);  // the first member: next in the line
  EXPECT_GT(r.teams[0].arrival_tick, 0);
  // The dead leader stays where it died.
  EXPECT_EQ(r.paths[0].back(), r.paths[0][7]);
}

TEST(TeamSim, TwoTeamsCrossInOppositeDirectionsWithoutACollision) {
  const Scenario s = parseScenario(
      rowsYaml(std::vector<std::string>(11, std::string(28, '.'))) +
          "robots:\n"
          "  - {id: 1, start: [4, 4], goal: [23, 4]}\n"
          "  - {id: 2, start: [3, 3]}\n  - {id: 3, start: [3, 5]}\n"
          "  - {id: 4, start: [23, 6], goal: [4, 6]}\n"
          "  - {id: 5, start: [24, 7]}\n  - {id: 6, start: [24, 5]}\n"
          "teams:\n  - {leader: 1, members: [2, 3]}\n  - {leader: 4, members: [5, 6]}\n",
      "cross.yaml");
  const TeamSimResult r = simulateTeams(s, {});
  expectSafeAndArrived(r);
  ASSERT_EQ(r.teams.size(), 2u);
  EXPECT_GT(r.teams[0].arrival_tick, 0);
  EXPECT_GT(r.teams[1].arrival_tick, 0);
}

/// A random team scenario on a random map, or "" when the draw is not a valid scenario.
std::string randomTeams(std::mt19937_64& rng) {
  const int w = 14;
  const int h = 9;
  std::vector<std::string> rows(h, std::string(w, '.'));
  std::bernoulli_distribution wall(0.15);
  for (auto& row : rows)
    for (char& c : row)
      if (wall(rng)) c = '#';
  std::vector<Point> free;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (rows[y][x] == '.') free.push_back({x, y});
  std::shuffle(free.begin(), free.end(), rng);
  std::string robots = "robots:\n";
  std::string teams = "teams:\n";
  std::size_t next = 0;
  RobotId id = 1;
  const int team_count = 1 + static_cast<int>(rng() % 3);
  for (int t = 0; t < team_count; ++t) {
    const int size = 1 + static_cast<int>(rng() % 5);
    const Point goal = free[free.size() - 1 - static_cast<std::size_t>(t)];
    const RobotId leader = id;
    std::string members;
    for (int k = 0; k < size; ++k, ++id) {
      const Point p = free[next++];
      robots += "  - {id: " + std::to_string(id) + ", start: [" + std::to_string(p.x) + ", " +
                std::to_string(p.y) + "]";
      if (k == 0)
        robots += ", goal: [" + std::to_string(goal.x) + ", " + std::to_string(goal.y) + "]";
      robots += "}\n";
      if (k > 0) members += (members.empty() ? "" : ", ") + std::to_string(id);
    }
    const char* shapes[] = {"wedge", "line", "column", "box"};
    teams += "  - {leader: " + std::to_string(leader) + ", members: [" + members +
             "], formation: " + shapes[rng() % 4] +
             ", sensor_range: " + std::to_string(2 + rng() % 3) +
             (rng() % 2 ? ", follow: neighbours" : "") + "}\n";
  }
  return rowsYaml(rows) + robots + teams;
}

TEST(TeamSim, TheSlotsDrawnAreTheSlotsTheErrorIsMeasuredAgainst) {
  // mrp::team::slotTracks (the SVG's dashed dots) and the slot error of the figures come from
  // the same slots: the mean distance from the tracks is the figures' mean.
  const Scenario s = parseScenario(kOpenTeam, "open.yaml");
  const TeamSimResult r = simulateTeams(s, {});
  const auto tracks = slotTracks(s, r.traces);
  ASSERT_EQ(tracks.size(), r.paths.size());
  // The members start in their wedge slots around the leader, which faces east at first.
  for (std::size_t i = 1; i < tracks.size(); ++i) {
    ASSERT_TRUE(tracks[i][0].has_value()) << "robot " << r.robots[i];
    EXPECT_EQ(*tracks[i][0], s.grid.pointOf(r.paths[i][0])) << "robot " << r.robots[i];
  }
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    EXPECT_EQ(i == 0, std::none_of(tracks[i].begin(), tracks[i].end(),
                                   [](const auto& p) { return p.has_value(); }))
        << "robot " << r.robots[i];  // the leader has no slot, every member has one
    for (int t = 1; t <= r.teams[0].arrival_tick; ++t) {
      const auto& slot = tracks[i][static_cast<std::size_t>(t)];
      if (!slot) continue;
      const Point at = s.grid.pointOf(r.paths[i][static_cast<std::size_t>(t)]);
      sum += std::hypot(at.x - slot->x, at.y - slot->y);
      ++n;
    }
  }
  ASSERT_GT(n, 0);
  EXPECT_NEAR(sum / n, r.teams[0].slot_error_mean, 1e-9);
  SvgOptions options;
  styleTeams(s, r.robots, options, r.traces);
  Instance instance{s.grid, {}};
  for (std::size_t i = 0; i < r.robots.size(); ++i)
    instance.agents.push_back({r.robots[i], r.paths[i].front(), r.paths[i].back()});
  const std::string svg = renderSvg(instance, r.paths, options);
  std::size_t dots = 0;
  for (auto at = svg.find("stroke-dasharray"); at != std::string::npos;
       at = svg.find("stroke-dasharray", at + 1))
    ++dots;
  EXPECT_EQ(dots, 3u);  // one per member
}

TEST(TeamSim, RandomTeamsOnRandomMapsNeverCollideWhateverDiesOrIsLost) {
  // Whole runs: 1 to 3 teams of 1 to 5 robots, random formations, sensor ranges 2 to 4, either
  // behaviour, a random robot killed, 20 % of perceptions lost. Liveness is not asserted (a
  // random map can box a team in); safety is, through the validator.
  std::mt19937_64 rng(2026);
  int runs = 0;
  int arrived = 0;
  for (int seed = 0; seed < 300; ++seed) {
    const std::string text = randomTeams(rng);
    Scenario s;
    try {
      s = parseScenario(text, "random.yaml");
    } catch (const InputError&) {
      continue;  // goals cut off from starts, or two robots ending in one cell
    }
    TeamSimOptions o;
    o.seed = static_cast<std::uint64_t>(seed);
    o.perception_loss = 0.2;
    o.max_ticks = 300;
    o.kills[s.robots[rng() % s.robots.size()].id] = 1 + static_cast<int>(rng() % 30);
    const TeamSimResult r = simulateTeams(s, o);
    ++runs;
    arrived += r.all_arrived ? 1 : 0;
    ASSERT_EQ(r.collisions, 0u) << text;
    ASSERT_TRUE(r.errors.empty()) << r.errors.front() << "\n" << text;
  }
  EXPECT_GT(runs, 150);
  EXPECT_GT(arrived, runs / 2);
}

/// How the bus between the nodes and the world model misbehaves.
struct Bus {
  double loss = 0.0;             // of each state report and each view
  int max_delay = 0;             // in tenths of a tick
  std::map<RobotId, int> kills;  // robot -> the tick at whose start its process dies
};

/// Team robots as the processes run them, on a virtual clock in tenths of a tick: each a
/// TeamNode, and the world model (PerceptionServer) that hears only their state reports and
/// the deaths, and sends each its views; `bus` loses and delays both.
struct NodeRun {
  std::vector<Path> paths;
  std::vector<bool> done;
  int late = 0;  // ticks a node decided after waiting for its view
  std::size_t rejected = 0;
  int at_deadline = 0;  // views the server sent without every report
};
NodeRun runNodes(const Scenario& s, int ticks, const Bus& bus, std::uint64_t seed = 1) {
  const Time epoch = Time(std::chrono::seconds(1767225600));
  const TickClock clock(epoch, std::chrono::milliseconds(s.step_ms));
  const auto at = [&](int tenth) { return clock.within(tenth / 10, (tenth % 10) / 10.0); };
  std::vector<std::unique_ptr<TeamNode>> nodes;
  for (const RobotSpec& r : s.robots)
    nodes.push_back(std::make_unique<TeamNode>(s, r.id));
  PerceptionServer server(s);
  std::mt19937_64 rng(seed);
  std::multimap<int, std::variant<agent::StateMsg, PerceptionSample>> in_flight;
  const auto send = [&](int now, auto message) {
    if (std::bernoulli_distribution(bus.loss)(rng)) return;
    const int delay = bus.max_delay > 0 ? static_cast<int>(rng() % (bus.max_delay + 1)) : 0;
    in_flight.emplace(now + delay, std::move(message));
  };
  NodeRun out;
  out.paths.resize(nodes.size());
  std::vector<bool> alive(nodes.size(), true);
  std::vector<int> decided(nodes.size(), -1);
  for (auto& n : nodes)
    n->go(epoch);
  server.go(epoch);
  for (int now = 0; now <= 10 * ticks; ++now) {
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const auto k = bus.kills.find(s.robots[i].id);
      if (alive[i] && k != bus.kills.end() && now == 10 * k->second) {
        alive[i] = false;  // the world knows where the body is: its last logged cell
        server.died(s.robots[i].id, out.paths[i].back());
      }
    }
    for (auto m = in_flight.begin(); m != in_flight.end() && m->first <= now;
         m = in_flight.erase(m)) {
      if (const auto* st = std::get_if<agent::StateMsg>(&m->second))
        server.report(st->robot, st->tick, st->cell);
      if (const auto* p = std::get_if<PerceptionSample>(&m->second)) {
        const auto i = static_cast<std::size_t>(s.indexOf(p->observer));
        if (alive[i]) nodes[i]->receive(*p);
      }
    }
    for (PerceptionSample& p : server.due(at(now)))
      send(now, std::move(p));
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (!alive[i]) continue;
      nodes[i]->step(at(now));
      for (agent::Output& o : nodes[i]->takeOutput()) {
        if (const auto* t = std::get_if<agent::ExecutedTick>(&o)) {
          Path& path = out.paths[i];
          if (!path.empty()) path.resize(static_cast<std::size_t>(t->tick), path.back());
          path.push_back(t->cell);
          out.late += now % 10 != 0;
        }
        if (const auto* m = std::get_if<agent::Message>(&o))
          if (const auto* st = std::get_if<agent::StateMsg>(m)) send(now, *st);
      }
    }
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    out.paths[i].resize(static_cast<std::size_t>(ticks) + 1, out.paths[i].back());
    out.done.push_back(nodes[i]->done());
    out.rejected += nodes[i]->summary()["rejected_by_reason"].size();
  }
  out.at_deadline = server.viewsAtDeadline();
  return out;
}

void expectValid(const Scenario& s, const std::vector<Path>& paths) {
  Instance instance{s.grid, {}};
  for (std::size_t i = 0; i < paths.size(); ++i)
    instance.agents.push_back({s.robots[i].id, paths[i].front(), paths[i].back()});
  const ValidationReport v = validateSolution(instance, paths);
  EXPECT_TRUE(v.valid()) << (v.errors.empty() ? "" : v.errors.front());
}

TEST(TeamNode, NodesFedOnlyByTheWorldModelOfTheirReportsMoveAsTheSimulationDoes) {
  // The protocol of the processes, in one test: the nodes hear nothing of each other; the
  // world model knows only what they report. With every message on time, the executed paths
  // are those of the one-process simulation, tick for tick.
  const Scenario s = parseScenario(kOpenTeam, "open.yaml");
  const TeamSimResult sim = simulateTeams(s, {});
  const NodeRun on_time = runNodes(s, sim.ticks, {});
  EXPECT_EQ(on_time.late, 0);
  EXPECT_EQ(on_time.at_deadline, 0);
  for (std::size_t i = 0; i < sim.paths.size(); ++i) {
    const Path& a = sim.paths[i];
    const Path& b = on_time.paths[i];
    ASSERT_GE(b.size(), a.size());
    EXPECT_EQ(Path(b.begin(), b.begin() + static_cast<long>(a.size())), a) << "robot " << i + 1;
    EXPECT_TRUE(on_time.done[i]);
  }
  EXPECT_EQ(on_time.rejected, 0u);
}

TEST(TeamNode, LostAndLateReportsAndViewsAndADeathNeverMakeTwoRobotsMeet) {
  // 15 % of the reports and views lost, the rest up to half a tick late, a member's process
  // killed: views go out at the deadline with widened cells, robots wait, nobody collides and
  // every survivor still gets where it ends.
  const Scenario s = parseScenario(kOpenTeam, "open.yaml");
  const int ticks = 4 * simulateTeams(s, {}).ticks;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Bus bus{0.15, 5, {{s.robots[1 + seed % 3].id, 5 + static_cast<int>(seed)}}};
    const NodeRun r = runNodes(s, ticks, bus, seed);
    EXPECT_GT(r.late, 10);
    EXPECT_GT(r.at_deadline, 10);
    expectValid(s, r.paths);
    for (std::size_t i = 0; i < r.done.size(); ++i)
      if (!bus.kills.count(s.robots[i].id)) {
        EXPECT_TRUE(r.done[i]) << "seed " << seed << " robot " << s.robots[i].id;
      }
  }
}

TEST(PerceptionServer, AViewWaitsForEveryReportOrItsDeadlineAndWidensWhatIsMissing) {
  const Scenario s = parseScenario(kOpenTeam, "open.yaml");
  const TickClock clock(Time(std::chrono::seconds(1767225600)), std::chrono::milliseconds(200));
  PerceptionServer server(s);
  EXPECT_TRUE(server.due(clock.startOf(0)).empty());  // nothing before GO
  server.go(clock.epoch());
  // Tick 0 is where everyone starts: its views go out at once, one per robot.
  EXPECT_EQ(server.due(clock.startOf(0)).size(), 4u);
  const Cell one = s.grid.cellOf({5, 4});
  server.report(1, 1, one);
  server.report(2, 1, s.grid.cellOf({3, 3}));
  server.report(3, 1, s.grid.cellOf({3, 5}));
  EXPECT_TRUE(server.due(clock.within(1, 0.9)).empty());  // robot 4 has not reported
  EXPECT_EQ(*server.nextDeadline(), clock.within(2, 0.2));
  const std::vector<PerceptionSample> views = server.due(clock.within(2, 0.2));
  ASSERT_EQ(views.size(), 3u);  // robot 4 does not know where it is: no view
  EXPECT_EQ(server.viewsAtDeadline(), 1);
  std::size_t widened = 0;
  for (const PerceptionSample& v : views) {
    EXPECT_EQ(v.seen.tick, 1);
    if (v.observer != 2) continue;
    for (const SeenRobot& r : v.seen.robots) {
      if (r.id == 1) {
        EXPECT_EQ(r.cells, std::vector<Cell>{one});
      }
      // Robot 4 reported (2,2) at tick 0 only: at tick 1 it may be in any cell next to it.
      if (r.id == 4) widened = r.cells.size();
    }
  }
  EXPECT_EQ(widened, 5u);
  // A death: the body is in every later view, dead, and the dead robot holds no view up.
  server.died(4, s.grid.cellOf({2, 2}));
  server.report(1, 2, one);
  server.report(2, 2, s.grid.cellOf({3, 3}));
  server.report(3, 2, s.grid.cellOf({3, 5}));
  const std::vector<PerceptionSample> after = server.due(clock.within(2, 0.5));
  ASSERT_EQ(after.size(), 3u);
  EXPECT_EQ(server.viewsOnTime(), 2);
  int dead_seen = 0;
  for (const PerceptionSample& v : after) {
    for (const SeenRobot& r : v.seen.robots) {
      if (r.id == 4) {
        ++dead_seen;
        EXPECT_FALSE(r.alive);
        EXPECT_EQ(r.cells, std::vector<Cell>{s.grid.cellOf({2, 2})});
      }
    }
  }
  EXPECT_EQ(dead_seen, 3);
}

TEST(TeamNode, WithCommunicationALeaderPlansAfterTheLeadersBeforeIt) {
  // Two teams head-on along row 1. Leader 3 waits, before GO, for leader 1's plan (3 s at
  // most), then plans against it; leader 1 plans at once. Without communication nobody plans.
  const Scenario s = parseScenario(rowsYaml({".........", ".........", "........."}) +
                                       "robots:\n"
                                       "  - {id: 1, start: [1, 1], goal: [7, 1]}\n"
                                       "  - {id: 2, start: [0, 1]}\n"
                                       "  - {id: 3, start: [7, 1], goal: [1, 1]}\n"
                                       "  - {id: 4, start: [8, 1]}\n"
                                       "teams:\n  - {leader: 1, members: [2], sensor_range: 2}\n"
                                       "  - {leader: 3, members: [4], sensor_range: 2}\n",
                                   "head-on.yaml");
  const Time t0 = Time(std::chrono::seconds(1767225600));
  const auto planOf = [](TeamNode& n) -> std::optional<agent::ReservationMsg> {
    for (agent::Output& o : n.takeOutput())
      if (const auto* m = std::get_if<agent::Message>(&o))
        if (const auto* r = std::get_if<agent::ReservationMsg>(m)) return *r;
    return std::nullopt;
  };
  TeamNode first(s, 1, true), second(s, 3, true), member(s, 2, true), silent(s, 3, false);
  first.step(t0);
  const auto a = planOf(first);
  ASSERT_TRUE(a.has_value());
  EXPECT_TRUE(a->basis.empty());
  member.step(t0);
  EXPECT_FALSE(planOf(member).has_value());  // members do not plan
  silent.step(t0 + std::chrono::seconds(5));
  EXPECT_FALSE(planOf(silent).has_value());
  second.step(t0);
  second.step(t0 + std::chrono::seconds(1));
  bool says_planning = false;  // to the runner's start gate
  for (agent::Output& o : second.takeOutput()) {
    if (const auto* m = std::get_if<agent::Message>(&o)) {
      EXPECT_FALSE(std::holds_alternative<agent::ReservationMsg>(*m));  // waits for leader 1's
      if (const auto* st = std::get_if<agent::StateMsg>(m))
        says_planning = st->status == PeerStatus::Planning;
    }
  }
  EXPECT_TRUE(says_planning);
  second.receive(*a);
  second.step(t0 + std::chrono::seconds(1));
  const auto b = planOf(second);
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->basis, (std::vector<std::pair<RobotId, std::uint32_t>>{{1, 1}}));
  EXPECT_TRUE(findConflicts({a->cells, b->cells}, s.grid.size()).empty());
  EXPECT_EQ(second.summary()["planned_against"], nlohmann::json::array({1}));
  // Leader 1 never heard: leader 3 plans alone after 3 s.
  TeamNode late(s, 3, true);
  late.step(t0);
  late.step(t0 + std::chrono::milliseconds(2900));
  EXPECT_FALSE(planOf(late).has_value());
  late.step(t0 + std::chrono::seconds(3));
  EXPECT_TRUE(planOf(late).has_value());
}

TEST(TeamNode, APerceptionForAnotherRobotOrABadOneIsNotUsed) {
  const Scenario s = parseScenario(kOpenTeam, "open.yaml");
  const TickClock clock(Time(std::chrono::seconds(1767225600)), std::chrono::milliseconds(200));
  TeamNode node(s, 2);
  node.go(clock.epoch());
  node.receive({3, {0, {}}});                            // robot 3's: not ours, ignored
  node.receive({2, {0, {{9, {0}, true}}}});              // a stranger
  node.receive({2, {0, {{1, {s.grid.size()}, true}}}});  // off the map
  const auto rejected = node.summary()["rejected_by_reason"];
  EXPECT_EQ(rejected.size(), 2u) << rejected.dump();
  // None of them is a view of tick 0 for robot 2: at tick 1 it waits for one until 60 %.
  node.step(clock.startOf(0));
  EXPECT_EQ(node.step(clock.startOf(1)), clock.within(1, 0.6));
}

}  // namespace
}  // namespace mrp::team
