// The run's network faults on test hosts (mrp-run --hosts netns, docs/networking.md), applied
// by the kernel of each robot's host: its loss on every outgoing datagram from the launch on
// (discovery included, as the in-process fault transport does), partitions as filters between
// groups of host addresses, and link cuts (its interface down), each at its ticks.
#pragma once

#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "run_options.hpp"
#include "test_hosts.hpp"

namespace mrp::runner {

class KernelFaults {
 public:
  /// Applies every robot's loss now.
  KernelFaults(const ResolvedRun& run, TestHosts& hosts);
  /// Changes the rules and links whose faults begin or end by `tick`.
  void at(int tick);
  /// What was applied, for the report.
  nlohmann::json report() const;

 private:
  std::vector<std::string> cutOff(RobotId robot, int tick) const;

  const ResolvedRun& run_;
  TestHosts& hosts_;
  std::map<RobotId, std::vector<std::string>> applied_;
  std::set<RobotId> links_down_;
  int rule_changes_ = 0;
  int link_changes_ = 0;
  // The schedule changes per tick only, and the watch polls every 20 ms.
  int last_tick_ = std::numeric_limits<int>::min();
};

}  // namespace mrp::runner
