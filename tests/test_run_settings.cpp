// The run's settings (mrp::RunSettings): resolved once from the scenario and the command line,
// written to run.json and read back by every process; a bad file is a one-line InputError.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "mrp/input_error.hpp"
#include "mrp/run_settings.hpp"

namespace {

namespace fs = std::filesystem;

mrp::Scenario threeRobots(const std::string& extra = "") {
  return mrp::parseScenario(
      "map:\n  rows: [\"......\", \"......\"]\nstep_ms: 250\nseed: 7\n"
      "robots:\n  - {id: 1, start: [0, 0], goal: [5, 0]}\n"
      "  - {id: 2, start: [0, 1], goal: [5, 1]}\n"
      "  - {id: 3, start: [2, 0], goal: [3, 1], launch_tick: 4}\n" +
          extra,
      "three.yaml");
}

TEST(RunSettings, TheScenariosOwnSettingsWithoutOverrides) {
  const auto s = mrp::resolveRunSettings(
      threeRobots("faults:\n  loss:\n    - {probability: 0.1}\n"
                  "    - {probability: 0.3, robots: [2]}\n"
                  "  partition:\n    - {groups: [[1], [2, 3]], from_tick: 2, to_tick: 9}\n"
                  "coordinator: {enabled: true, collect_ms: 100, deadline_ms: 200}\n"),
      {});
  EXPECT_TRUE(s.scenario_file.is_absolute());
  EXPECT_EQ(s.step_ms, 250);
  EXPECT_EQ(s.seed, 7u);
  ASSERT_EQ(s.robots.size(), 3u);
  // The last loss entry naming a robot wins; one without robots applies to all.
  EXPECT_EQ(s.robots[0].loss, 0.1);
  EXPECT_EQ(s.robots[1].loss, 0.3);
  EXPECT_EQ(s.robots[2].loss, 0.1);
  EXPECT_EQ(s.link_loss, 0.3);
  EXPECT_NE(s.robots[0].loss_seed, s.robots[1].loss_seed);
  EXPECT_FALSE(s.robots[0].join_late);
  EXPECT_TRUE(s.robots[2].join_late);
  ASSERT_EQ(s.partitions.size(), 1u);
  EXPECT_EQ(s.partitions[0].to_tick, 9);
  EXPECT_TRUE(s.coordinator.enabled);
  EXPECT_EQ(s.coordinator.wait_ms, 100 + 200 + 2000 + 40 * 3);
}

TEST(RunSettings, OverridesReplaceTheScenariosAndAddPartitions) {
  mrp::RunOverrides o;
  o.fleet = 2;
  o.step_ms = 100;
  o.seed = 3;
  o.loss = 0.2;
  o.partitions = {"1/2:0:5"};
  o.coordinator_stall_ms = 500;
  o.coordinator = true;
  o.domain = 42;
  o.log_dir = "logs";
  o.max_ticks = 77;
  const auto s = mrp::resolveRunSettings(
      threeRobots("faults:\n  partition:\n    - {groups: [[1], [2]], from_tick: 7, to_tick: 8}\n"),
      o);
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.step_ms, 100);
  EXPECT_EQ(s.seed, 3u);
  EXPECT_EQ(s.robots[0].loss, 0.2);
  EXPECT_EQ(s.robots[1].loss, 0.2);
  EXPECT_EQ(s.robots[0].loss_seed, 3u * 1000003u + 1u);
  EXPECT_EQ(s.partitions.size(), 2u);
  EXPECT_TRUE(s.coordinator.enabled);
  EXPECT_EQ(s.coordinator.stall_ms, 500);
  EXPECT_EQ(s.coordinator.wait_ms, 2000 + 5000 + 500 + 2000 + 40 * 2);
  EXPECT_EQ(s.domain, 42);
  EXPECT_EQ(s.log_dir, fs::absolute("logs"));
  EXPECT_EQ(s.max_ticks, 77);
  // A partition naming a robot outside the fleet is bad input.
  o.partitions = {"1/3:0:5"};
  EXPECT_THROW(mrp::resolveRunSettings(threeRobots(), o), mrp::InputError);
}

TEST(RunSettings, EveryProcessDerivesTheSameScenarioView) {
  mrp::RunOverrides o;
  o.fleet = 2;
  o.step_ms = 100;
  o.seed = 9;
  o.partitions = {"1/2:0:5"};
  const auto settings = mrp::resolveRunSettings(threeRobots(), o);
  mrp::Scenario view = threeRobots();
  mrp::applyRunSettings(settings, view);
  EXPECT_EQ(view.robots.size(), 2u);
  EXPECT_EQ(view.step_ms, 100);
  EXPECT_EQ(view.seed, 9u);
  ASSERT_EQ(view.faults.partitions.size(), 1u);
  EXPECT_EQ(view.faults.partitions[0].groups, (std::vector<std::vector<mrp::RobotId>>{{1}, {2}}));
  // Settings of another fleet do not apply.
  auto other = settings;
  other.robots[1].id = 3;
  mrp::Scenario s = threeRobots();
  EXPECT_THROW(mrp::applyRunSettings(other, s), mrp::InputError);
  EXPECT_THROW(settings.robot(3), mrp::InputError);
  EXPECT_EQ(settings.robot(2).id, 2u);
}

TEST(RunSettings, JsonRoundTripKeepsEveryField) {
  mrp::RunOverrides o;
  o.loss = 0.25;
  o.partitions = {"1,2/3:1:4"};
  o.stuck_links = {"3:1:6"};
  o.coordinator = true;
  o.domain = 5;
  o.log_dir = "/tmp/x";
  auto s = mrp::resolveRunSettings(threeRobots(), o);
  s.patience_ticks = 3;
  s.comm_off = true;  // resolved only for team scenarios; any run file may say it
  s.network.discovery = mrp::Discovery::Server;
  s.network.servers = {"", "10.0.0.9:11811"};
  s.network.servers_from = "ROS_DISCOVERY_SERVER";
  s.network.interfaces = {"10.0.0.5"};
  s.network.profile = "/etc/mrp/fastdds.xml";
  s.network.fleet_name = "ward-3";
  const auto back = mrp::runSettingsFromJson(mrp::toJson(s), "run.json");
  EXPECT_EQ(mrp::toJson(back), mrp::toJson(s));
  EXPECT_EQ(back.robots, s.robots);
  EXPECT_EQ(back.coordinator, s.coordinator);
  EXPECT_EQ(back.patience_ticks, 3);
  EXPECT_TRUE(back.comm_off);
  EXPECT_EQ(back.partitions[0].groups, s.partitions[0].groups);
  EXPECT_EQ(back.network, s.network);
}

TEST(RunSettings, AStuckLinkIsTheReceiversAndNamesTwoRobotsOfTheRun) {
  mrp::RunOverrides o;
  o.fleet = 2;
  o.stuck_links = {"2:1:5", "1:2:7:all"};
  const auto s = mrp::resolveRunSettings(threeRobots(), o);
  ASSERT_EQ(s.robots[0].stuck_links.size(), 1u);
  EXPECT_EQ(s.robots[0].stuck_links[0], (mrp::RobotSettings::StuckLink{2, 5, false}));
  ASSERT_EQ(s.robots[1].stuck_links.size(), 1u);
  EXPECT_EQ(s.robots[1].stuck_links[0], (mrp::RobotSettings::StuckLink{1, 7, true}));
  // Robot 3 is not in a fleet of 2; a robot cannot stick to itself; the tick is required.
  for (const std::string bad :
       {"3:1:5", "1:1:5", "1:2", "1:2:-1", "1:2:5x", "a:2:5", "1:2:5:al", "1:2:5:all:"}) {
    o.stuck_links = {bad};
    try {
      mrp::resolveRunSettings(threeRobots(), o);
      ADD_FAILURE() << bad;
    } catch (const mrp::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--stuck-link"), std::string::npos) << e.what();
    }
  }
}

/// The message of the InputError reading `json` throws ("" if none).
std::string problem(const nlohmann::json& json) {
  try {
    mrp::runSettingsFromJson(json, "run.json");
  } catch (const mrp::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunSettings, BadFieldsAreOneLineErrorsNamingTheFileAndKey) {
  mrp::RunOverrides o;
  o.log_dir = "/tmp/x";
  const nlohmann::json good = mrp::toJson(mrp::resolveRunSettings(threeRobots(), o));
  ASSERT_EQ(problem(good), "");
  const auto with = [&](const auto& change) {
    nlohmann::json j = good;
    change(j);
    return problem(j);
  };
  EXPECT_NE(with([](auto& j) { j.erase("step_ms"); }).find("'step_ms'"), std::string::npos);
  EXPECT_NE(with([](auto& j) { j["step_ms"] = "200"; }).find("'step_ms'"), std::string::npos);
  EXPECT_NE(with([](auto& j) { j["step_ms"] = 0; }).find("'step_ms'"), std::string::npos);
  EXPECT_NE(with([](auto& j) { j["stepms"] = 1; }).find("unknown key 'stepms'"), std::string::npos);
  EXPECT_NE(with([](auto& j) { j["domain"] = 300; }).find("'domain'"), std::string::npos);
  EXPECT_NE(with([](auto& j) { j["scenario"] = "rel.yaml"; }).find("absolute"), std::string::npos);
  EXPECT_NE(with([](auto& j) { j["robots"][0]["loss"] = 1.5; }).find("robot 1 'loss'"),
            std::string::npos);
  EXPECT_NE(with([](auto& j) { j["robots"][1]["id"] = 1; }).find("listed twice"),
            std::string::npos);
  EXPECT_NE(with([](auto& j) { j["robots"] = nlohmann::json::array(); }).find("empty"),
            std::string::npos);
  EXPECT_NE(with([](auto& j) { j["robots"][0]["loss"] = 0.5; }).find("'link_loss'"),
            std::string::npos);
  EXPECT_NE(with([](auto& j) {
              j["partitions"] = nlohmann::json::parse(
                  R"([{"groups": [[1], [9]], "from_tick": 0, "to_tick": 1}])");
            }).find("robot 9"),
            std::string::npos);
  EXPECT_NE(with([](auto& j) { j["coordinator"].erase("wait_ms"); }).find("coordinator"),
            std::string::npos);
  for (const std::string& message : {with([](auto& j) { j.erase("seed"); }), problem(42)}) {
    EXPECT_EQ(message.rfind("run.json: ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(RunSettings, SavedFileLoadsBackAndABrokenOneIsAnInputError) {
  const fs::path dir =
      fs::temp_directory_path() / ("mrp_run_settings_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  mrp::RunOverrides o;
  o.log_dir = dir;
  const auto s = mrp::resolveRunSettings(threeRobots(), o);
  mrp::saveRunSettings(s, dir / "run.json");
  EXPECT_EQ(mrp::toJson(mrp::loadRunSettings(dir / "run.json")), mrp::toJson(s));
  std::ofstream(dir / "broken.json") << "{\"step_ms\": ";
  EXPECT_THROW(mrp::loadRunSettings(dir / "broken.json"), mrp::InputError);
  EXPECT_THROW(mrp::loadRunSettings(dir / "missing.json"), mrp::InputError);
  fs::remove_all(dir);
}

}  // namespace
