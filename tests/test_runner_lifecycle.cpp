// Ctrl-C on mrp-run stops every agent it started (no orphans) and leaves no shared-memory files.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>

namespace {

namespace fs = std::filesystem;

std::set<std::string> shmFiles() {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator("/dev/shm"))
    names.insert(e.path().filename().string());
  return names;
}

/// Processes whose command line names this DDS domain (our agents and runner).
int processesOnDomain(int domain) {
  int count = 0;
  const std::string needle = std::string("--domain") + '\0' + std::to_string(domain) + '\0';
  for (const auto& e : fs::directory_iterator("/proc")) {
    std::ifstream in(e.path() / "cmdline");
    std::string cmd((std::istreambuf_iterator<char>(in)), {});
    if (cmd.find(needle) != std::string::npos) ++count;
  }
  return count;
}

template <class Pred>
bool waitFor(Pred pred, std::chrono::seconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // polling a condition
  }
  return true;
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
  const bool started = waitFor(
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
  EXPECT_GT(processesOnDomain(kDomain), 20);  // the runner and its 20 agents
  ::kill(runner, SIGINT);
  int status = 0;
  ASSERT_EQ(::waitpid(runner, &status, 0), runner);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_TRUE(waitFor([&] { return processesOnDomain(kDomain) == 0; }, std::chrono::seconds(10)))
      << "agents left running after the runner exited";
  for (const auto& name : shmFiles()) {
    EXPECT_TRUE(shm_before.count(name)) << "left in /dev/shm: " << name;
  }
  fs::remove_all(logs);
}

}  // namespace
