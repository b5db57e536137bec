// Teams in one process (mrp/team/team_sim.hpp): whole runs of robots that see but do not talk,
// checked by the validator. A corridor squeezes a formation into a column, a killed leader is
// succeeded, two teams cross, and random teams on random maps never collide.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>

#include "mrp/input_error.hpp"
#include "mrp/scenario.hpp"
#include "mrp/team/team_node.hpp"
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

/// Team robots as the processes will run them, on a virtual clock: each a TeamNode, and a world
/// view that hears only their state reports, sends each its perception at every tick's start,
/// and is late with one robot's view at one tick in `late_every`.
struct NodeRun {
  std::vector<Path> paths;
  std::vector<bool> done;
  int late = 0;
  std::size_t rejected = 0;
};
NodeRun runNodes(const Scenario& s, int ticks, int late_every) {
  const Time epoch = Time(std::chrono::seconds(1767225600));
  const TickClock clock(epoch, std::chrono::milliseconds(s.step_ms));
  std::vector<std::unique_ptr<TeamNode>> nodes;
  std::map<RobotId, Cell> starts;
  for (const RobotSpec& r : s.robots) {
    nodes.push_back(std::make_unique<TeamNode>(s, r.id));
    starts[r.id] = s.grid.cellOf(r.start);
  }
  WorldView world(s.grid, starts);
  NodeRun out;
  out.paths.resize(nodes.size());
  const auto drain = [&](std::size_t i) {
    for (agent::Output& o : nodes[i]->takeOutput()) {
      if (const auto* t = std::get_if<agent::ExecutedTick>(&o)) out.paths[i].push_back(t->cell);
      if (const auto* m = std::get_if<agent::Message>(&o))
        if (const auto* st = std::get_if<agent::StateMsg>(m); st && st->tick >= 0)
          world.report(st->robot, st->tick, st->cell);
    }
  };
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    nodes[i]->step(epoch - std::chrono::seconds(1));  // before GO: a state says it is ready
    nodes[i]->go(epoch);
  }
  for (int t = 0; t <= ticks; ++t) {
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const RobotId id = s.robots[i].id;
      const bool late = late_every > 0 && (t + static_cast<int>(i)) % late_every == 0;
      if (t > 0 && !late) {
        if (auto p = world.perceptionOf(id, t - 1, s.teams.empty() ? 4 : s.teams[0].sensor_range))
          nodes[i]->receive({id, *p});
      }
      // Without its view the node waits until 60 % of the tick, then stays.
      Time wake = nodes[i]->step(clock.startOf(t));
      if (wake < clock.startOf(t + 1)) {
        ++out.late;
        nodes[i]->step(wake);
      }
      drain(i);
    }
  }
  for (const auto& n : nodes) {
    out.done.push_back(n->done());
    out.rejected += n->summary()["rejected_by_reason"].size();
  }
  return out;
}

TEST(TeamNode, NodesFedOnlyByAWorldViewOfTheirReportsMoveAsTheSimulationDoes) {
  // The protocol of the processes, in one test: the nodes hear nothing of each other; the view
  // knows only what they report. With every view on time, the executed paths are those of the
  // one-process simulation, tick for tick; with late views, the robots still never collide.
  const Scenario s = parseScenario(kOpenTeam, "open.yaml");
  const TeamSimResult sim = simulateTeams(s, {});
  const NodeRun on_time = runNodes(s, sim.ticks, 0);
  EXPECT_EQ(on_time.late, 0);
  for (std::size_t i = 0; i < sim.paths.size(); ++i) {
    const Path& a = sim.paths[i];
    const Path& b = on_time.paths[i];
    ASSERT_GE(b.size(), a.size());
    EXPECT_EQ(Path(b.begin(), b.begin() + static_cast<long>(a.size())), a) << "robot " << i + 1;
    EXPECT_TRUE(on_time.done[i]);
  }
  const NodeRun late = runNodes(s, 3 * sim.ticks, 5);
  EXPECT_GT(late.late, 10);
  Instance instance{s.grid, {}};
  for (std::size_t i = 0; i < late.paths.size(); ++i)
    instance.agents.push_back({s.robots[i].id, late.paths[i].front(), late.paths[i].back()});
  const ValidationReport v = validateSolution(instance, late.paths);
  EXPECT_TRUE(v.valid()) << (v.errors.empty() ? "" : v.errors.front());
  for (const bool d : late.done)
    EXPECT_TRUE(d);
  EXPECT_EQ(late.rejected, 0u);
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
