// The run's network (mrp::resolveNetwork, docs/networking.md): the command line over the
// scenario's network section, ROS_DISCOVERY_SERVER when neither chooses, and one-line errors
// for choices that cannot work.
#include <gtest/gtest.h>

#include "mrp/input_error.hpp"
#include "mrp/network_settings.hpp"
#include "mrp/scenario.hpp"

namespace {

using mrp::Discovery;
using mrp::Hosts;
using mrp::NetworkSpec;

mrp::Scenario withNetwork(const std::string& section) {
  return mrp::parseScenario(
      "map:\n  rows: [\"....\"]\nrobots:\n  - {id: 1, start: [0, 0], goal: [3, 0]}\n"
      "network:\n" +
          section,
      "/tmp/net.yaml");
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const mrp::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(NetworkSettings, LoopbackByDefaultAndMulticastBetweenNamespaceHosts) {
  EXPECT_EQ(mrp::resolveNetwork({}, {}, nullptr).discovery, Discovery::Loopback);
  EXPECT_EQ(mrp::resolveNetwork({}, {}, "").discovery, Discovery::Loopback);
  NetworkSpec netns;
  netns.hosts = Hosts::Netns;
  const auto n = mrp::resolveNetwork({}, netns, nullptr);
  EXPECT_EQ(n.discovery, Discovery::Multicast);
  EXPECT_EQ(n.hosts, Hosts::Netns);
}

TEST(NetworkSettings, TheCommandLineWinsOverTheScenarioAndItsListsSayWhichDiscovery) {
  const mrp::Scenario s = withNetwork("  discovery: multicast\n  interfaces: [10.0.0.5]\n");
  EXPECT_EQ(s.network.discovery, Discovery::Multicast);
  EXPECT_EQ(mrp::resolveNetwork(s.network, {}, nullptr).interfaces,
            std::vector<std::string>{"10.0.0.5"});
  NetworkSpec cli;
  cli.peers = {"10.0.0.6", "10.0.0.7"};
  const auto n = mrp::resolveNetwork(s.network, cli, nullptr);
  EXPECT_EQ(n.discovery, Discovery::Peers);
  EXPECT_EQ(n.peers.size(), 2u);
  EXPECT_EQ(n.interfaces, std::vector<std::string>{"10.0.0.5"});  // the scenario's still
  NetworkSpec servers;
  servers.servers = {"10.0.0.1"};
  const auto d = mrp::resolveNetwork(s.network, servers, nullptr);
  EXPECT_EQ(d.discovery, Discovery::Server);
  EXPECT_EQ(d.servers, std::vector<std::string>{"10.0.0.1:11811"});  // the default port
}

TEST(NetworkSettings, RosDiscoveryServerIsUsedWhenNothingElseChoosesAndSaysSo) {
  const auto n = mrp::resolveNetwork({}, {}, ";127.0.0.1:14520");
  EXPECT_EQ(n.discovery, Discovery::Server);
  // Its position is the server id: the first entry is empty, so this is server 1.
  EXPECT_EQ(n.servers, (std::vector<std::string>{"", "127.0.0.1:14520"}));
  EXPECT_EQ(n.servers_from, "ROS_DISCOVERY_SERVER");
  EXPECT_NE(n.describe().find("(from ROS_DISCOVERY_SERVER)"), std::string::npos) << n.describe();
  // A discovery chosen by the scenario or the command line is not overridden by the shell.
  NetworkSpec cli;
  cli.discovery = Discovery::Loopback;
  EXPECT_EQ(mrp::resolveNetwork({}, cli, "127.0.0.1:11811").discovery, Discovery::Loopback);
  EXPECT_EQ(
      mrp::resolveNetwork(withNetwork("  discovery: multicast\n").network, {}, "127.0.0.1:11811")
          .discovery,
      Discovery::Multicast);
  EXPECT_NE(
      errorOf([] { mrp::resolveNetwork({}, {}, "localhost:x"); }).find("ROS_DISCOVERY_SERVER"),
      std::string::npos);
  EXPECT_NE(errorOf([] { mrp::resolveNetwork({}, {}, ";;"); }).find("names no server"),
            std::string::npos);
}

TEST(NetworkSettings, ChoicesThatCannotWorkAreOneLineErrors) {
  const auto fails = [](NetworkSpec cli, const std::string& expected) {
    const std::string e = errorOf([&] { mrp::resolveNetwork({}, cli, nullptr); });
    EXPECT_NE(e.find(expected), std::string::npos) << "got: " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos);
  };
  NetworkSpec c;
  c.discovery = Discovery::Peers;
  fails(c, "needs the peers' addresses");
  c.discovery = Discovery::Server;
  fails(c, "needs a Discovery Server");
  c.discovery = Discovery::Profile;
  fails(c, "needs a Fast DDS XML profile");
  c = {};
  c.interfaces = {"10.0.0.5"};
  fails(c, "loopback discovery uses 127.0.0.1 only");
  c.interfaces = {"10.0.0"};
  c.discovery = Discovery::Multicast;
  fails(c, "'10.0.0' is not an IPv4 address");
  c = {};
  c.hosts = Hosts::Netns;
  c.discovery = Discovery::Loopback;
  fails(c, "multicast or server");
  c = {};
  c.servers = {"10.0.0.1:99999"};
  fails(c, "no port from 1 to 65535");
}

TEST(NetworkSettings, TheFleetNameComesFromTheCommandLineOrTheScenarioElseMrp) {
  EXPECT_EQ(mrp::resolveNetwork({}, {}, nullptr).fleet_name, "mrp");
  const mrp::Scenario s = withNetwork("  fleet_name: ward-3\n");
  EXPECT_EQ(mrp::resolveNetwork(s.network, {}, nullptr).fleet_name, "ward-3");
  NetworkSpec cli;
  cli.fleet_name = "night.shift_2";
  const auto n = mrp::resolveNetwork(s.network, cli, nullptr);
  EXPECT_EQ(n.fleet_name, "night.shift_2");
  EXPECT_NE(n.describe().find(", fleet night.shift_2"), std::string::npos) << n.describe();
  for (const std::string& bad :
       std::vector<std::string>{"two words", "a/b", std::string(64, 'x')}) {
    cli.fleet_name = bad;
    const std::string e = errorOf([&] { mrp::resolveNetwork({}, cli, nullptr); });
    EXPECT_NE(e.find("must be 1 to 63 letters"), std::string::npos) << bad << ": " << e;
  }
  EXPECT_NO_THROW(mrp::checkFleetName(std::string(63, 'x'), "x"));
  EXPECT_THROW(mrp::checkFleetName("", "x"), mrp::InputError);
  const auto e = errorOf([] { withNetwork("  fleet_name: \"a b\"\n"); });
  EXPECT_NE(e.find("/tmp/net.yaml:6: network.fleet_name: fleet name 'a b'"), std::string::npos)
      << e;
}

TEST(NetworkSettings, TheScenarioSectionIsCheckedWithFileAndLine) {
  const auto e = errorOf([] { withNetwork("  discovery: carrier-pigeon\n"); });
  EXPECT_NE(e.find("/tmp/net.yaml:6: network.discovery: unknown"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown discovery 'carrier-pigeon'"), std::string::npos) << e;
  const auto a = errorOf([] { withNetwork("  peers: [10.0.0.300]\n"); });
  EXPECT_NE(a.find("/tmp/net.yaml:6: network.peers[0]: '10.0.0.300'"), std::string::npos) << a;
  const auto p = errorOf([] { withNetwork("  profile: no-such.xml\n"); });
  EXPECT_NE(p.find("no such Fast DDS XML profile: /tmp/no-such.xml"), std::string::npos) << p;
  const auto k = errorOf([] { withNetwork("  transport: tcp\n"); });
  EXPECT_NE(k.find("unknown key 'network.transport'"), std::string::npos) << k;
}

}  // namespace
