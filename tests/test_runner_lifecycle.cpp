// The runner as a user and an attacker meet it: Ctrl-C stops every agent it started (no orphans,
// no shared-memory files), and a rogue participant's garbage is rejected.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>

#include "wait_for.hpp"

namespace {

namespace fs = std::filesystem;

std::set<std::string> shmFiles() {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator("/dev/shm"))
    names.insert(e.path().filename().string());
  return names;
}

/// Processes whose command line names this run's log folder (the runner's --log-dir, and the
/// run.json in it that every agent is started with).
int processesOfRun(const fs::path& logs) {
  int count = 0;
  const std::string needle = logs.string();
  for (const auto& e : fs::directory_iterator("/proc")) {
    std::ifstream in(e.path() / "cmdline");
    std::string cmd((std::istreambuf_iterator<char>(in)), {});
    if (cmd.find(needle) != std::string::npos) ++count;
  }
  return count;
}

TEST(RunnerLifecycle, InterruptStopsAllAgentsAndLeavesNoSharedMemory) {
  constexpr int kDomain = 66;
  const fs::path logs = fs::temp_directory_path() / ("mrp_interrupt_" + std::to_string(::getpid()));
  fs::remove_all(logs);
  const auto shm_before = shmFiles();
  const pid_t runner = ::fork();
  ASSERT_GE(runner, 0);
  if (runner == 0) {
    const std::string scenario = MRP_SOURCE_DIR "/scenarios/warehouse-demo.yaml";
    const std::string domain = std::to_string(kDomain);
    ::execl(MRP_RUN_EXE, MRP_RUN_EXE, scenario.c_str(), "--quiet", "--domain", domain.c_str(),
            "--log-dir", logs.c_str(), "--step-ms", "300", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until the robots are executing (a tick line in a log), then press Ctrl-C.
  const bool started = mrp_test::waitFor(
      [&] {
        std::ifstream in(logs / "robot-1.log");
        std::string line;
        while (std::getline(in, line)) {
          if (!line.empty() && line[0] != '#') return true;
        }
        return false;
      },
      std::chrono::seconds(120));
  EXPECT_TRUE(started);
  EXPECT_GT(processesOfRun(logs), 20);  // the runner and its 20 agents
  ::kill(runner, SIGINT);
  int status = 0;
  ASSERT_EQ(::waitpid(runner, &status, 0), runner);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_TRUE(
      mrp_test::waitFor([&] { return processesOfRun(logs) == 0; }, std::chrono::seconds(10)))
      << "agents left running after the runner exited";
  for (const auto& name : shmFiles()) {
    EXPECT_TRUE(shm_before.count(name)) << "left in /dev/shm: " << name;
  }
  fs::remove_all(logs);
}

TEST(RunnerLifecycle, RogueParticipantIsRejectedAndCannotCauseCollisions) {
  constexpr int kDomain = 68;
  const fs::path dir = fs::temp_directory_path() / ("mrp_rogue_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path logs = dir / "logs";
  const fs::path report = dir / "report.json";
  const std::string scenario = MRP_SOURCE_DIR "/scenarios/random-30.yaml";
  const std::string domain = std::to_string(kDomain);
  const pid_t runner = ::fork();
  ASSERT_GE(runner, 0);
  if (runner == 0) {
    ::execl(MRP_RUN_EXE, MRP_RUN_EXE, scenario.c_str(), "--agents", "8", "--quiet", "--domain",
            domain.c_str(), "--log-dir", logs.c_str(), "--report", report.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Join once the agents exist, and keep publishing garbage through planning and execution.
  EXPECT_TRUE(mrp_test::waitFor([&] { return fs::exists(logs / "robot-8.log"); },
                                std::chrono::seconds(60)));
  const pid_t rogue = ::fork();
  ASSERT_GE(rogue, 0);
  if (rogue == 0) {
    // The run's own settings: the rogue joins with the run's domain and fleet size.
    const std::string run_file = (logs / "run.json").string();
    ::execl(MRP_ROGUE_EXE, MRP_ROGUE_EXE, "--run", run_file.c_str(), "--seconds", "8",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(runner, &status, 0), runner);
  ::waitpid(rogue, nullptr, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);  // every robot arrived, no collision in the logs
  std::ifstream in(report);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("\"collisions\": 0"), std::string::npos);
  // Every kind of garbage was seen and rejected by some robot.
  std::string reasons;
  for (int id = 1; id <= 8; ++id) {
    std::ifstream summary(logs / ("robot-" + std::to_string(id) + ".summary.json"));
    reasons += std::string((std::istreambuf_iterator<char>(summary)), {});
  }
  // And the mrp/fleet samples whose key belies their content were dropped by some robot.
  std::int64_t belied = 0;
  for (int id = 1; id <= 8; ++id) {
    std::ifstream summary(logs / ("robot-" + std::to_string(id) + ".summary.json"));
    belied += nlohmann::json::parse(summary).value("fleet_mismatched_samples", std::int64_t{0});
  }
  EXPECT_GT(belied, 0);
  for (const char* reason :
       {"unknown robot id", "cell outside the map or blocked", "implausible first tick",
        "oversized plan", "forged own id", "implausible tick", "unknown robot id in dead list",
        "oversized dead cells"}) {
    EXPECT_NE(reasons.find(reason), std::string::npos) << reason;
  }
  fs::remove_all(dir);
}

}  // namespace
