// The run's network (docs/networking.md) in multi-process runs: a Fast DDS XML profile really
// applies; fleets discover each other through a Discovery Server, the runner's own or the one
// ROS_DISCOVERY_SERVER names; and on test hosts (one network namespace per process, as root)
// by multicast across a virtual LAN, with kernel loss, partitions, link cuts and host crashes.
#include <signal.h>
#include <unistd.h>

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

  /// A run of 8 robots with `run_args`, while mrp-rogue publishes garbage on the same domain
  /// (with `rogue_env` and `rogue_args`) from the last robot's log on; returns once the rogue
  /// has left too, so that it cannot meet the next run.
  mrp_test::RunResult runBesideARogue(int domain, const std::string& rogue_env,
                                      const std::string& rogue_args, const std::string& run_args) {
    const fs::path logs = dir_ / "logs";
    const fs::path rogue_done = dir_ / "rogue.done";
    fs::remove_all(logs);
    fs::remove(rogue_done);
    const std::string rogue = "(while [ ! -e " + (logs / "robot-8.log").string() +
                              " ]; do sleep 0.05; done; " + rogue_env +
                              " " MRP_ROGUE_EXE " --scenario " MRP_SOURCE_DIR
                              "/scenarios/random-30.yaml --fleet 8 --seconds 8 --domain " +
                              std::to_string(domain) + " " + rogue_args + " > " +
                              (dir_ / "rogue.txt").string() + " 2>&1; touch " +
                              rogue_done.string() + ") &";
    EXPECT_EQ(std::system(rogue.c_str()), 0);
    auto result = run("random-30.yaml", domain, "--agents 8 " + run_args);
    EXPECT_TRUE(mrp_test::waitFor([&] { return fs::exists(rogue_done); }, std::chrono::seconds(30)))
        << "mrp-rogue did not end";
    return result;
  }
  /// The same with the profile that puts every publisher and subscriber in the DDS partition
  /// "blue".
  mrp_test::RunResult runBlueBesideARogue(int domain, const std::string& rogue_env) {
    return runBesideARogue(domain, rogue_env, "",
                           "--dds-profile " MRP_SOURCE_DIR "/tests/data/partition-blue.xml");
  }
};

TEST_F(Network, AnXmlProfileTakesEffect) {
  // mrp sets no partition, so the profile's stands: a participant without the profile is not
  // matched, and nothing it sends reaches the fleet.
  const auto apart = runBlueBesideARogue(92, "");
  ASSERT_EQ(apart.exit_code, 0) << apart.report.dump(2);
  EXPECT_EQ(apart.report["network"]["profile"], MRP_SOURCE_DIR "/tests/data/partition-blue.xml");
  EXPECT_EQ(collisionsInLogs(scenario("random-30.yaml", 8), apart.log_dir), 0u);
  EXPECT_EQ(rejected(apart), 0);
  // The same rogue with the profile (through Fast DDS's own variable) is heard and rejected.
  const auto heard = runBlueBesideARogue(
      92, "FASTRTPS_DEFAULT_PROFILES_FILE=" MRP_SOURCE_DIR "/tests/data/partition-blue.xml");
  ASSERT_EQ(heard.exit_code, 0) << heard.report.dump(2);
  EXPECT_GT(rejected(heard), 0);
}

TEST_F(Network, AnotherFleetOnTheSameDomainIsCountedAndKeptApart) {
  // Garbage from a participant of fleet ward-b reaches no robot of fleet ward-a (the fleets'
  // partitions differ); the runner and every robot count it as a participant of another fleet.
  const auto apart = runBesideARogue(100, "", "--fleet-name ward-b", "--fleet-name ward-a");
  ASSERT_EQ(apart.exit_code, 0) << apart.report.dump(2);
  EXPECT_EQ(apart.report["network"]["fleet_name"], "ward-a");
  EXPECT_GE(apart.report["foreign_participants"].get<int>(), 1);
  for (int id = 1; id <= 8; ++id)
    EXPECT_GE(summaryOf(apart.log_dir, id)["foreign_participants"].get<int>(), 1) << id;
  EXPECT_EQ(rejected(apart), 0);
  EXPECT_EQ(collisionsInLogs(scenario("random-30.yaml", 8), apart.log_dir), 0u);
  // The same participant in fleet ward-a is matched, and its garbage heard and rejected.
  const auto heard = runBesideARogue(100, "", "--fleet-name ward-a", "--fleet-name ward-a");
  ASSERT_EQ(heard.exit_code, 0) << heard.report.dump(2);
  EXPECT_EQ(heard.report["foreign_participants"], 0);
  EXPECT_GT(rejected(heard), 0);
}

TEST_F(Network, AFleetFindsItselfThroughTheDiscoveryServerItStarts) {
  const auto r = run("random-30.yaml", 94, "--agents 10 --start-discovery-server");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["network"]["discovery"], "server");
  EXPECT_EQ(r.report["network"]["servers"][0], "127.0.0.1:11906");  // 11811 + 1 + domain
  // A run the runner launches without a fleet name gets one of its own.
  EXPECT_EQ(r.report["network"]["fleet_name"].get<std::string>().rfind("run-", 0), 0u);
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
  const auto r = run("random-30.yaml", 97, "--agents 10");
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

/// Runs on test hosts: each process in a network namespace of its own (root only).
class TestHosts : public Network {
 protected:
  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "test hosts need root (CI runs as root)";
    Network::SetUp();
  }
  /// The kernel of every robot host counted traffic of its own: nothing went through loopback.
  static void expectEveryHostSentAndReceived(const mrp_test::RunResult& r, std::size_t robots) {
    const auto& udp = r.report["test_hosts"]["udp"];
    ASSERT_EQ(udp.size(), robots) << r.report["test_hosts"].dump();
    for (const auto& [robot, counters] : udp.items()) {
      EXPECT_GT(counters["OutDatagrams"].get<long long>(), 0) << "robot " << robot;
      EXPECT_GT(counters["InDatagrams"].get<long long>(), 0) << "robot " << robot;
    }
  }
  static long long droppedByKernels(const mrp_test::RunResult& r) {
    long long dropped = 0;
    for (const auto& [robot, counters] : r.report["test_hosts"]["udp"].items())
      dropped += counters["nft_dropped"].get<long long>();
    return dropped;
  }
  static std::vector<std::string> namespacesOf(int domain) {
    std::vector<std::string> names;
    std::error_code ec;
    const std::string prefix = "mrp" + std::to_string(domain) + "-";
    for (const auto& e : fs::directory_iterator("/run/netns", ec))
      if (e.path().filename().string().rfind(prefix, 0) == 0)
        names.push_back(e.path().filename().string());
    return names;
  }
};

TEST_F(TestHosts, TenRobotsFindEachOtherByMulticastAcrossTheLan) {
  const auto r = run("random-30.yaml", 98, "--agents 10 --hosts netns");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["network"]["discovery"], "multicast");
  EXPECT_EQ(r.report["network"]["hosts"], "netns");
  expectEveryHostSentAndReceived(r, 10);
  const auto s = scenario("random-30.yaml", 10);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
  expectSameCostsAsInProcess(s, r.report);
  EXPECT_TRUE(namespacesOf(98).empty()) << "the run left its namespaces behind";
}

TEST_F(TestHosts, EveryoneArrivesThroughTwentyPercentKernelLoss) {
  const auto r = run("random-30.yaml", 99, "--agents 10 --hosts netns --loss 0.2");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["arrived"], 10);
  EXPECT_GT(droppedByKernels(r), 1000);  // the kernels dropped them, not Fast DDS
  for (int id = 1; id <= 10; ++id)
    EXPECT_EQ(summaryOf(r.log_dir, id)["rtps_messages_dropped"], 0) << "robot " << id;
  EXPECT_EQ(collisionsInLogs(scenario("random-30.yaml", 10), r.log_dir), 0u);
}

TEST_F(TestHosts, APartitionBetweenHostAddressesHealsAndEveryoneArrives) {
  const auto r =
      run("random-30.yaml", 123, "--agents 10 --hosts netns --partition 1,2,3,4,5/6,7,8,9,10:3:15");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["test_hosts"]["rule_changes"], 20);  // each host cut off, then restored
  EXPECT_GT(droppedByKernels(r), 0);
  // Each side took the other for dead while apart, and heard it again after the heal.
  int revived = 0;
  for (int id = 1; id <= 10; ++id)
    revived += summaryOf(r.log_dir, id)["revived_peers"].get<int>();
  EXPECT_GT(revived, 0);
  EXPECT_EQ(collisionsInLogs(scenario("random-30.yaml", 10), r.log_dir), 0u);
}

TEST_F(TestHosts, AHostCrashAndACutLinkLeaveTheOthersArriving) {
  const auto r =
      run("random-30.yaml", 124, "--agents 10 --hosts netns --kill 5:6 --link-cut 3:2:12");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["killed"], 1);
  EXPECT_EQ(r.report["arrived"], 9);
  EXPECT_EQ(r.report["test_hosts"]["link_changes"], 2);  // down at tick 2, up at tick 12
  EXPECT_EQ(collisionsInLogs(scenario("random-30.yaml", 10), r.log_dir, /*all_arrive=*/false), 0u);
}

TEST_F(TestHosts, ADiscoveryServerOnAHostOfItsOwn) {
  const auto r = run("random-30.yaml", 125, "--agents 10 --hosts netns --start-discovery-server");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_EQ(r.report["network"]["servers"][0], "10.201.125.3:11937");
  const auto s = scenario("random-30.yaml", 10);
  EXPECT_EQ(collisionsInLogs(s, r.log_dir), 0u);
  expectSameCostsAsInProcess(s, r.report);
}

TEST_F(TestHosts, WhatACrashedRunnerLeftIsRemovedAtTheNextStart) {
  const std::string logs = (dir_ / "crashed").string();
  const std::string crashed = "(" MRP_RUN_EXE " " MRP_SOURCE_DIR
                              "/scenarios/random-30.yaml --agents 4 --hosts netns --quiet "
                              "--domain 126 --log-dir " +
                              logs + " > /dev/null 2>&1 & echo $!)";
  FILE* pipe = ::popen(crashed.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  int pid = 0;
  ASSERT_EQ(std::fscanf(pipe, "%d", &pid), 1);
  ::pclose(pipe);
  // Crash it once its agents run on their hosts.
  for (int polls = 0; !fs::exists(fs::path(logs) / "robot-4.log"); ++polls) {
    ASSERT_LT(polls, 1200) << "the first run never launched its agents";
    ::usleep(50000);  // polling a condition
  }
  ::kill(pid, SIGKILL);
  EXPECT_EQ(namespacesOf(126).size(), 8u);  // 4 robots, runner, coordinator, server, the LAN
  const auto r = run("random-30.yaml", 126, "--agents 2 --hosts netns");
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2);
  EXPECT_TRUE(namespacesOf(126).empty());
}

}  // namespace
