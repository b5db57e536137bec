// Exploration by the agent cores over the simulated network (mrp/sim/fleet_sim.hpp): every
// fleet maps its world, every survivor's belief is the true map on all it can reach, and no two
// robots collide, under loss, kills and partitions. A failing seed is named and replays.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "mrp/explore/line_of_sight.hpp"
#include "mrp/scenario.hpp"
#include "mrp/sim/fleet_sim.hpp"
#include "random_instances.hpp"

namespace mrp {
namespace {

/// A seeded world to explore: one of three kinds of map, `k` robots with ids 1..k put down on
/// distinct free cells, each going back to its start once done.
Scenario explorationScenario(std::uint64_t seed, std::size_t k) {
  std::mt19937_64 rng(seed);
  Scenario s;
  switch (seed % 3) {
    case 0:
      s.grid = test::randomGrid(14, 11, 0.25, rng);
      break;
    case 1:
      s.grid = test::warehouseGrid(3, 2, 4);
      break;
    default:
      s.grid = test::roomsGrid(3, 2, 4, rng);
      break;
  }
  std::vector<Cell> free;
  for (Cell c = 0; c < s.grid.size(); ++c)
    if (s.grid.passable(c)) free.push_back(c);
  std::shuffle(free.begin(), free.end(), rng);
  s.name = "explore-" + std::to_string(seed);
  for (std::size_t i = 0; i < k; ++i) {
    const Point p = s.grid.pointOf(free[i]);
    s.robots.push_back({static_cast<RobotId>(i + 1), p, p});
  }
  s.explore.enabled = true;
  s.explore.sensor_range = 1 + static_cast<int>(seed % 4);
  s.step_ms = 200;
  s.seed = seed;
  return s;
}

sim::SimOptions options(std::uint64_t seed, double loss) {
  sim::SimOptions o;
  o.network.seed = seed;
  o.network.loss = loss;
  o.network.max_delay = std::chrono::milliseconds(1 + seed % 20);
  o.network.discovery = std::chrono::milliseconds(seed % 7 * 200);
  return o;
}

void expectExplored(const sim::SimResult& r, const Scenario& s, std::uint64_t seed) {
  EXPECT_EQ(r.verdict.conflicts.size(), 0u) << "seed " << seed;
  for (const auto& robot : r.exploration["survivors"]) {
    EXPECT_EQ(robot["wrongly_free"], 0) << "seed " << seed;
    EXPECT_EQ(robot["wrongly_blocked"], 0) << "seed " << seed;
  }
  EXPECT_TRUE(r.success()) << "seed " << seed << ": " << r.verdict.failure << " "
                           << r.toJson(s).dump();
  EXPECT_GE(r.exploration["explored_tick"].get<int>(), 0) << "seed " << seed;
}

TEST(ExplorationSim, EveryFleetMapsItsWorldCorrectlyUnderLoss) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Scenario s = explorationScenario(seed, 1 + seed % 5);
    const sim::SimResult r = sim::simulateFleet(s, options(seed, 0.1 * (seed % 3)));
    expectExplored(r, s, seed);
    EXPECT_EQ(r.exploration["reachable_cells"].get<int>(), s.grid.passableCount());
  }
}

TEST(ExplorationSim, SurvivorsOfAKillMapWhatTheyCanReach) {
  // Three robots at least: of two, the one without the smallest id holds no quorum alone
  // (docs/reliability.md).
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Scenario s = explorationScenario(100 + seed, 3 + seed % 3);
    sim::SimOptions o = options(seed, 0.1 * (seed % 2));
    o.kills[static_cast<RobotId>(1 + seed % s.robots.size())] = static_cast<int>(seed % 15);
    const sim::SimResult r = sim::simulateFleet(s, o);
    expectExplored(r, s, seed);
    EXPECT_EQ(r.verdict.killed, 1) << "seed " << seed;
  }
}

/// Three robots in a corridor with rooms off it (robot 3 launched at `late_tick` if positive,
/// in the top-left room).
Scenario corridorRooms(int late_tick = 0) {
  Scenario s = parseScenario(R"(
name: corridor-rooms
map:
  rows:
    - "....@....@...."
    - "....@....@...."
    - ".............."
    - "....@....@...."
    - "@.@@@@.@@@@@.@"
    - ".............."
    - "@@@.@@@@@.@@@@"
    - "....@...@....."
    - ".....@........"
step_ms: 100
explore:
  sensor_range: 3
robots:
  - {id: 1, start: [5, 5]}
  - {id: 2, start: [6, 5]}
  - {id: 3, start: [7, 5]}
)",
                             "corridor-rooms.yaml");
  if (late_tick > 0) {
    s.robots[2].start = s.robots[2].goal = {0, 0};
    s.robots[2].launch_tick = late_tick;
  }
  return s;
}

TEST(ExplorationSim, ARobotKilledAnywhereInACorridorStrandsNobody) {
  // The dead one may close a room off, cut a survivor off from its home, or stand where
  // another ends. Each robot killed at each tick of the run: the survivors map all they can
  // reach and park, none behind the dead for ever and none on another's home (each once
  // happened).
  const Scenario s = corridorRooms();
  for (RobotId victim = 1; victim <= 3; ++victim) {
    for (int tick = 5; tick <= 32; ++tick) {
      sim::SimOptions o = options(1, 0.0);
      o.kills[victim] = tick;
      const sim::SimResult r = sim::simulateFleet(s, o);
      expectExplored(r, s, 100 * victim + static_cast<std::uint64_t>(tick));
    }
  }
}

/// The cells robot index `dead` saw before `kill_tick` that no other robot's sensor ever saw.
int seenOnlyByTheDead(const Scenario& s, const sim::SimResult& r, std::size_t dead, int kill_tick) {
  const explore::SensorModel sensor{s.explore.sensor_range};
  std::vector<int> seen_by(static_cast<std::size_t>(s.grid.size()), 0);  // 1 the dead, 2 others
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const Path& walked = r.executed[i];
    for (std::size_t t = 0; t < walked.size(); ++t) {
      if (walked[t] == kNoCell || (i == dead && static_cast<int>(t) >= kill_tick)) continue;
      const explore::Observation o = explore::sense(s.grid, walked[t], sensor);
      for (const auto* cells : {&o.free, &o.blocked})
        for (const Cell c : *cells)
          seen_by[static_cast<std::size_t>(c)] |= i == dead ? 1 : 2;
    }
  }
  return static_cast<int>(std::count(seen_by.begin(), seen_by.end(), 1));
}

TEST(ExplorationSim, ALateJoinerLearnsWhatARobotThatDiedBeforeItHadSeen) {
  // Robot 2 dies before robot 3 is launched: no live writer holds robot 2's deltas, yet robot
  // 3 gets them (from robot 1, which greets it with its whole belief) and does not look again
  // at what robot 2 alone had seen. Without the greeting, robot 3 looked again at all of it,
  // and with robot 2 killed at tick 4 its map stayed incomplete.
  const std::vector<std::pair<int, int>> runs{{4, 9}, {6, 11}, {10, 15}, {14, 17}};
  for (const auto& [kill_tick, launch_tick] : runs) {
    const Scenario s = corridorRooms(launch_tick);
    sim::SimOptions o = options(1, 0.0);
    o.kills[2] = kill_tick;
    const sim::SimResult r = sim::simulateFleet(s, o);
    expectExplored(r, s, static_cast<std::uint64_t>(kill_tick));
    if (kill_tick > 4) {
      EXPECT_GT(seenOnlyByTheDead(s, r, 1, kill_tick), 0)
          << "killed at " << kill_tick << ": robot 3 looked again at all robot 2 had seen";
    }
  }
}

TEST(ExplorationSim, SixteenRobotsPackedInOneRoomStartAndMapIt) {
  // scenarios/explore-room-32.yaml: robot 8's only way out of its dead end is robot 4's home,
  // so each target must be a way there and back before robot 4 is home for good. Where there
  // is none, the robot chooses another at once (down to staying home): before, it planned for
  // the same target again and again, and the first plans never settled.
  const Scenario s = loadScenario(MRP_SOURCE_DIR "/scenarios/explore-room-32.yaml");
  ASSERT_EQ(s.robots.size(), 16u);
  const sim::SimResult r = sim::simulateFleet(s, options(1, 0.0));
  expectExplored(r, s, 1);
}

TEST(ExplorationSim, APartitionedFleetMergesItsMapsAfterTheHeal) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Scenario s = explorationScenario(200 + seed, 4);
    sim::SimOptions o = options(seed, 0.0);
    o.partitions.push_back({{{1, 2}, {3, 4}}, 3, 3 + static_cast<int>(seed % 20)});
    const sim::SimResult r = sim::simulateFleet(s, o);
    expectExplored(r, s, seed);
  }
}

}  // namespace
}  // namespace mrp
