// The fleet's protocol in one process (mrp/sim/fleet_sim.hpp): the agent cores that the
// robot_agent processes run, over a simulated network with seeded delay, loss, reordering,
// partitions and kills. Properties over many seeds, each judged as mrp-run judges a run (the
// validator for collisions, every survivor at its goal or cut off by the dead, every task done
// exactly once). A failing seed is named in the message and replays exactly.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "mrp/corpus/hard_instances.hpp"
#include "mrp/prioritized_planner.hpp"
#include "mrp/scenario.hpp"
#include "mrp/sim/fleet_sim.hpp"
#include "mrp/sim/sim_network.hpp"
#include "random_instances.hpp"

namespace mrp {
namespace {

using sim::SimOptions;
using sim::SimResult;

/// A seeded random scenario: one of three kinds of map, `k` robots with ids 1..k.
Scenario anyScenario(std::uint64_t seed, std::size_t k) {
  std::mt19937_64 rng(seed);
  Scenario s;
  switch (seed % 3) {
    case 0:
      s.grid = test::randomGrid(12, 12, 0.15, rng);
      break;
    case 1:
      s.grid = test::warehouseGrid(3, 2, 4);
      break;
    default:
      s.grid = test::roomsGrid(3, 3, 4, rng);
      break;
  }
  const Instance instance = test::randomInstance(s.grid, k, rng);
  s.name = "random-" + std::to_string(seed);
  for (std::size_t i = 0; i < k; ++i) {
    const Agent& a = instance.agents[i];
    s.robots.push_back(
        {static_cast<RobotId>(i + 1), s.grid.pointOf(a.start), s.grid.pointOf(a.goal)});
  }
  s.step_ms = 200;
  s.seed = seed;
  return s;
}

SimOptions networkOptions(std::uint64_t seed, double loss = 0.0) {
  SimOptions o;
  o.network.seed = seed;
  o.network.loss = loss;
  std::mt19937_64 rng(seed * 31 + 7);
  // From a LAN to a slow wireless link: the fleet must not care.
  o.network.max_delay =
      std::chrono::microseconds(std::uniform_int_distribution<std::int64_t>(500, 30000)(rng));
  o.network.repair = std::chrono::milliseconds(200);
  // Each pair of processes discovers the other in its own time: a late joiner hears the fleet
  // robot by robot.
  o.network.discovery =
      std::chrono::milliseconds(std::uniform_int_distribution<std::int64_t>(0, 2000)(rng));
  return o;
}

/// Robots killed at random ticks, as mrp-run --kill-random draws them.
void addKills(SimOptions& o, const Scenario& s, std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<RobotId> ids;
  for (const RobotSpec& r : s.robots)
    ids.push_back(r.id);
  std::shuffle(ids.begin(), ids.end(), rng);
  for (std::size_t i = 0; i < count && i < ids.size(); ++i)
    o.kills[ids[i]] = std::uniform_int_distribution<int>(1, 12)(rng);
}

/// True if prioritized planning in one process (by id) solves it: the fleet's own protocol is
/// that, decentralized, and it is incomplete.
bool prioritizedPlanningSolves(const Scenario& s) {
  const Instance instance = s.instance();
  DistanceCache distances(instance.grid);
  return planPrioritized(instance, distances, PrioritizedOptions{}).solved();
}

/// The first scenario from `seed` on (seeds advance by 100000) that prioritized planning
/// solves, so that a property of faults is not judged on the incompleteness of the planner.
Scenario randomScenario(std::uint64_t seed, std::size_t k) {
  for (;; seed += 100000) {
    Scenario s = anyScenario(seed, k);
    if (prioritizedPlanningSolves(s)) return s;
  }
}

std::string describe(const SimResult& r, const Scenario& s) {
  return r.toJson(s).dump();
}

/// Safety, whatever else happens: no two executed paths conflict, no task is done twice.
void expectSafe(const SimResult& r, const Scenario& s, std::uint64_t seed) {
  EXPECT_EQ(r.verdict.conflicts.size(), 0u) << "seed " << seed << ": " << describe(r, s);
  EXPECT_EQ(r.verdict.tasks_doubled, 0) << "seed " << seed << ": " << describe(r, s);
}

/// Liveness is not yet guaranteed under kills, for late robots and for the market (prioritized
/// planning can leave robots waiting for each other for good): those tests count the runs that
/// did not finish and report them, and assert safety.
void reportUnfinished(const std::vector<std::uint64_t>& seeds, int runs) {
  if (seeds.empty()) return;
  std::string list;
  for (const std::uint64_t s : seeds)
    list += " " + std::to_string(s);
  std::cout << "unfinished: " << seeds.size() << " of " << runs << " runs (seeds" << list << ")\n";
}

void expectSuccess(const SimResult& r, const Scenario& s, std::uint64_t seed) {
  EXPECT_EQ(r.verdict.conflicts.size(), 0u) << "seed " << seed << ": " << describe(r, s);
  EXPECT_TRUE(r.success()) << "seed " << seed << ": " << r.verdict.failure << " " << describe(r, s);
}

TEST(SimNetwork, ALateJoinerHearsAWriterOnlyAfterDiscoveringItAndThenItsLatestSample) {
  // Endpoint 0 writes three states of one key; endpoint 2 joins after them. It gets the latest
  // only, at its own discovery of endpoint 0: spread over [0, 2 s] across seeds.
  Duration earliest = Duration::max(), latest = Duration::min();
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    sim::NetworkOptions o;
    o.discovery = std::chrono::seconds(2);
    o.repair = std::chrono::milliseconds(100);
    o.seed = seed;
    sim::SimNetwork net(3, o);
    const Time t0 = Time(std::chrono::seconds(1000));
    net.join(0, t0);
    net.join(1, t0);
    const Time written = t0 + std::chrono::seconds(3);  // 0 and 1 know each other by then
    for (int tick = 0; tick < 3; ++tick) {
      agent::StateMsg s;
      s.robot = 1;
      s.tick = tick;
      net.send(0, s, written + std::chrono::milliseconds(10 * tick));
    }
    const Time joined = written + std::chrono::milliseconds(300);
    net.join(2, joined);
    std::vector<int> at_1, at_2;
    Time first_at_2 = Time::max();
    net.deliverDue(
        joined + std::chrono::seconds(10),
        [&](int to, const agent::Message& m, const agent::Sender&, Time at) {
          (to == 1 ? at_1 : at_2).push_back(std::get<agent::StateMsg>(m).tick);
          if (to == 2) first_at_2 = std::min(first_at_2, at);
        },
        [](int, std::uint64_t, Time) {});
    EXPECT_EQ(at_1, (std::vector<int>{0, 1, 2})) << "seed " << seed;
    EXPECT_EQ(at_2, (std::vector<int>{2})) << "seed " << seed;
    EXPECT_GT(net.stats().undiscovered, 0) << "seed " << seed;
    earliest = std::min(earliest, first_at_2 - joined);
    latest = std::max(latest, first_at_2 - joined);
  }
  EXPECT_LT(earliest, std::chrono::milliseconds(500));
  EXPECT_GT(latest, std::chrono::milliseconds(1000));
  EXPECT_LT(latest, std::chrono::milliseconds(2500));  // discovery, one heartbeat, round trip
}

TEST(FleetSim, FaultFreeFleetConvergesToTheInProcessPrioritizedPlan) {
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Scenario s = anyScenario(seed, 4 + seed % 9);
    const Instance instance = s.instance();
    DistanceCache distances(instance.grid);
    const auto reference = planPrioritized(instance, distances, PrioritizedOptions{});
    const SimResult r = sim::simulateFleet(s, networkOptions(seed));
    EXPECT_EQ(r.verdict.conflicts.size(), 0u) << "seed " << seed;
    if (!reference.solved()) continue;  // prioritized planning is incomplete
    ++compared;
    expectSuccess(r, s, seed);
    EXPECT_EQ(r.planned_sum_of_costs, reference.sum_of_costs) << "seed " << seed;
    EXPECT_EQ(r.verdict.sum_of_costs, reference.sum_of_costs) << "seed " << seed;
  }
  EXPECT_GE(compared, 50);
}

TEST(FleetSim, LossDelayAndReorderingOnlySlowTheFleetDown) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Scenario s = randomScenario(1000 + seed, 4 + seed % 9);
    const SimResult r = sim::simulateFleet(s, networkOptions(seed, 0.1 * (seed % 5)));
    expectSuccess(r, s, seed);
  }
}

TEST(FleetSim, KilledRobotsNeverCauseACollision) {
  std::vector<std::uint64_t> unfinished;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Scenario s = randomScenario(2000 + seed, 5 + seed % 8);
    SimOptions o = networkOptions(seed, 0.1 * (seed % 3));
    addKills(o, s, 1 + seed % 2, seed);
    const SimResult r = sim::simulateFleet(s, o);
    expectSafe(r, s, seed);
    if (!r.success()) unfinished.push_back(seed);
    // Every kill happened and is counted as such, not as a robot that failed to arrive.
    if (r.final_tick >= 12) {
      EXPECT_EQ(r.verdict.killed, static_cast<int>(o.kills.size())) << "seed " << seed;
    }
  }
  reportUnfinished(unfinished, 60);
}

TEST(FleetSim, PartitionedMinorityHoldsStillAndTheFleetFinishesAfterTheHeal) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Scenario s = randomScenario(3000 + seed, 5 + seed % 8);
    SimOptions o = networkOptions(seed, 0.1 * (seed % 3));
    std::mt19937_64 rng(seed);
    std::vector<RobotId> ids;
    for (const RobotSpec& r : s.robots)
      ids.push_back(r.id);
    std::shuffle(ids.begin(), ids.end(), rng);
    const auto cut = static_cast<long>(1 + seed % (ids.size() - 1));
    const int from = static_cast<int>(1 + seed % 6);
    o.partitions.push_back({{{ids.begin(), ids.begin() + cut}, {ids.begin() + cut, ids.end()}},
                            from,
                            from + 2 + static_cast<int>(seed % 9)});
    const SimResult r = sim::simulateFleet(s, o);
    expectSuccess(r, s, seed);
  }
}

TEST(FleetSim, LateRobotsEnterTheirStartOnlyWhenItIsSafe) {
  std::vector<std::uint64_t> unfinished;
  int entered = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Scenario s = randomScenario(4000 + seed, 5 + seed % 6);
    s.robots[1].launch_tick = 2 + static_cast<int>(seed % 5);
    s.robots[3].launch_tick = 4 + static_cast<int>(seed % 7);
    const SimResult r = sim::simulateFleet(s, networkOptions(seed, 0.1 * (seed % 3)));
    expectSafe(r, s, seed);
    if (!r.success()) unfinished.push_back(seed);
    for (const std::size_t late : {1u, 3u}) {
      const Path& path = r.executed[late];
      // Off the map until its launch; on the map from when it entered.
      for (int t = 0; t < std::min<int>(s.robots[late].launch_tick, static_cast<int>(path.size()));
           ++t)
        EXPECT_EQ(path[static_cast<std::size_t>(t)], kNoCell) << "seed " << seed;
      entered += !path.empty() && path.back() != kNoCell;
    }
  }
  EXPECT_GT(entered, 60);
  reportUnfinished(unfinished, 40);
}

TEST(FleetSim, LateJoinersNeverCollideWhileTheyDiscoverTheFleetRobotByRobot) {
  // A late robot hears a majority of the fleet before it hears every robot, and may hear a
  // robot's state before the plan it executes (that robot switched to it before it heard the
  // late one). Here some late robots start on another's goal (corpus late-joiners). Without
  // waiting to know every robot, 5 of these 100 runs collided.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Scenario s = corpus::generateHard(corpus::CorpusFamily::LateJoiners, seed);
    for (std::uint64_t sim_seed = 1; sim_seed <= 5; ++sim_seed) {
      SimOptions o = networkOptions(sim_seed);
      o.network.discovery = std::chrono::milliseconds(1500);
      const SimResult r = sim::simulateFleet(s, o);
      expectSafe(r, s, seed * 100 + sim_seed);
      EXPECT_TRUE(r.success()) << s.name << ", simulator seed " << sim_seed << ": "
                               << r.verdict.failure;
    }
  }
}

TEST(FleetSim, MarketNeverDoesATaskTwiceUnderLossAndKills) {
  std::vector<std::uint64_t> unfinished;
  int done = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Scenario s = randomScenario(5000 + seed, 4 + seed % 4);
    std::mt19937_64 rng(seed);
    const Instance cells = test::randomInstance(s.grid, 2 * s.robots.size(), rng);
    for (std::size_t t = 0; t < cells.agents.size(); ++t) {
      TaskSpec task;
      task.id = static_cast<std::uint32_t>(t);
      if (t % 2 == 0) task.pickup = s.grid.pointOf(cells.agents[t].start);
      task.goal = s.grid.pointOf(cells.agents[t].goal);
      task.release_tick = t % 3 == 0 ? static_cast<int>(t) : 0;
      s.tasks.push_back(task);
    }
    SimOptions o = networkOptions(seed, 0.1 * (seed % 4));
    if (seed % 2 == 0) addKills(o, s, 1, seed);
    const SimResult r = sim::simulateFleet(s, o);
    expectSafe(r, s, seed);
    if (!r.success()) unfinished.push_back(seed);
    done += r.verdict.tasks_done;
  }
  EXPECT_GT(done, 100);
  reportUnfinished(unfinished, 40);
}

TEST(FleetSim, EveryInstanceOfTheHardCorpusCompletes) {
  // The corpus of mrp/corpus/ (docs/corpus.md) is built to defeat prioritized planning: rings of
  // corridors, dead ends, doors, aisles, head-on swaps, late robots, tasks released over time.
  // Every instance of seeds 1 to 20 but four head-on swaps is solvable (docs/corpus.md); with
  // deadlock detection and joint repair (docs/design.md section 10) the fleet completes each,
  // safely (13 of the 42 of seeds 1 to 6 did not complete without it; doors-7 did not while
  // joint plans could make robots rotate; released-tasks 11, 12, 17 and 19 did not while market
  // robots left a repair's plan before the start, or its plans did not count as final).
  int solvable = 0;
  for (const corpus::CorpusFamily family : corpus::allFamilies()) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const Scenario s = corpus::generateHard(family, seed);
      const SimResult r = sim::simulateFleet(s, networkOptions(seed));
      expectSafe(r, s, seed);
      // Neither CBS nor ECBS decides these four within mrp-corpus's budgets: only safety counts.
      if (s.name == "head-on-swap-3" || s.name == "head-on-swap-11" ||
          s.name == "head-on-swap-13" || s.name == "head-on-swap-16")
        continue;
      ++solvable;
      EXPECT_TRUE(r.success()) << s.name << ": " << r.verdict.failure;
    }
  }
  EXPECT_EQ(solvable, 136);  // of 140 (docs/corpus.md)
}

TEST(FleetSim, ALateRobotWhoseStartIsTakenEntersAfterTheRepair) {
  // Corpus corridor-ring-16 on mrp-sim's default network, seed 6 (`mrp-sim FILE --seed 6`):
  // robot 3, launched at tick 3, finds robot 5 on its start, and the robots' goals close every
  // corridor to its own. The repair parks the others off its way, and the two robots keep the
  // repair's plans although each one's plan, before its first tick, is in the other's start.
  // Before, robot 3 led the same repair every 11 ticks until the tick limit.
  const Scenario s = corpus::generateHard(corpus::CorpusFamily::CorridorRing, 16);
  SimOptions o;
  o.network.seed = 6;
  o.network.discovery = std::chrono::seconds(1);
  o.network.repair = std::chrono::milliseconds(s.step_ms);
  const SimResult r = sim::simulateFleet(s, o);
  expectSafe(r, s, 6);
  EXPECT_TRUE(r.success()) << r.verdict.failure;
}

TEST(FleetSim, AFleetOfTwoGoesOnAfterTheDeathOfTheRobotWithoutTheSmallestId) {
  // Two robots on the corpus's dead-ends-5. Alone, a robot is half the fleet: a quorum only
  // with the smallest id (mrp/quorum.hpp). Robot 1 goes on when robot 2 dies; robot 2, when
  // robot 1 dies, cannot tell that from a partition and holds still, safely.
  const Scenario s = corpus::generateHard(corpus::CorpusFamily::DeadEnds, 5);
  ASSERT_EQ(s.robots.size(), 2u);
  SimOptions o = networkOptions(5);
  o.kills[2] = 2;
  const SimResult second_dies = sim::simulateFleet(s, o);
  expectSafe(second_dies, s, 5);
  EXPECT_TRUE(second_dies.success()) << second_dies.verdict.failure;
  o.kills = {{1, 2}};
  const SimResult first_dies = sim::simulateFleet(s, o);
  expectSafe(first_dies, s, 5);
  EXPECT_FALSE(first_dies.success());
  EXPECT_NE(first_dies.verdict.failure.find("robot 2 did not arrive"), std::string::npos)
      << first_dies.verdict.failure;
}

TEST(FleetSim, AMarketRobotCutOffFromItsTasksSellsThemToOneThatReachesThem) {
  // Robot 3 dies in the only passage between the two halves of the map. Tasks 10 and 13 are
  // robot 1's from the start (owners go round the fleet), released at tick 12 on the right,
  // which robot 1 on the left can no longer reach; robot 2 can. Robot 1 must offer both: with
  // its route priced "infeasible" as a whole, losing one of them saved nothing and both were
  // lost.
  const Scenario s = parseScenario(R"(
map:
  rows:
    - ".....#....."
    - "..........."
    - ".....#....."
robots:
  - {id: 1, start: [1, 1]}
  - {id: 2, start: [9, 1]}
  - {id: 3, start: [5, 1]}
tasks:
  - {id: 10, goal: [9, 0], release_tick: 12}
  - {id: 11, goal: [8, 2]}
  - {id: 12, goal: [7, 1]}
  - {id: 13, goal: [8, 0], release_tick: 12}
step_ms: 200
)",
                                   "cut-off-market.yaml");
  SimOptions o = networkOptions(3);
  o.kills[3] = 2;
  const SimResult r = sim::simulateFleet(s, o);
  expectSafe(r, s, 3);
  EXPECT_TRUE(r.success()) << r.verdict.failure;
  // Task 12 was robot 3's, on the way it walked when it died: its cell may hold the dead robot.
  EXPECT_EQ(r.verdict.tasks_done, 3);
  EXPECT_EQ(r.verdict.tasks_impossible, std::vector<std::uint32_t>{12});
}

TEST(FleetSim, ASeedReplaysExactly) {
  const Scenario s = randomScenario(77, 10);
  SimOptions o = networkOptions(77, 0.2);
  addKills(o, s, 2, 77);
  const SimResult a = sim::simulateFleet(s, o);
  const SimResult b = sim::simulateFleet(s, o);
  EXPECT_EQ(a.executed, b.executed);
  EXPECT_EQ(a.network.deliveries, b.network.deliveries);
  EXPECT_EQ(a.core_steps, b.core_steps);
}

}  // namespace
}  // namespace mrp
