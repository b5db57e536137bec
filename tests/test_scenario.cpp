// The YAML scenario loader: positive cases for every section, and for every kind of bad input a
// single-line InputError that names the file and the line or key.
#include "mrp/partition.hpp"
#include "mrp/scenario.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>

#include "mrp/input_error.hpp"

namespace mrp {
namespace {

namespace fs = std::filesystem;

// Passes when f throws InputError whose one-line message contains every part.
::testing::AssertionResult failsWith(const std::function<void()>& f,
                                     std::initializer_list<std::string> parts) {
  std::string message;
  try {
    f();
    return ::testing::AssertionFailure() << "no InputError thrown";
  } catch (const InputError& e) {
    message = e.what();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "wrong exception type: " << e.what();
  }
  if (message.find('\n') != std::string::npos) {
    return ::testing::AssertionFailure() << "message is not one line: " << message;
  }
  for (const std::string& part : parts) {
    if (message.find(part) == std::string::npos) {
      return ::testing::AssertionFailure() << "message '" << message << "' lacks '" << part << "'";
    }
  }
  return ::testing::AssertionSuccess() << message;
}

// Lines 1-5. 6 wide, 3 high; column 4 is a wall, so column 5 is cut off from the rest.
//   x: 012345
//   y=0 ....@.
//   y=1 .@@.@.
//   y=2 ....@.
const std::string kMap =
    "map:\n"
    "  rows:\n"
    "    - \"....@.\"\n"
    "    - \".@@.@.\"\n"
    "    - \"....@.\"\n";

// Robot entries start at line 7.
std::string withRobots(const std::string& robot_lines) {
  return kMap + "robots:\n" + robot_lines;
}

// Lines 1-8; whatever is appended starts at line 9.
const std::string kBase = withRobots(
    "  - {id: 1, start: [0, 2], goal: [3, 0]}\n"
    "  - {id: 2, start: [3, 2], goal: [0, 0]}\n");

// A 5x3 MovingAI map, not symmetric, so mixing up x and y fails loudly.
//   x: 01234
//   y=0 ...@.
//   y=1 .@...
//   y=2 ....@
const std::string kMovingAiMap =
    "type octile\n"
    "height 3\n"
    "width 5\n"
    "map\n"
    "...@.\n"
    ".@...\n"
    "....@\n";

std::string scenLine(int sx, int sy, int gx, int gy) {
  return "0\tm.map\t5\t3\t" + std::to_string(sx) + "\t" + std::to_string(sy) + "\t" +
         std::to_string(gx) + "\t" + std::to_string(gy) + "\t4\n";
}

// Each test gets its own directory, so tests never depend on the working directory or each other.
class ScenarioTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("mrp-scenario-" + std::string(info->name()) + "-" +
            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()) + "-" +
            std::to_string(counter++));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path;
  }
  // Writes s.yaml and checks that loading it fails with a message naming s.yaml and `parts`.
  ::testing::AssertionResult yamlFails(const std::string& text,
                                       std::initializer_list<std::string> parts) {
    const fs::path path = write("s.yaml", text);
    auto result = failsWith([&] { loadScenario(path); }, parts);
    if (!result) return result;
    return failsWith([&] { loadScenario(path); }, {"s.yaml"});
  }

  fs::path dir_;
};

// ---- positive cases ----

TEST_F(ScenarioTest, InlineScenarioLoads) {
  const Scenario s = loadScenario(write("lecture.yaml", kBase));
  EXPECT_EQ(s.name, "lecture");  // the file stem by default
  EXPECT_EQ(s.map_source, "inline");
  EXPECT_EQ(s.grid.width(), 6);
  EXPECT_EQ(s.grid.height(), 3);
  EXPECT_FALSE(s.grid.passable(Point{4, 0}));
  EXPECT_FALSE(s.grid.passable(Point{1, 1}));
  EXPECT_TRUE(s.grid.passable(Point{5, 1}));
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].id, 1u);
  EXPECT_EQ(s.robots[0].start, (Point{0, 2}));
  EXPECT_EQ(s.robots[0].goal, (Point{3, 0}));
  EXPECT_EQ(s.robots[1].id, 2u);
  EXPECT_EQ(s.robots[1].start, (Point{3, 2}));
  EXPECT_EQ(s.robots[1].goal, (Point{0, 0}));
  EXPECT_EQ(s.file, dir_ / "lecture.yaml");
}

TEST_F(ScenarioTest, InstanceUsesRowMajorCells) {
  const Scenario s = loadScenario(write("s.yaml", kBase));
  const Instance instance = s.instance();
  EXPECT_EQ(instance.grid.width(), 6);
  ASSERT_EQ(instance.agents.size(), 2u);
  EXPECT_EQ(instance.agents[0].id, 1u);
  EXPECT_EQ(instance.agents[0].start, 2 * 6 + 0);
  EXPECT_EQ(instance.agents[0].goal, 0 * 6 + 3);
  EXPECT_EQ(instance.agents[1].id, 2u);
  EXPECT_EQ(instance.agents[1].start, 2 * 6 + 3);
  EXPECT_EQ(instance.agents[1].goal, 0);
}

TEST_F(ScenarioTest, IndexOf) {
  const Scenario s = loadScenario(write("s.yaml", kBase));
  EXPECT_EQ(s.indexOf(1), 0);
  EXPECT_EQ(s.indexOf(2), 1);
  EXPECT_EQ(s.indexOf(7), -1);
}

TEST_F(ScenarioTest, Defaults) {
  const Scenario s = loadScenario(write("s.yaml", kBase));
  EXPECT_EQ(s.step_ms, 200);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.max_ticks, 0);
  EXPECT_EQ(s.planner.order, PriorityOrder::ById);
  EXPECT_FALSE(s.planner.avoid_lower_priority_starts);
  EXPECT_TRUE(s.tasks.empty());
  EXPECT_TRUE(s.faults.empty());
  EXPECT_FALSE(s.coordinator.enabled);
  EXPECT_EQ(s.coordinator.collect_ms, 2000);
  EXPECT_EQ(s.coordinator.deadline_ms, 5000);
}

TEST_F(ScenarioTest, AllSections) {
  const std::string text = withRobots(
                               "  - {id: 1, start: [0, 2], goal: [3, 0]}\n"
                               "  - {id: 2, start: [3, 2], goal: [0, 0]}\n"
                               "  - {id: 5, start: [1, 2], goal: [3, 1]}\n") +
                           R"(name: full
step_ms: 50
seed: 18446744073709551615
max_ticks: 300
planner: {order: longest_first, rpp: true}
tasks:
  - {id: 1, goal: [2, 2]}
  - {id: 2, pickup: [0, 1], delivery: [3, 1], release_tick: 10}
faults:
  kill: [{robot: 5, tick: 12}]
  kill_random: [{count: 2, from_tick: 5, to_tick: 20}]
  loss:
    - {probability: 0.2}
    - {probability: 1, robots: [1, 2]}
  partition:
    - {groups: [[1, 2], [5]], from_tick: 10, to_tick: 30}
coordinator: {enabled: true, collect_ms: 100, deadline_ms: 900}
)";
  const Scenario s = loadScenario(write("s.yaml", text));
  EXPECT_EQ(s.name, "full");
  EXPECT_EQ(s.step_ms, 50);
  EXPECT_EQ(s.seed, 18446744073709551615u);
  EXPECT_EQ(s.max_ticks, 300);
  EXPECT_EQ(s.planner.order, PriorityOrder::LongestDistanceFirst);
  EXPECT_TRUE(s.planner.avoid_lower_priority_starts);

  ASSERT_EQ(s.tasks.size(), 2u);
  EXPECT_EQ(s.tasks[0].id, 1u);
  EXPECT_FALSE(s.tasks[0].pickup.has_value());
  EXPECT_EQ(s.tasks[0].goal, (Point{2, 2}));
  EXPECT_EQ(s.tasks[0].release_tick, 0);
  EXPECT_EQ(s.tasks[1].id, 2u);
  ASSERT_TRUE(s.tasks[1].pickup.has_value());
  EXPECT_EQ(*s.tasks[1].pickup, (Point{0, 1}));
  EXPECT_EQ(s.tasks[1].goal, (Point{3, 1}));  // the delivery cell
  EXPECT_EQ(s.tasks[1].release_tick, 10);

  ASSERT_EQ(s.faults.kills.size(), 1u);
  EXPECT_EQ(s.faults.kills[0].robot, 5u);
  EXPECT_EQ(s.faults.kills[0].tick, 12);
  ASSERT_EQ(s.faults.random_kills.size(), 1u);
  EXPECT_EQ(s.faults.random_kills[0].count, 2);
  EXPECT_EQ(s.faults.random_kills[0].from_tick, 5);
  EXPECT_EQ(s.faults.random_kills[0].to_tick, 20);
  ASSERT_EQ(s.faults.losses.size(), 2u);
  EXPECT_DOUBLE_EQ(s.faults.losses[0].probability, 0.2);
  EXPECT_TRUE(s.faults.losses[0].robots.empty());
  EXPECT_DOUBLE_EQ(s.faults.losses[1].probability, 1.0);
  EXPECT_EQ(s.faults.losses[1].robots, (std::vector<RobotId>{1, 2}));
  ASSERT_EQ(s.faults.partitions.size(), 1u);
  EXPECT_EQ(s.faults.partitions[0].groups, (std::vector<std::vector<RobotId>>{{1, 2}, {5}}));
  EXPECT_EQ(s.faults.partitions[0].from_tick, 10);
  EXPECT_EQ(s.faults.partitions[0].to_tick, 30);

  EXPECT_TRUE(s.coordinator.enabled);
  EXPECT_EQ(s.coordinator.collect_ms, 100);
  EXPECT_EQ(s.coordinator.deadline_ms, 900);
}

TEST_F(ScenarioTest, EmptySectionsAreEmpty) {
  const Scenario s = loadScenario(write("s.yaml", kBase + "tasks:\nfaults:\n  kill:\n"));
  EXPECT_TRUE(s.tasks.empty());
  EXPECT_TRUE(s.faults.empty());
}

TEST_F(ScenarioTest, ParseFromTextAnchorsPathsAtOrigin) {
  write("maps/m.map", kMovingAiMap);
  const Scenario s =
      parseScenario("map: {file: maps/m.map}\nrobots: [{id: 0, start: [4, 0], goal: [0, 2]}]\n",
                    dir_ / "virtual.yaml");
  EXPECT_EQ(s.name, "virtual");
  EXPECT_EQ(s.grid.width(), 5);
  EXPECT_EQ(s.robots[0].start, (Point{4, 0}));
}

TEST_F(ScenarioTest, MapFileAndScenImportFirstKAgents) {
  write("maps/m.map", kMovingAiMap);
  // (4, 0) and (4, 1) exist only if x is the column; the fourth line is beyond K=3.
  write("maps/m.scen", "version 1\n" + scenLine(4, 0, 0, 2) + scenLine(4, 1, 2, 0) +
                           scenLine(0, 0, 3, 2) + scenLine(0, 1, 4, 1));
  // The YAML lives in a sub-folder; the paths in it are relative to that folder, not to the
  // working directory of the test.
  const fs::path yaml =
      write("sub/s.yaml", "map: {file: ../maps/m.map}\nscen: {file: ../maps/m.scen, agents: 3}\n");
  const Scenario s = loadScenario(yaml);
  EXPECT_EQ(fs::path(s.map_source), (dir_ / "maps/m.map").lexically_normal());
  EXPECT_EQ(s.grid.width(), 5);
  EXPECT_EQ(s.grid.height(), 3);
  ASSERT_EQ(s.robots.size(), 3u);
  EXPECT_EQ(s.robots[0].id, 0u);
  EXPECT_EQ(s.robots[0].start, (Point{4, 0}));
  EXPECT_EQ(s.robots[0].goal, (Point{0, 2}));
  EXPECT_EQ(s.robots[1].id, 1u);
  EXPECT_EQ(s.robots[1].start, (Point{4, 1}));
  EXPECT_EQ(s.robots[1].goal, (Point{2, 0}));
  EXPECT_EQ(s.robots[2].id, 2u);
  EXPECT_EQ(s.robots[2].start, (Point{0, 0}));
  EXPECT_EQ(s.robots[2].goal, (Point{3, 2}));
  const Instance instance = s.instance();
  EXPECT_EQ(instance.agents[0].start, 0 * 5 + 4);
  EXPECT_EQ(instance.agents[1].start, 1 * 5 + 4);
  EXPECT_EQ(instance.agents[2].goal, 2 * 5 + 3);
}

TEST_F(ScenarioTest, ScenWithInlineMap) {
  write("m.scen", "version 1\n0\tx.map\t6\t3\t5\t0\t5\t2\t2\n");
  const Scenario s = loadScenario(write("s.yaml", kMap + "scen: {file: m.scen, agents: 1}\n"));
  ASSERT_EQ(s.robots.size(), 1u);
  EXPECT_EQ(s.robots[0].start, (Point{5, 0}));
}

// ---- files and syntax ----

TEST_F(ScenarioTest, MissingScenarioFile) {
  EXPECT_TRUE(failsWith([&] { loadScenario(dir_ / "nowhere.yaml"); }, {"nowhere.yaml"}));
}

TEST_F(ScenarioTest, EmptyScenarioFile) {
  EXPECT_TRUE(yamlFails("", {"empty"}));
}

TEST_F(ScenarioTest, MalformedYaml) {
  EXPECT_TRUE(yamlFails(kBase + "tasks: [{id: 1, goal: [2, 2]}\nstep_ms: 3\n", {"s.yaml:10:"}));
  EXPECT_TRUE(yamlFails(kBase + "step_ms: 1\n  seed: 2\n", {"s.yaml:10:"}));
}

TEST_F(ScenarioTest, TopLevelNotAMapping) {
  EXPECT_TRUE(yamlFails("- 1\n- 2\n", {"s.yaml:1:", "mapping"}));
}

TEST_F(ScenarioTest, UnknownTopLevelKey) {
  EXPECT_TRUE(yamlFails(kBase + "step_ms: 100\ncolour: red\n", {"s.yaml:10:", "'colour'"}));
}

TEST_F(ScenarioTest, DuplicateTopLevelKey) {
  EXPECT_TRUE(yamlFails(kBase + "seed: 1\nseed: 2\n", {"s.yaml:10:", "'seed'", "twice"}));
}

// ---- unknown keys in every section ----

TEST_F(ScenarioTest, UnknownKeyInRobot) {
  EXPECT_TRUE(yamlFails(withRobots("  - {id: 1, start: [0, 2], goal: [3, 0]}\n"
                                   "  - id: 2\n"
                                   "    start: [3, 2]\n"
                                   "    goal: [0, 0]\n"
                                   "    speed: 3\n"),
                        {"s.yaml:11:", "robots[1].speed"}));
}

TEST_F(ScenarioTest, UnknownKeyInMap) {
  EXPECT_TRUE(
      yamlFails("map:\n  scale: 2\n  rows: [\"...\"]\nrobots: []\n", {"s.yaml:2:", "map.scale"}));
}

TEST_F(ScenarioTest, UnknownKeyInFaults) {
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  crash: []\n", {"s.yaml:10:", "faults.crash"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  kill: [{robot: 1, tick: 2, signal: 9}]\n",
                        {"s.yaml:10:", "faults.kill[0].signal"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  loss: [{probability: 0.1, burst: 3}]\n",
                        {"s.yaml:10:", "faults.loss[0].burst"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  kill_random: [{count: 1, from_tick: 0, to_tick: 1, "
                                "when: 3}]\n",
                        {"s.yaml:10:", "when"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  partition:\n    - groups: [[1], [2]]\n"
                                "      from_tick: 1\n      to_tick: 2\n      heal: true\n",
                        {"s.yaml:14:", "faults.partition[0].heal"}));
}

TEST_F(ScenarioTest, UnknownKeyInTask) {
  EXPECT_TRUE(yamlFails(kBase + "tasks:\n  - {id: 1, goal: [2, 2]}\n  - {id: 2, goal: [2, 0], "
                                "weight: 4}\n",
                        {"s.yaml:11:", "tasks[1].weight"}));
}

TEST_F(ScenarioTest, UnknownKeyInCoordinator) {
  EXPECT_TRUE(yamlFails(kBase + "coordinator:\n  enabled: true\n  port: 7400\n",
                        {"s.yaml:11:", "coordinator.port"}));
}

TEST_F(ScenarioTest, UnknownKeyInPlanner) {
  EXPECT_TRUE(yamlFails(kBase + "planner: {order: id, algorithm: cbs}\n",
                        {"s.yaml:9:", "planner.algorithm"}));
}

TEST_F(ScenarioTest, UnknownKeyInScen) {
  write("m.scen", "version 1\n0\tx.map\t6\t3\t5\t0\t5\t2\t2\n");
  EXPECT_TRUE(yamlFails(kMap + "scen: {file: m.scen, agents: 1, shuffle: true}\n",
                        {"s.yaml:6:", "scen.shuffle"}));
}

// ---- wrong types and ranges ----

TEST_F(ScenarioTest, StepMsNotANumber) {
  EXPECT_TRUE(yamlFails(kBase + "step_ms: \"fast\"\n", {"s.yaml:9:", "step_ms"}));
  EXPECT_TRUE(yamlFails(kBase + "step_ms: fast\n", {"s.yaml:9:", "step_ms"}));
  EXPECT_TRUE(yamlFails(kBase + "step_ms: 2.5\n", {"s.yaml:9:", "step_ms"}));
  EXPECT_TRUE(yamlFails(kBase + "step_ms: [1]\n", {"s.yaml:9:", "step_ms"}));
  EXPECT_TRUE(yamlFails(kBase + "step_ms:\n", {"s.yaml:9:", "step_ms"}));
}

TEST_F(ScenarioTest, StepMsNotPositive) {
  EXPECT_TRUE(yamlFails(kBase + "step_ms: -5\n", {"s.yaml:9:", "step_ms", "positive"}));
  EXPECT_TRUE(yamlFails(kBase + "step_ms: 0\n", {"s.yaml:9:", "step_ms", "positive"}));
  EXPECT_TRUE(yamlFails(kBase + "step_ms: 99999999999999999999\n", {"s.yaml:9:", "step_ms"}));
}

TEST_F(ScenarioTest, SeedAndMaxTicksRanges) {
  EXPECT_TRUE(yamlFails(kBase + "seed: -1\n", {"s.yaml:9:", "seed"}));
  EXPECT_TRUE(yamlFails(kBase + "max_ticks: -1\n", {"s.yaml:9:", "max_ticks"}));
}

TEST_F(ScenarioTest, NameMustBeAString) {
  EXPECT_TRUE(yamlFails(kBase + "name: [a, b]\n", {"s.yaml:9:", "name"}));
}

TEST_F(ScenarioTest, BadPlannerValues) {
  EXPECT_TRUE(
      yamlFails(kBase + "planner: {order: random}\n", {"s.yaml:9:", "planner.order", "random"}));
  EXPECT_TRUE(yamlFails(kBase + "planner: {rpp: maybe}\n", {"s.yaml:9:", "planner.rpp"}));
}

TEST_F(ScenarioTest, BadCoordinatorValues) {
  EXPECT_TRUE(
      yamlFails(kBase + "coordinator: {enabled: 1}\n", {"s.yaml:9:", "coordinator.enabled"}));
  EXPECT_TRUE(
      yamlFails(kBase + "coordinator: {collect_ms: 0}\n", {"s.yaml:9:", "coordinator.collect_ms"}));
  EXPECT_TRUE(yamlFails(kBase + "coordinator: {deadline_ms: -3}\n",
                        {"s.yaml:9:", "coordinator.deadline_ms"}));
}

TEST_F(ScenarioTest, RobotFieldTypes) {
  EXPECT_TRUE(yamlFails(withRobots("  - {id: -1, start: [0, 2], goal: [3, 0]}\n"),
                        {"s.yaml:7:", "robots[0].id"}));
  EXPECT_TRUE(yamlFails(withRobots("  - {id: 1, start: [0, 2, 1], goal: [3, 0]}\n"),
                        {"s.yaml:7:", "robots[0].start", "[x, y]"}));
  EXPECT_TRUE(
      yamlFails(withRobots("  - {id: 1, start: [0, 2]}\n"), {"s.yaml:7:", "robots[0]", "'goal'"}));
  EXPECT_TRUE(yamlFails(kMap + "robots: {id: 1}\n", {"s.yaml:6:", "robots", "list"}));
  EXPECT_TRUE(yamlFails(kMap + "robots: []\n", {"s.yaml:6:", "robots", "at least one"}));
}

// ---- the map ----

TEST_F(ScenarioTest, MissingMap) {
  EXPECT_TRUE(yamlFails("robots:\n  - {id: 1, start: [0, 0], goal: [1, 0]}\n", {"'map'"}));
}

TEST_F(ScenarioTest, MapNeedsExactlyOneSource) {
  write("m.map", kMovingAiMap);
  EXPECT_TRUE(yamlFails("map: {file: m.map, rows: [\"..\"]}\n", {"s.yaml:1:", "map"}));
  EXPECT_TRUE(yamlFails("map: {}\n", {"s.yaml:1:", "map"}));
  EXPECT_TRUE(yamlFails("map: m.map\n", {"s.yaml:1:", "map"}));
}

TEST_F(ScenarioTest, MapFileMissing) {
  EXPECT_TRUE(yamlFails("name: x\nmap:\n  file: maps/gone.map\nrobots: []\n",
                        {"s.yaml:3:", "map.file", "maps/gone.map"}));
}

TEST_F(ScenarioTest, MapFileRaggedRows) {
  write("bad.map", "type octile\nheight 3\nwidth 5\nmap\n.....\n...\n.....\n");
  EXPECT_TRUE(
      failsWith([&] { loadScenario(write("s.yaml", "map: {file: bad.map}\nrobots: []\n")); },
                {"bad.map:6:", "width 5"}));
}

TEST_F(ScenarioTest, MapFileWrongHeader) {
  write("bad.map", "type octile\nwidth 5\nrows 3\nmap\n.....\n");
  EXPECT_TRUE(
      failsWith([&] { loadScenario(write("s.yaml", "map: {file: bad.map}\nrobots: []\n")); },
                {"bad.map:3:", "height"}));
}

TEST_F(ScenarioTest, MapFileHeightMismatch) {
  write("bad.map", "type octile\nheight 4\nwidth 5\nmap\n.....\n.....\n.....\n");
  EXPECT_TRUE(
      failsWith([&] { loadScenario(write("s.yaml", "map: {file: bad.map}\nrobots: []\n")); },
                {"bad.map:8:", "height 4"}));
}

TEST_F(ScenarioTest, InlineRaggedRows) {
  EXPECT_TRUE(
      yamlFails("map:\n  rows:\n    - \"....\"\n    - \"...\"\n    - \"....\"\nrobots: []\n",
                {"s.yaml:4:", "map.rows[1]"}));
}

TEST_F(ScenarioTest, InlineRowsMustBeStrings) {
  EXPECT_TRUE(yamlFails("map:\n  rows:\n    - \"....\"\n    - [1, 2]\nrobots: []\n",
                        {"s.yaml:4:", "map.rows[1]"}));
  EXPECT_TRUE(yamlFails("map:\n  rows: []\nrobots: []\n", {"s.yaml:2:", "map.rows"}));
}

// ---- robots on the map ----

TEST_F(ScenarioTest, StartOutOfBounds) {
  EXPECT_TRUE(yamlFails(withRobots("  - {id: 1, start: [0, 2], goal: [3, 0]}\n"
                                   "  - {id: 2, start: [2, 3], goal: [0, 0]}\n"),
                        {"s.yaml:8:", "robots[1].start", "[2, 3]", "outside"}));
}

TEST_F(ScenarioTest, GoalOutOfBounds) {
  EXPECT_TRUE(yamlFails(withRobots("  - {id: 1, start: [0, 2], goal: [6, 0]}\n"),
                        {"s.yaml:7:", "robots[0].goal", "[6, 0]", "outside"}));
}

TEST_F(ScenarioTest, StartOnObstacle) {
  EXPECT_TRUE(yamlFails(withRobots("  - id: 1\n    start: [1, 1]\n    goal: [3, 0]\n"),
                        {"s.yaml:8:", "robots[0].start", "obstacle"}));
}

TEST_F(ScenarioTest, GoalOnObstacle) {
  EXPECT_TRUE(yamlFails(withRobots("  - {id: 1, start: [0, 2], goal: [4, 0]}\n"),
                        {"s.yaml:7:", "robots[0].goal", "obstacle"}));
}

TEST_F(ScenarioTest, DuplicateRobotIds) {
  EXPECT_TRUE(yamlFails(withRobots("  - {id: 1, start: [0, 2], goal: [3, 0]}\n"
                                   "  - {id: 1, start: [3, 2], goal: [0, 0]}\n"),
                        {"s.yaml:8:", "robots[1].id", "duplicate", "line 7"}));
}

TEST_F(ScenarioTest, SameStart) {
  EXPECT_TRUE(yamlFails(withRobots("  - {id: 1, start: [0, 2], goal: [3, 0]}\n"
                                   "  - {id: 2, start: [0, 2], goal: [0, 0]}\n"),
                        {"s.yaml:8:", "robots[1].start", "same start"}));
}

TEST_F(ScenarioTest, SameGoal) {
  EXPECT_TRUE(yamlFails(withRobots("  - {id: 1, start: [0, 2], goal: [3, 0]}\n"
                                   "  - {id: 2, start: [3, 2], goal: [3, 0]}\n"),
                        {"s.yaml:8:", "robots[1].goal", "same goal"}));
}

TEST_F(ScenarioTest, UnreachableGoal) {
  EXPECT_TRUE(yamlFails(withRobots("  - {id: 1, start: [0, 2], goal: [3, 0]}\n"
                                   "  - {id: 2, start: [3, 2], goal: [5, 1]}\n"),
                        {"s.yaml:8:", "robots[1].goal", "not reachable"}));
}

// ---- scen import ----

TEST_F(ScenarioTest, ScenAgentsMoreThanFile) {
  write("m.map", kMovingAiMap);
  write("m.scen", "version 1\n" + scenLine(4, 0, 0, 2) + scenLine(4, 1, 2, 0));
  EXPECT_TRUE(yamlFails("map: {file: m.map}\nscen:\n  file: m.scen\n  agents: 5\n",
                        {"s.yaml:4:", "scen.agents", "m.scen", "only 2"}));
}

TEST_F(ScenarioTest, ScenFileMissing) {
  write("m.map", kMovingAiMap);
  EXPECT_TRUE(yamlFails("map: {file: m.map}\nscen:\n  file: gone.scen\n  agents: 5\n",
                        {"s.yaml:3:", "scen.file", "gone.scen"}));
}

TEST_F(ScenarioTest, ScenAgentsNotPositive) {
  write("m.map", kMovingAiMap);
  write("m.scen", "version 1\n" + scenLine(4, 0, 0, 2));
  EXPECT_TRUE(yamlFails("map: {file: m.map}\nscen: {file: m.scen, agents: 0}\n",
                        {"s.yaml:2:", "scen.agents"}));
  EXPECT_TRUE(
      yamlFails("map: {file: m.map}\nscen: {file: m.scen}\n", {"s.yaml:2:", "scen", "'agents'"}));
}

TEST_F(ScenarioTest, ScenMapSizeMismatch) {
  write("m.scen", "version 1\n" + scenLine(4, 0, 0, 2));
  EXPECT_TRUE(
      failsWith([&] { loadScenario(write("s.yaml", kMap + "scen: {file: m.scen, agents: 1}\n")); },
                {"m.scen:2:", "5x3", "6x3"}));
}

TEST_F(ScenarioTest, ScenAgentOnObstacle) {
  write("m.map", kMovingAiMap);
  write("m.scen", "version 1\n" + scenLine(4, 0, 0, 2) + scenLine(3, 0, 0, 0));
  EXPECT_TRUE(failsWith(
      [&] {
        loadScenario(write("s.yaml", "map: {file: m.map}\nscen: {file: m.scen, agents: 2}\n"));
      },
      {"m.scen:3:", "agent 1", "start", "obstacle"}));
}

TEST_F(ScenarioTest, ScenSameStartSameGoalUnreachable) {
  write("m.map", kMovingAiMap);
  const std::string yaml = "map: {file: m.map}\nscen: {file: m.scen, agents: 2}\n";
  write("m.scen", "version 1\n" + scenLine(4, 0, 0, 2) + scenLine(4, 0, 2, 0));
  EXPECT_TRUE(failsWith([&] { loadScenario(write("s.yaml", yaml)); },
                        {"m.scen:3:", "agent 1", "same start"}));
  write("m.scen", "version 1\n" + scenLine(4, 0, 0, 2) + scenLine(4, 1, 0, 2));
  EXPECT_TRUE(failsWith([&] { loadScenario(write("s.yaml", yaml)); },
                        {"m.scen:3:", "agent 1", "same goal"}));
  // An inline map with a walled-off column 5.
  write("w.scen", "version 1\n0\tx.map\t6\t3\t0\t0\t5\t0\t9\n");
  EXPECT_TRUE(
      failsWith([&] { loadScenario(write("s.yaml", kMap + "scen: {file: w.scen, agents: 1}\n")); },
                {"w.scen:2:", "agent 0", "not reachable"}));
}

TEST_F(ScenarioTest, RobotsAndScenBothOrNeither) {
  write("m.scen", "version 1\n0\tx.map\t6\t3\t5\t0\t5\t2\t2\n");
  EXPECT_TRUE(
      yamlFails(kBase + "scen: {file: m.scen, agents: 1}\n", {"s.yaml:9:", "'robots'", "'scen'"}));
  EXPECT_TRUE(yamlFails(kMap + "step_ms: 100\n", {"'robots'", "'scen'"}));
}

// ---- faults ----

TEST_F(ScenarioTest, FaultsUnknownRobot) {
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  kill: [{robot: 3, tick: 12}]\n",
                        {"s.yaml:10:", "faults.kill[0].robot", "3"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  loss:\n    - {probability: 0.1, robots: [1, 9]}\n",
                        {"s.yaml:11:", "faults.loss[0].robots[1]", "9"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  partition:\n    - {groups: [[1], [4]], from_tick: 0, "
                                "to_tick: 3}\n",
                        {"s.yaml:11:", "faults.partition[0].groups[1][0]", "4"}));
}

TEST_F(ScenarioTest, FaultsKillMissingTickAndTwice) {
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  kill: [{robot: 1}]\n",
                        {"s.yaml:10:", "faults.kill[0]", "'tick'"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  kill: [{robot: 1, tick: 1}, {robot: 1, tick: 2}]\n",
                        {"s.yaml:10:", "faults.kill[1].robot", "twice"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  kill: [{robot: 1, tick: -2}]\n",
                        {"s.yaml:10:", "faults.kill[0].tick"}));
}

TEST_F(ScenarioTest, LossProbabilityOutsideUnitInterval) {
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  loss:\n    - {probability: 1.5}\n",
                        {"s.yaml:11:", "faults.loss[0].probability", "[0, 1]"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  loss:\n    - {probability: -0.1}\n",
                        {"s.yaml:11:", "faults.loss[0].probability"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  loss:\n    - {probability: .nan}\n",
                        {"s.yaml:11:", "faults.loss[0].probability"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  loss:\n    - {probability: high}\n",
                        {"s.yaml:11:", "faults.loss[0].probability"}));
}

TEST_F(ScenarioTest, PartitionRobotInTwoGroups) {
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  partition:\n    - groups: [[1, 2], [2]]\n"
                                "      from_tick: 0\n      to_tick: 5\n",
                        {"s.yaml:11:", "faults.partition[0].groups[1][0]", "robot 2", "group 0"}));
}

TEST_F(ScenarioTest, PartitionShapeAndTicks) {
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  partition: [{groups: [[1, 2]], from_tick: 0, to_tick: "
                                "5}]\n",
                        {"s.yaml:10:", "faults.partition[0].groups", "two groups"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  partition: [{groups: [[1], [2]], from_tick: 9, "
                                "to_tick: 5}]\n",
                        {"s.yaml:10:", "faults.partition[0].to_tick"}));
}

TEST_F(ScenarioTest, PartitionFromTheCommandLine) {
  const Scenario s = loadScenario(write("s.yaml", kBase));
  const PartitionFault p = parsePartition("1/2:3:9", s);
  ASSERT_EQ(p.groups.size(), 2u);
  EXPECT_EQ(p.from_tick, 3);
  EXPECT_EQ(p.to_tick, 9);
  EXPECT_TRUE(partitioned({p}, 1, 2, 3));
  EXPECT_TRUE(partitioned({p}, 2, 1, 9));
  EXPECT_FALSE(partitioned({p}, 1, 2, 2));
  EXPECT_FALSE(partitioned({p}, 1, 2, 10));
  EXPECT_FALSE(partitioned({p}, 1, 1, 5));
  for (const char* bad : {"1/2", "1/2:3", "1/2:9:3", "1:0:5", "1/x:0:5", "1/7:0:5", "1/1:0:5",
                          "1//2:0:5", "1/2:0:5:6"}) {
    EXPECT_TRUE(failsWith([&] { parsePartition(bad, s); }, {"--partition", bad})) << bad;
  }
}

TEST_F(ScenarioTest, KillRandomCountAndTicks) {
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  kill_random: [{count: 3, from_tick: 0, to_tick: 5}]\n",
                        {"s.yaml:10:", "faults.kill_random[0].count", "3"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  kill_random:\n    - {count: 1, from_tick: 0, to_tick: "
                                "5}\n    - {count: 2, from_tick: 0, to_tick: 5}\n",
                        {"s.yaml:12:", "faults.kill_random[1].count"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  kill_random: [{count: 1, from_tick: 7, to_tick: 5}]\n",
                        {"s.yaml:10:", "faults.kill_random[0].to_tick", "from_tick"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  kill_random: [{count: 0, from_tick: 0, to_tick: 5}]\n",
                        {"s.yaml:10:", "faults.kill_random[0].count"}));
}

TEST_F(ScenarioTest, FaultsMustBeAMapping) {
  EXPECT_TRUE(yamlFails(kBase + "faults: [1, 2]\n", {"s.yaml:9:", "faults"}));
  EXPECT_TRUE(yamlFails(kBase + "faults:\n  kill: {robot: 1, tick: 2}\n",
                        {"s.yaml:10:", "faults.kill", "list"}));
}

// ---- tasks ----

TEST_F(ScenarioTest, TaskCellOnObstacle) {
  EXPECT_TRUE(yamlFails(kBase + "tasks:\n  - {id: 1, goal: [2, 1]}\n",
                        {"s.yaml:10:", "tasks[0].goal", "obstacle"}));
  EXPECT_TRUE(yamlFails(kBase + "tasks:\n  - {id: 1, pickup: [1, 1], delivery: [0, 0]}\n",
                        {"s.yaml:10:", "tasks[0].pickup", "obstacle"}));
  EXPECT_TRUE(yamlFails(kBase + "tasks:\n  - id: 1\n    pickup: [0, 0]\n    delivery: [4, 2]\n",
                        {"s.yaml:12:", "tasks[0].delivery", "obstacle"}));
  EXPECT_TRUE(yamlFails(kBase + "tasks:\n  - {id: 1, goal: [0, 3]}\n",
                        {"s.yaml:10:", "tasks[0].goal", "outside"}));
}

TEST_F(ScenarioTest, TaskUnreachable) {
  EXPECT_TRUE(yamlFails(kBase + "tasks:\n  - {id: 1, goal: [5, 0]}\n",
                        {"s.yaml:10:", "tasks[0].goal", "not reachable"}));
  EXPECT_TRUE(yamlFails(kBase + "tasks:\n  - {id: 1, pickup: [0, 0], delivery: [5, 2]}\n",
                        {"s.yaml:10:", "tasks[0].delivery", "not reachable"}));
}

TEST_F(ScenarioTest, DuplicateTaskIds) {
  EXPECT_TRUE(yamlFails(kBase + "tasks:\n  - {id: 4, goal: [2, 2]}\n  - {id: 4, goal: [2, 0]}\n",
                        {"s.yaml:11:", "tasks[1].id", "duplicate", "line 10"}));
}

TEST_F(ScenarioTest, TaskGoalXorPickupDelivery) {
  EXPECT_TRUE(yamlFails(kBase + "tasks:\n  - {id: 1, goal: [2, 2], pickup: [0, 0]}\n",
                        {"s.yaml:10:", "tasks[0]"}));
  EXPECT_TRUE(yamlFails(kBase + "tasks:\n  - {id: 1, pickup: [0, 0]}\n",
                        {"s.yaml:10:", "tasks[0]", "delivery"}));
  EXPECT_TRUE(
      yamlFails(kBase + "tasks:\n  - {goal: [0, 0]}\n", {"s.yaml:10:", "tasks[0]", "'id'"}));
  EXPECT_TRUE(yamlFails(kBase + "tasks:\n  - {id: 1, goal: [0, 0], release_tick: -1}\n",
                        {"s.yaml:10:", "tasks[0].release_tick"}));
}

TEST_F(ScenarioTest, WithTasksARobotMayLeaveOutItsGoalAndParksAtItsStart) {
  const Scenario s = loadScenario(write("s.yaml", withRobots("  - {id: 1, start: [0, 2]}\n"
                                                             "  - {id: 2, start: [3, 2]}\n") +
                                                      "tasks:\n  - {id: 1, goal: [2, 2]}\n"));
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].goal, s.robots[0].start);
  EXPECT_EQ(s.robots[1].goal, s.robots[1].start);
  // Without tasks a robot has nothing to do but go to its goal: it must have one.
  EXPECT_TRUE(yamlFails(withRobots("  - {id: 1, start: [0, 2]}\n"), {"s.yaml:7:", "'goal'"}));
  // Its start is then its goal for the checks: no other robot may park there.
  EXPECT_TRUE(yamlFails(withRobots("  - {id: 1, start: [0, 2]}\n"
                                   "  - {id: 2, start: [3, 2], goal: [0, 2]}\n") +
                            "tasks:\n  - {id: 1, goal: [2, 2]}\n",
                        {"same goal", "[0, 2]"}));
}

TEST_F(ScenarioTest, AnExplorationRunHasASensorRangeAndRobotsGoBackToTheirStarts) {
  const Scenario s = loadScenario(
      write("s.yaml", withRobots("  - {id: 1, start: [0, 2]}\n") + "explore: {sensor_range: 2}\n"));
  EXPECT_TRUE(s.explore.enabled);
  EXPECT_EQ(s.explore.sensor_range, 2);
  EXPECT_EQ(s.robots[0].goal, s.robots[0].start);
  EXPECT_EQ(loadScenario(write("t.yaml", withRobots("  - {id: 1, start: [0, 2]}\n") + "explore:\n"))
                .explore.sensor_range,
            4);
  EXPECT_FALSE(loadScenario(write("u.yaml", kBase)).explore.enabled);
  EXPECT_TRUE(yamlFails(withRobots("  - {id: 1, start: [0, 2]}\n") + "explore: {range: 2}\n",
                        {"s.yaml:8:", "unknown key", "sensor_range"}));
  EXPECT_TRUE(yamlFails(withRobots("  - {id: 1, start: [0, 2]}\n") + "explore: {sensor_range: 0}\n",
                        {"s.yaml:8:", "sensor_range"}));
  EXPECT_TRUE(yamlFails(
      withRobots("  - {id: 1, start: [0, 2]}\n") + "tasks:\n  - {id: 1, goal: [2, 2]}\nexplore:\n",
      {"'explore' or 'tasks'"}));
}

namespace team_scenarios {

// 9 x 5, open: a leader and three members.
const std::string kOpen =
    "map:\n  rows: [\".........\", \".........\", \".........\", \".........\", "
    "\".........\"]\n"
    "robots:\n"
    "  - {id: 1, start: [1, 2], goal: [7, 2]}\n"
    "  - {id: 2, start: [0, 1]}\n"
    "  - {id: 3, start: [0, 3]}\n"
    "  - {id: 4, start: [0, 2], goal: [2, 4]}\n";

TEST(TeamScenario, MembersWithoutGoalsEndInTheirSlotsAroundTheLeadersGoal) {
  const Scenario s = parseScenario(
      kOpen + "teams:\n  - {leader: 1, members: [2, 3, 4], route: [[4, 2]], sensor_range: 3}\n",
      "t.yaml");
  ASSERT_EQ(s.teams.size(), 1u);
  const TeamSpec& t = s.teams[0];
  EXPECT_EQ(t.leader, 1u);
  EXPECT_EQ(t.members, (std::vector<RobotId>{2, 3, 4}));
  EXPECT_EQ(t.formation, "wedge");
  EXPECT_EQ(t.offsets, (std::vector<std::pair<int, int>>{{-1, 1}, {-1, -1}, {-2, 2}}));
  EXPECT_EQ(t.sensor_range, 3);
  EXPECT_EQ(t.pace_ticks, 8);
  EXPECT_FALSE(t.follow_neighbours);
  // Arriving eastwards at (7, 2): one back and to the left (north) is (6, 1), to the right
  // (6, 3). Robot 4 keeps the goal it was given.
  EXPECT_EQ(s.robots[1].goal, (Point{6, 1}));
  EXPECT_EQ(s.robots[2].goal, (Point{6, 3}));
  EXPECT_EQ(s.robots[3].goal, (Point{2, 4}));
  EXPECT_EQ(s.teamOf(3), &s.teams[0]);
  EXPECT_EQ(s.teamOf(9), nullptr);
}

TEST(TeamScenario, ARobotInNoTeamIsAPlanningRobotBesideTheTeams) {
  const Scenario s = parseScenario(kOpen + "teams:\n  - {leader: 1, members: [2, 3]}\n", "t.yaml");
  EXPECT_EQ(s.teamOf(4), nullptr);
  EXPECT_EQ(s.robots[3].goal, (Point{2, 4}));
}

TEST(TeamScenario, CustomSlotsAndFollowingNeighbours) {
  const Scenario s = parseScenario(kOpen +
                                       "teams:\n  - leader: 1\n    members: [2, 3]\n"
                                       "    follow: neighbours\n    spacing: 2\n    pace_ticks: 0\n"
                                       "    formation: [[-2, 0], [-4, 0]]\n",
                                   "t.yaml");
  EXPECT_TRUE(s.teams[0].follow_neighbours);
  EXPECT_EQ(s.teams[0].pace_ticks, 0);
  EXPECT_EQ(s.teams[0].formation, "custom");
  EXPECT_EQ(s.robots[1].goal, (Point{5, 2}));
  EXPECT_EQ(s.robots[2].goal, (Point{3, 2}));
}

TEST(TeamScenario, BadTeamsAreOneLineErrors) {
  const auto bad = [&](const std::string& teams, std::initializer_list<std::string> parts) {
    return failsWith([&] { parseScenario(kOpen + "teams:\n" + teams, "t.yaml"); }, parts);
  };
  EXPECT_TRUE(bad("  - {leader: 9}\n", {"t.yaml:9", "no robot 9"}));
  EXPECT_TRUE(bad("  - {leader: 1, members: [2, 2]}\n", {"robot 2 is in two teams"}));
  EXPECT_TRUE(bad("  - {leader: 1, members: [1]}\n", {"robot 1 is in two teams"}));
  EXPECT_TRUE(bad("  - {leader: 2, members: [3]}\n", {"the leader, robot 2, needs a goal"}));
  EXPECT_TRUE(bad("  - {leader: 1, sensor_range: 1}\n", {"sensor_range", "[2, 64]"}));
  EXPECT_TRUE(
      bad("  - {leader: 1, members: [2], formation: diamond}\n", {"unknown formation 'diamond'"}));
  EXPECT_TRUE(bad("  - {leader: 1, members: [2, 3], formation: [[-1, 0]]}\n",
                  {"gives 1 slots for 2 members"}));
  EXPECT_TRUE(bad("  - {leader: 1, members: [2], formation: [[0, 0]]}\n", {"leader's own cell"}));
  EXPECT_TRUE(bad("  - {leader: 1, follow: boids}\n", {"'leader' or 'neighbours'"}));
  EXPECT_TRUE(bad("  - {leader: 1, route: [[20, 1]]}\n", {"outside the 9x5 map"}));
  EXPECT_TRUE(bad("  - {leader: 1, colour: red}\n", {"unknown key 'teams[0].colour'"}));
  // A robot in no team plans its own way: it needs a goal.
  EXPECT_TRUE(bad("  - {leader: 1, members: [2]}\n", {"robot 3 is in no team and needs a goal"}));
  EXPECT_TRUE(failsWith(
      [&] {
        parseScenario(kOpen + "teams:\n  - {leader: 1}\ncoordinator: {enabled: true}\n", "t.yaml");
      },
      {"teams do not mix with 'coordinator'"}));
}

TEST(TeamScenario, WithTasksAPlanningRobotMayParkWhereItStarts) {
  // Robots 2 and 3 do the tasks beside the team of robot 1 (and 4, which keeps its goal).
  const Scenario s = parseScenario(
      kOpen + "teams:\n  - {leader: 1, members: [4]}\ntasks:\n  - {id: 1, goal: [3, 3]}\n",
      "t.yaml");
  EXPECT_EQ(s.teamOf(2), nullptr);
  EXPECT_EQ(s.robots[1].goal, s.robots[1].start);
}

}  // namespace team_scenarios

}  // namespace
}  // namespace mrp
