// The fixture of multi-process tests: runs mrp-run in a folder of the test's own (kept when the
// test fails), reads its report, and checks the executed logs independently of the runner.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mrp/fleet_view.hpp"
#include "mrp/prioritized_planner.hpp"
#include "mrp/scenario.hpp"
#include "mrp/trajectory_log.hpp"
#include "mrp/validator.hpp"
#include "wait_for.hpp"

namespace mrp_test {

namespace fs = std::filesystem;

struct RunResult {
  int exit_code = -1;
  nlohmann::json report;
  fs::path log_dir;
};

class MultiProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("mrp_it_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);  // keep the logs of a failed run to look at
  }

  RunResult run(const std::string& scenario, int domain, const std::string& extra = "") {
    RunResult r;
    r.log_dir = dir_ / "logs";
    const fs::path report = dir_ / "report.json";
    const std::string cmd = env_ + std::string(MRP_RUN_EXE) + " " MRP_SOURCE_DIR "/scenarios/" +
                            scenario + " --quiet --domain " + std::to_string(domain) +
                            " --report " + report.string() + " --log-dir " + r.log_dir.string() +
                            " " + extra + " > " + (dir_ / "out.txt").string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(report);
    if (in) r.report = nlohmann::json::parse(in);
    return r;
  }

  /// The ground truth: read every robot's trajectory log and look for conflicts ourselves
  /// (a killed robot stays in its last logged cell for ever). With `all_arrive`, every robot
  /// must also end at its goal.
  /// The summary file of robot `id` of a run.
  static nlohmann::json summaryOf(const fs::path& log_dir, int id) {
    std::ifstream in(log_dir / ("robot-" + std::to_string(id) + ".summary.json"));
    return nlohmann::json::parse(in);
  }

  static std::size_t collisionsInLogs(const mrp::Scenario& scenario, const fs::path& log_dir,
                                      bool all_arrive = true) {
    std::vector<mrp::TrajectoryLog> logs;
    int horizon = 0;
    for (const auto& r : scenario.robots) {
      logs.push_back(mrp::readTrajectoryLog(log_dir / ("robot-" + std::to_string(r.id) + ".log")));
      EXPECT_FALSE(logs.back().entries.empty()) << "robot " << r.id << " logged nothing";
      if (!logs.back().entries.empty())
        horizon = std::max(horizon, logs.back().entries.back().tick);
    }
    std::vector<mrp::Path> paths;
    for (const auto& log : logs)
      paths.push_back(mrp::executedPath(log, horizon));
    for (std::size_t i = 0; all_arrive && i < paths.size(); ++i) {
      EXPECT_EQ(paths[i].back(), scenario.grid.cellOf(scenario.robots[i].goal))
          << "robot " << scenario.robots[i].id;
    }
    return mrp::findConflicts(paths, scenario.grid.size()).size();
  }

  /// A fault-free run of the first `agents` robots (0: all): everyone arrives, no collision,
  /// and the costs of in-process prioritized planning.
  void expectFaultFreeRun(const std::string& name, int domain, std::size_t agents) {
    const auto r = run(name, domain, agents > 0 ? "--agents " + std::to_string(agents) : "");
    ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
    const auto s = scenario(name, agents);
    EXPECT_EQ(r.report["arrived"], s.robots.size());
    EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
    expectSameCostsAsInProcess(s, r.report);
  }

  /// Fault-free decentralized planning converges to the in-process prioritized plan.
  static void expectSameCostsAsInProcess(const mrp::Scenario& scenario,
                                         const nlohmann::json& report) {
    const mrp::Instance instance = scenario.instance();
    mrp::DistanceCache distances(instance.grid);
    mrp::PrioritizedOptions options;
    options.order = scenario.planner.order;
    options.avoid_lower_priority_starts = scenario.planner.avoid_lower_priority_starts;
    const auto reference = mrp::planPrioritized(instance, distances, options);
    ASSERT_TRUE(reference.solved());
    EXPECT_EQ(report["planned_sum_of_costs"], reference.sum_of_costs);
    for (std::size_t i = 0; i < instance.agents.size(); ++i) {
      EXPECT_EQ(report["robots"][i]["planned_arrival_tick"], mrp::pathCost(reference.paths[i]))
          << "robot " << instance.agents[i].id;
    }
  }

  static mrp::Scenario scenario(const std::string& name, std::size_t agents = 0) {
    mrp::Scenario s = mrp::loadScenario(MRP_SOURCE_DIR "/scenarios/" + name);
    s.keepFirstRobots(agents);
    return s;
  }

  /// An exploration run's maps, checked here against the true map from the robots' own
  /// summaries: no survivor believes a cell wrongly, and each knows at least `known` free cells.
  static void expectTrueMaps(const mrp::Scenario& s, const RunResult& r, int known) {
    ASSERT_TRUE(r.report.contains("exploration")) << r.report.dump(2);
    EXPECT_TRUE(r.report["exploration"]["complete_and_correct"].get<bool>());
    EXPECT_GE(r.report["exploration"]["explored_tick"].get<int>(), 0);
    int survivors = 0;
    for (const auto& robot : s.robots) {
      std::ifstream in(r.log_dir / ("robot-" + std::to_string(robot.id) + ".summary.json"));
      if (!in) continue;  // killed
      ++survivors;
      const auto rows = nlohmann::json::parse(in)["explore"]["belief"];
      ASSERT_EQ(rows.size(), static_cast<std::size_t>(s.grid.height()));
      int free_known = 0;
      for (int y = 0; y < s.grid.height(); ++y) {
        const std::string row = rows[static_cast<std::size_t>(y)];
        for (int x = 0; x < s.grid.width(); ++x) {
          const char ch = row[static_cast<std::size_t>(x)];
          const bool free = s.grid.passable(mrp::Point{x, y});
          if (ch != '?') {
            EXPECT_EQ(ch == '.', free) << "robot " << robot.id << " at " << x << "," << y;
          }
          free_known += ch == '.' ? 1 : 0;
        }
      }
      EXPECT_GE(free_known, known) << "robot " << robot.id;
    }
    EXPECT_GT(survivors, 0);
  }

  fs::path dir_;
  /// Put before the command, e.g. "ROS_DISCOVERY_SERVER=127.0.0.1:11811 ".
  std::string env_;
};

}  // namespace mrp_test
