// Teams in one process (mrp/team/team_sim.hpp): whole runs of robots that see but do not talk,
// checked by the validator. A corridor squeezes a formation into a column, a killed leader is
// succeeded, two teams cross, and random teams on random maps never collide.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>

#include "mrp/input_error.hpp"
#include "mrp/scenario.hpp"
#include "mrp/team/team_sim.hpp"

namespace mrp::team {
namespace {

std::string rowsYaml(const std::vector<std::string>& rows) {
  std::string out = "map:\n  rows:\n";
  for (const std::string& r : rows)
    out += "    - \"" + r + "\"\n";
  return out;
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
  EXPECT_EQ(r.collisions, 0u);
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_TRUE(r.all_arrived);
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
  EXPECT_EQ(r.collisions, 0u);
  EXPECT_TRUE(r.all_arrived);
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
  EXPECT_EQ(r.collisions, 0u);
  EXPECT_TRUE(r.errors.empty());
  EXPECT_TRUE(r.all_arrived);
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

}  // namespace
}  // namespace mrp::team
