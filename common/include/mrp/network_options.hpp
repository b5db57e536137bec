// The command-line options that choose a run's network (CLI11, header only; docs/networking.md):
// mrp-run's, and those of a process started by hand with --scenario.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "mrp/network_settings.hpp"

namespace mrp {

inline void addNetworkOptions(CLI::App& app, NetworkSpec& spec, const std::string& group = "") {
  CLI::App* to = group.empty() ? &app : app.add_option_group(group);
  to->add_option_function<std::string>(
        "--discovery",
        [&spec](const std::string& d) { spec.discovery = parseDiscovery(d, "--discovery"); },
        "How processes find each other: loopback (default), multicast, peers, server, profile")
      ->check(CLI::IsMember({"loopback", "multicast", "peers", "server", "profile"}));
  to->add_option("--interface", spec.interfaces,
                 "Use only the interface with this IPv4 address (repeatable; default: all)");
  to->add_option("--peer", spec.peers,
                 "Announce to this host's IPv4 address by unicast (repeatable; --discovery peers)");
  to->add_option("--discovery-server", spec.servers,
                 "A Fast DDS Discovery Server IP[:PORT], the i-th with server id i (repeatable; "
                 "--discovery server; default: ROS_DISCOVERY_SERVER's)");
  to->add_option("--dds-profile", spec.profile,
                 "A Fast DDS XML profile: its default profiles are the base of every QoS")
      ->check(CLI::ExistingFile);
  to->add_option_function<std::string>(
      "--fleet-name",
      [&spec](const std::string& name) {
        checkFleetName(name, "--fleet-name");
        spec.fleet_name = name;
      },
      "The fleet's name: runs of other fleets on the same domain and network are kept apart "
      "(default: mrp-run names each run it launches; processes started by hand: mrp)");
}

}  // namespace mrp
