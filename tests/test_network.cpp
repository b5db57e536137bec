// The run's network (docs/networking.md) in multi-process runs: a Fast DDS XML profile really
// applies, and fleets discover each other through a Discovery Server, the runner's own or the
// one ROS_DISCOVERY_SERVER names.
#include <signal.h>

#include <fstream>
#include <sstream>
#include <string>

#include "multi_process.hpp"

namespace {

namespace fs = std::filesystem;

class Network : public mrp_test::MultiProcess {
 protected:
  /// Samples the runner and the robots rejected in a run.
  static std::int64_t rejected(const mrp_test::RunResult& r) {
    std::int64_t total = r.report.value("runner_rejected_samples", std::int64_t{0});
    for (int id = 1; id <= 8; ++id)
      total += summaryOf(r.log_dir, id).value("rejected_samples", std::int64_t{0});
    return total;
  }

  /// A run of 8 robots with the profile that puts every publisher and subscriber in the DDS
  /// partition "blue", while mrp-rogue publishes garbage on the same domain, with `rogue_env`.
  mrp_test::RunResult runBesideARogue(int domain, const std::string& rogue_env) {
    const fs::path logs = dir_ / "logs";
    fs::remove_all(logs);
    const std::string rogue = "(while [ ! -e " + (logs / "robot-8.log").string() +
                              " ]; do sleep 0.05; done; " + rogue_env +
                              " " MRP_ROGUE_EXE " --scenario " MRP_SOURCE_DIR
                              "/scenarios/random-30.yaml --fleet 8 --seconds 8 --domain " +
                              std::to_string(domain) + " > " + (dir_ / "rogue.txt").string() +
                              " 2>&1) &";
    EXPECT_EQ(std::system(rogue.c_str()), 0);
    return run("random-30.yaml", domain,
               "--agents 8 --dds-profile " MRP_SOURCE_DIR "/tests/data/partition-blue.xml");
  }
};

TEST_F(Network, AnXmlProfileTakesEffect) {
  // mrp sets no partition, so the profile's stands: a participant without the profile is not
  // matched, and nothing it sends reaches the fleet.
  const auto apart = runBesideARogue(92, "");
  ASSERT_EQ(apart.exit_code, 0) << apart.report.dump(2);
  EXPECT_EQ(apart.report["network"]["profile"], MRP_SOURCE_DIR "/tests/data/partition-blue.xml");
  EXPECT_EQ(collisionsInLogs(scenario("random-30.yaml", 8), apart.log_dir), 0u);
  EXPECT_EQ(rejected(apart), 0);
  // The same rogue with the profile (through Fast DDS's own variable) is heard and rejected.
  const auto heard = runBesideARogue(
      92, "FASTRTPS_DEFAULT_PROFILES_FILE=" MRP_SOURCE_DIR "/tests/data/partition-blue.xml");
  ASSERT_EQ(heard.exit_code, 0) << heard.report.dump(2);
  EXPECT_GT(rejected(heard), 0);
}

TEST_F(Network, AFleetFindsItselfThroughTheDiscoveryServerItStarts) {
  const auto r = run("random-30.yaml", 94, "--agents 10 --start-discovery-server");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["network"]["discovery"], "server");
  EXPECT_EQ(r.report["network"]["servers"][0], "127.0.0.1:11906");  // 11811 + 1 + domain
  const auto s = scenario("random-30.yaml", 10);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
  expectSameCostsAsInProcess(s, r.report);
}

TEST_F(Network, RosDiscoveryServerNamesTheServerAndTheRunSaysSo) {
  // A server the user started, on a port of this test's own.
  const std::string server = "fast-discovery-server -i 0 -l 127.0.0.1 -p 11896 > " +
                             (dir_ / "server.txt").string() + " 2>&1 & echo $!";
  FILE* pipe = ::popen(server.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  int pid = 0;
  ASSERT_EQ(std::fscanf(pipe, "%d", &pid), 1);
  ::pclose(pipe);
  env_ = "ROS_DISCOVERY_SERVER=127.0.0.1:11896 ";
  const auto r = run("random-30.yaml", 96, "--agents 10");
  ::kill(pid, SIGKILL);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["network"]["discovery"], "server");
  EXPECT_EQ(r.report["network"]["servers_from"], "ROS_DISCOVERY_SERVER");
  std::ifstream out(dir_ / "out.txt");
  std::stringstream text;
  text << out.rdbuf();
  EXPECT_NE(
      text.str().find("network  Discovery Server 127.0.0.1:11896 (from ROS_DISCOVERY_SERVER)"),
      std::string::npos)
      << text.str();
  const auto s = scenario("random-30.yaml", 10);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
  expectSameCostsAsInProcess(s, r.report);
}

}  // namespace
