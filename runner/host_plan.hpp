// The names and addresses of a run's test hosts (mrp-run --hosts netns, runner/test_hosts.hpp).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "mrp/instance.hpp"

namespace mrp::runner {

/// The hosts of a run's LAN besides the robots'.
enum class HostRole { Runner, Coordinator, DiscoveryServer };

/// Names and addresses of a run's hosts on domain D: namespaces "mrpD-...", the LAN 10.201.D.0/24
/// (runner .1, coordinator .2, Discovery Server .3, the robot of fleet index i .(10 + i)).
struct HostPlan {
  int domain = 0;
  std::vector<RobotId> robots;
  static constexpr std::size_t kMaxRobots = 240;

  std::string prefix() const { return "mrp" + std::to_string(domain) + "-"; }
  std::string lanNamespace() const { return prefix() + "lan"; }
  std::string namespaceOf(RobotId robot) const { return prefix() + "r" + std::to_string(robot); }
  std::string namespaceOf(HostRole role) const {
    constexpr const char* kNames[] = {"runner", "coordinator", "server"};
    return prefix() + kNames[static_cast<int>(role)];
  }
  /// Throws std::invalid_argument for a robot not in `robots`.
  std::string addressOf(RobotId robot) const {
    for (std::size_t i = 0; i < robots.size(); ++i) {
      if (robots[i] == robot) return subnet() + std::to_string(10 + i);
    }
    throw std::invalid_argument("no host for robot " + std::to_string(robot));
  }
  std::string addressOf(HostRole role) const {
    return subnet() + std::to_string(1 + static_cast<int>(role));
  }
  std::string subnet() const { return "10.201." + std::to_string(domain) + "."; }
  /// Every host namespace, the robots' first.
  std::vector<std::string> hostNamespaces() const {
    std::vector<std::string> names;
    for (const RobotId r : robots)
      names.push_back(namespaceOf(r));
    for (const HostRole role : {HostRole::Runner, HostRole::Coordinator, HostRole::DiscoveryServer})
      names.push_back(namespaceOf(role));
    return names;
  }
};

}  // namespace mrp::runner
