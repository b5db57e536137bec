// The corpus of hard instances (mrp/corpus/): every family makes valid scenarios for many seeds,
// the same for a seed and different across seeds, that the loader reads back as written; and
// its solvability agrees with the joint state-space A* oracle on the small ones.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <set>

#include "mrp/corpus/hard_instances.hpp"
#include "mrp/corpus/solvability.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/joint_astar.hpp"
#include "mrp/movingai.hpp"
#include "mrp/scenario_writer.hpp"
#include "random_instances.hpp"

namespace mrp::corpus {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kSeeds = 150;

/// The loader's rules and the corpus's size, "" if the scenario keeps them all.
std::string invalidity(const Scenario& s) {
  const Grid& g = s.grid;
  if (g.width() < 7 || g.width() > 16 || g.height() < 3 || g.height() > 16) return "map size";
  if (s.robots.size() < 2 || s.robots.size() > 8) return "robot count";
  std::set<Point> starts;
  std::set<Point> goals;
  for (const RobotSpec& r : s.robots) {
    if (!g.passable(r.start) || !g.passable(r.goal)) return "start or goal blocked";
    if (!starts.insert(r.start).second || !goals.insert(r.goal).second) return "shared cell";
    if (!DistanceTable(g, g.cellOf(r.goal)).reachable(g.cellOf(r.start))) return "goal cut off";
  }
  const DistanceTable from_first(g, g.cellOf(s.robots.front().start));
  for (const TaskSpec& t : s.tasks) {
    for (const Point p : {t.pickup.value_or(t.goal), t.goal})
      if (!g.passable(p) || !from_first.reachable(g.cellOf(p))) return "task cell unreachable";
  }
  return "";
}

/// The scenario without its name and seed lines, which differ for every seed anyway.
std::string body(const Scenario& s) {
  const std::string yaml = scenarioYaml(s);
  const std::size_t name_end = yaml.find('\n');
  const std::size_t seed_line = yaml.find("\nseed: ");
  return yaml.substr(name_end, seed_line - name_end) + yaml.substr(yaml.find('\n', seed_line + 1));
}

TEST(Corpus, FamiliesHaveNamesThatParseBack) {
  ASSERT_EQ(allFamilies().size(), 7u);
  for (const CorpusFamily f : allFamilies())
    EXPECT_EQ(parseFamily(toString(f)), f);
  EXPECT_FALSE(parseFamily("corridor"));
  EXPECT_EQ(generateHard(CorpusFamily::Doors, 3).name, "doors-3");
}

TEST(Corpus, EveryFamilyMakesValidScenariosThatLoadBackAsWritten) {
  for (const CorpusFamily f : allFamilies()) {
    for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
      const Scenario s = generateHard(f, seed);
      ASSERT_EQ(invalidity(s), "") << s.name;
      const Scenario back = parseScenario(scenarioYaml(s), "corpus/" + s.name + ".yaml");
      ASSERT_EQ(firstDifference(s, back), "") << s.name;
      ASSERT_EQ(back.map_source, "inline");
    }
  }
}

TEST(Corpus, AScenarioWithItsMapInAFileLoadsBackTheSame) {
  const fs::path dir =
      fs::temp_directory_path() / ("mrp-corpus-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const CorpusFamily f : allFamilies()) {
    const Scenario s = generateHard(f, 7);
    std::ofstream(dir / (s.name + ".map")) << movingAiMapText(s.grid);
    std::ofstream(dir / (s.name + ".yaml")) << scenarioYaml(s, s.name + ".map");
    const Scenario back = loadScenario(dir / (s.name + ".yaml"));
    EXPECT_EQ(firstDifference(s, back), "") << s.name;
    EXPECT_EQ(back.map_source, (dir / (s.name + ".map")).lexically_normal().string());
  }
  fs::remove_all(dir);
}

TEST(Corpus, ASeedGivesTheSameScenarioAndSeedsGiveDifferentOnes) {
  for (const CorpusFamily f : allFamilies()) {
    std::set<std::string> bodies;
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
      EXPECT_EQ(firstDifference(generateHard(f, seed), generateHard(f, seed)), "");
      bodies.insert(body(generateHard(f, seed)));
    }
    EXPECT_GE(bodies.size(), 45u) << toString(f) << ": too few distinct instances in 50 seeds";
  }
}

TEST(Corpus, CorridorRingSeedZeroIsTheIssuesExample) {
  const Scenario s = generateHard(CorpusFamily::CorridorRing, 0);
  EXPECT_EQ(s.grid.width(), 10);
  EXPECT_EQ(s.grid.height(), 5);
  ASSERT_EQ(s.robots.size(), 4u);
  EXPECT_EQ(s.robots[2].launch_tick, 6);
  EXPECT_EQ(s.robots[3].launch_tick, 8);
  // Three corridors joined at both ends: 3 x 10 corridor cells and 2 x 2 joining cells.
  EXPECT_EQ(s.grid.passableCount(), 34);
}

TEST(Corpus, FamiliesHaveWhatTheirNamesSay) {
  int late_onto_goal = 0;
  int released = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Scenario late = generateHard(CorpusFamily::LateJoiners, seed);
    EXPECT_GT(late.robots.back().launch_tick, 0) << late.name;
    EXPECT_EQ(late.robots.front().launch_tick, 0) << late.name;
    late_onto_goal += late.robots.back().start == late.robots.front().goal;
    const Scenario tasks = generateHard(CorpusFamily::ReleasedTasks, seed);
    ASSERT_FALSE(tasks.tasks.empty()) << tasks.name;
    for (const TaskSpec& t : tasks.tasks)
      released += t.release_tick > 0;
    for (const RobotSpec& r : tasks.robots)  // parked at a corridor's end, next to a join
      EXPECT_TRUE(r.goal.x == 1 || r.goal.x == tasks.grid.width() - 2) << tasks.name;
    const Scenario swap = generateHard(CorpusFamily::HeadOnSwap, seed);
    int from_left = 0;
    for (const RobotSpec& r : swap.robots)
      from_left += r.start.x < swap.grid.width() / 2;
    EXPECT_GT(from_left, 0) << swap.name;
    EXPECT_LT(from_left, static_cast<int>(swap.robots.size())) << swap.name;
  }
  EXPECT_EQ(late_onto_goal, 10);  // every third seed
  EXPECT_GT(released, 30);
}

/// The instance cut to its first robots, as many (up to 4) as keep the joint state space small.
Scenario small(Scenario s) {
  std::size_t k = 1;
  double states = s.grid.passableCount();
  while (k < std::min<std::size_t>(4, s.robots.size()) && states * s.grid.passableCount() <= 5e4) {
    states *= s.grid.passableCount();
    ++k;
  }
  s.keepFirstRobots(k);
  return s;
}

/// Joint A* on an instance, if it fits its 64-bit state and finishes.
std::optional<MultiAgentResult> oracle(const Scenario& s) {
  const Instance instance = s.instance();
  DistanceCache distances(instance.grid);
  try {
    auto r = planJointAStar(instance, distances, Deadline::inSeconds(5), 200000);
    if (r.status == PlanStatus::Timeout) return std::nullopt;
    return r;
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

TEST(Corpus, SolvabilityAgreesWithJointAStarOnSmallInstances) {
  // Small budgets: an instance the searches cannot solve costs them their whole budget.
  SolvabilityOptions options;
  options.max_hl_nodes = 1000;
  int compared = 0;
  int unsolvable = 0;
  int optimal = 0;
  int unknown = 0;
  for (const CorpusFamily f : allFamilies()) {
    if (f == CorpusFamily::ReleasedTasks) continue;  // its solvability is of a task schedule
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const Scenario s = small(generateHard(f, seed));
      if (s.robots.size() < 2) continue;
      const auto joint = oracle(s);
      if (!joint) continue;
      const SolvabilityReport r = checkSolvable(s, options);
      ++compared;
      unknown += r.verdict == Solvability::Unknown;
      if (joint->solved()) {
        EXPECT_NE(r.verdict, Solvability::Unsolvable) << s.name << ": " << r.reason;
        EXPECT_LE(r.lower_bound, joint->sum_of_costs) << s.name;
        if (r.optimal) {
          ++optimal;
          EXPECT_EQ(r.sum_of_costs, joint->sum_of_costs) << s.name;
        } else if (r.sum_of_costs >= 0) {
          EXPECT_GE(r.sum_of_costs, joint->sum_of_costs) << s.name;
        }
      } else {
        ++unsolvable;  // none so far: the families are built to have room to pass
        EXPECT_NE(r.verdict, Solvability::Solvable) << s.name << ": " << r.reason;
        EXPECT_EQ(r.sum_of_costs, -1) << s.name;
        EXPECT_FALSE(everyArrangementReachable(s.grid, s.robots.size())) << s.name;
      }
    }
  }
  std::cout << compared << " instances compared, " << unsolvable << " without a solution, "
            << optimal << " optima proven, " << unknown << " unknown\n";
  EXPECT_GE(compared, 100);
  EXPECT_GE(optimal, 80);
  EXPECT_LE(unknown, compared / 10);
}

TEST(Corpus, InstancesWithoutASolutionAreNeverCalledSolvable) {
  SolvabilityOptions options;
  options.max_hl_nodes = 1000;
  const std::vector<std::string> cases = {
      // A swap in a corridor without a bay.
      "map:\n  rows: [\"....\"]\nrobots:\n  - {id: 1, start: [0, 0], goal: [3, 0]}\n"
      "  - {id: 2, start: [3, 0], goal: [0, 0]}\n",
      // A cycle: robots 1, 2, 3 in this order around it cannot become 1, 3, 2.
      "map:\n  rows: [\"...\", \".@.\", \"...\"]\nrobots:\n  - {id: 1, start: [0, 0], goal: [0, "
      "0]}\n"
      "  - {id: 2, start: [2, 0], goal: [0, 2]}\n  - {id: 3, start: [2, 2], goal: [2, 0]}\n"};
  for (const std::string& yaml : cases) {
    const Scenario s = parseScenario(yaml, "t.yaml");
    const auto joint = oracle(s);
    ASSERT_TRUE(joint);
    ASSERT_EQ(joint->status, PlanStatus::NoPath);
    const SolvabilityReport r = checkSolvable(s, options);
    EXPECT_NE(r.verdict, Solvability::Solvable) << r.reason;
    EXPECT_FALSE(r.optimal);
    EXPECT_EQ(r.sum_of_costs, -1);
  }
}

Grid rows(const std::vector<std::string>& lines) {
  std::vector<std::uint8_t> cells;
  for (const std::string& l : lines)
    for (const char c : l)
      cells.push_back(c == '.');
  return Grid(static_cast<int>(lines.front().size()), static_cast<int>(lines.size()), cells);
}

TEST(Corpus, EveryArrangementIsReachableOnATwoConnectedMapThatIsNoCycleWithTwoFreeCells) {
  EXPECT_TRUE(everyArrangementReachable(rows({"...", "..."}), 4));
  EXPECT_FALSE(everyArrangementReachable(rows({"...", "..."}), 5));            // one free cell
  EXPECT_FALSE(everyArrangementReachable(rows({"...", ".@.", "..."}), 2));     // a cycle
  EXPECT_FALSE(everyArrangementReachable(rows({"....", "...@", "..@@"}), 1));  // (3, 0) a leaf
  EXPECT_FALSE(everyArrangementReachable(rows({"...", "...", "@.@"}), 2));     // a dead end
  EXPECT_FALSE(everyArrangementReachable(rows({"..@..", "..@.."}), 1));        // two parts
  EXPECT_TRUE(everyArrangementReachable(rows({".....", ".@.@.", "....."}), 4));
}

TEST(Corpus, TheStructuralTestNeverClaimsWhatJointAStarRefutes) {
  // Random small maps and fleets, 2 to 4 robots: wherever the test holds, joint A* solves.
  int held = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    std::mt19937_64 rng(seed);
    Scenario s;
    s.grid =
        test::randomGrid(4 + static_cast<int>(seed % 3), 3 + static_cast<int>(seed % 2), 0.2, rng);
    const Instance instance = test::randomInstance(s.grid, 2 + seed % 3, rng);
    for (const Agent& a : instance.agents)
      s.robots.push_back({a.id + 1, s.grid.pointOf(a.start), s.grid.pointOf(a.goal)});
    if (!everyArrangementReachable(s.grid, s.robots.size())) continue;
    ++held;
    const auto joint = oracle(s);
    ASSERT_TRUE(joint) << "seed " << seed;
    EXPECT_TRUE(joint->solved()) << "seed " << seed;
  }
  EXPECT_GE(held, 10);
}

Scenario corridor(const std::string& robots_and_tasks, const std::string& rows) {
  return parseScenario("map:\n  rows: [" + rows + "]\nrobots:\n" + robots_and_tasks, "t.yaml");
}

TEST(Corpus, ATaskNobodyCanServeFromTheParkedFleetMakesTheInstanceUnsolvable) {
  // Robots parked at both ends of a three-cell corridor: nobody can carry from one end to the
  // other, as neither can pass the other.
  const Scenario s = corridor(
      "  - {id: 1, start: [0, 0]}\n  - {id: 2, start: [2, 0]}\n"
      "tasks:\n  - {id: 0, goal: [1, 0]}\n  - {id: 5, pickup: [0, 0], delivery: [2, 0]}\n",
      "\"...\"");
  const SolvabilityReport r = checkSolvable(s);
  EXPECT_EQ(r.verdict, Solvability::Unsolvable);
  EXPECT_NE(r.reason.find("task 5"), std::string::npos) << r.reason;
  EXPECT_EQ(r.sum_of_costs, 0);  // the parking instance: already parked
}

TEST(Corpus, TasksServableFromTheParkedFleetMakeItSolvable) {
  // A bay under the middle: robot 2, parked at its start, steps into it while robot 1 passes
  // with its load, and comes back.
  const Scenario s = corridor(
      "  - {id: 1, start: [0, 0], goal: [1, 0]}\n  - {id: 2, start: [3, 0]}\n"
      "tasks:\n  - {id: 0, pickup: [0, 0], delivery: [4, 0], release_tick: 5}\n",
      "\".....\", \"@@.@@\"");
  const SolvabilityReport r = checkSolvable(s);
  EXPECT_EQ(r.verdict, Solvability::Solvable) << r.reason;
  EXPECT_EQ(r.sum_of_costs, 1);
  EXPECT_EQ(r.makespan, 1);
  EXPECT_TRUE(r.optimal);
  EXPECT_GE(r.searches, 3);
}

TEST(Corpus, LateRobotsArePlannedAsIfTheyStoodAtTheirStartsFromTickZero) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    Scenario s = generateHard(CorpusFamily::LateJoiners, seed);
    const SolvabilityReport late = checkSolvable(s);
    for (RobotSpec& r : s.robots)
      r.launch_tick = 0;
    const SolvabilityReport plain = checkSolvable(s);
    EXPECT_EQ(late.verdict, plain.verdict) << s.name;
    EXPECT_EQ(late.sum_of_costs, plain.sum_of_costs) << s.name;
  }
}

}  // namespace
}  // namespace mrp::corpus
