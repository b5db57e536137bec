// Test hosts' plan and rules (runner/test_hosts.hpp): names and addresses on the LAN, the
// nftables rules of a robot host (checked by nft itself where it runs), and which namespaces a
// new run may remove.
#include "../runner/test_hosts.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "../runner/launcher.hpp"

namespace {

using mrp::runner::HostPlan;
using mrp::runner::HostRole;

TEST(TestHostsPlan, EveryHostHasANamespaceAndAnAddressOfItsOwnOnTheDomainsLan) {
  const HostPlan plan{42, {7, 3, 12}};
  EXPECT_EQ(plan.namespaceOf(mrp::RobotId{3}), "mrp42-r3");
  EXPECT_EQ(plan.addressOf(mrp::RobotId{7}), "10.201.42.10");  // by fleet index
  EXPECT_EQ(plan.addressOf(mrp::RobotId{12}), "10.201.42.12");
  EXPECT_EQ(plan.addressOf(HostRole::Runner), "10.201.42.1");
  EXPECT_EQ(plan.addressOf(HostRole::DiscoveryServer), "10.201.42.3");
  EXPECT_EQ(plan.namespaceOf(HostRole::Coordinator), "mrp42-coordinator");
  EXPECT_THROW(plan.addressOf(mrp::RobotId{99}), std::invalid_argument);
  auto names = plan.hostNamespaces();
  EXPECT_EQ(names.size(), 6u);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
}

TEST(TestHostsRules, LossDropsOutgoingUdpAndAPartitionCutsBothDirections) {
  const std::string both = mrp::runner::hostRules(0.2, {"10.201.1.11", "10.201.1.12"});
  EXPECT_NE(both.find("meta l4proto udp numgen random mod 1000000 < 200000 counter drop"),
            std::string::npos)
      << both;
  EXPECT_NE(both.find("ip daddr { 10.201.1.11, 10.201.1.12 } counter drop"), std::string::npos);
  EXPECT_NE(both.find("ip saddr { 10.201.1.11, 10.201.1.12 } counter drop"), std::string::npos);
  const std::string none = mrp::runner::hostRules(0.0, {});
  EXPECT_EQ(none.find("drop"), std::string::npos) << none;
  // nft checks the syntax without applying anything (it needs CAP_NET_ADMIN for that).
  if (::geteuid() != 0 || std::system("command -v nft > /dev/null") != 0)
    GTEST_SKIP() << "nft -c needs nft and root";
  const std::string file = ::testing::TempDir() + "/mrp-rules.nft";
  std::ofstream(file) << both;
  EXPECT_EQ(std::system(("nft -c -f " + file).c_str()), 0) << both;
}

TEST(TestHostsCleanup, OnlyNamespacesOfRunsThatAreGoneAreStale) {
  constexpr int kHeld = 231, kOwn = 230, kFree = 229;
  const int fd = ::open(mrp::runner::domainLockPath(kHeld).c_str(), O_CREAT | O_RDWR, 0666);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0) << "another run holds domain " << kHeld;
  std::remove(mrp::runner::domainLockPath(kFree).c_str());
  const std::vector<std::string> names = {"mrp231-lan", "mrp230-r1", "mrp229-runner",
                                          "other",      "mrpx-lan",  "mrp230"};
  const auto stale = mrp::runner::staleNamespaces(names, kOwn);
  EXPECT_EQ(stale, (std::vector<std::string>{"mrp230-r1", "mrp229-runner"}));
  ::close(fd);  // the run holding 231 ends
  EXPECT_EQ(mrp::runner::staleNamespaces({"mrp231-lan"}, kOwn),
            std::vector<std::string>{"mrp231-lan"});
}

}  // namespace
