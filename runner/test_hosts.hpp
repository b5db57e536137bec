// Test hosts on one machine (mrp-run --hosts netns, docs/networking.md): every process of a run
// in a network namespace of its own, with its own address on one virtual LAN (a bridge in a
// namespace of the LAN's own, a veth pair per host), and real network faults there: kernel
// packet drops and partitions by nftables, link cuts, host crashes. Needs root.
#pragma once

#include <sys/types.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "host_plan.hpp"

namespace mrp::runner {

/// nftables rules of one robot's host (pure, for the tests): drop each outgoing UDP datagram
/// with probability `loss`, and everything to and from `cut_off` addresses (a partition).
std::string hostRules(double loss, const std::vector<std::string>& cut_off);

/// Namespaces "mrpD-..." whose run is gone: D's lock (/tmp/mrp-domain-D.lock) is free, or D is
/// `own_domain`, whose lock the caller holds.
std::vector<std::string> staleNamespaces(const std::vector<std::string>& namespaces,
                                         int own_domain);

class TestHosts {
 public:
  /// Removes what crashed runs left, then makes the LAN. Throws InputError without root, without
  /// `ip` or `nft`, or for a fleet too large for the LAN.
  explicit TestHosts(HostPlan plan);
  ~TestHosts();
  TestHosts(const TestHosts&) = delete;
  TestHosts& operator=(const TestHosts&) = delete;

  const HostPlan& plan() const { return plan_; }
  /// Moves the calling thread into the namespace (before it makes any socket or thread).
  static void enter(const std::string& ns);
  /// The same without throwing, for a child between fork and exec; false if it failed.
  static bool tryEnter(const std::string& ns) noexcept;
  /// /run/netns/NAME, for a child to enter before exec.
  static std::string pathOf(const std::string& ns) { return "/run/netns/" + ns; }

  /// Kernel faults of robot hosts, applied now: loss on its outgoing datagrams, and the
  /// addresses it cannot exchange anything with.
  void setRules(RobotId robot, double loss, const std::vector<std::string>& cut_off);
  /// Cuts or restores the robot host's link (its interface down or up).
  void setLink(RobotId robot, bool up);
  /// SIGKILLs every process in the robot's namespace (a host crash); how many there were.
  int crash(RobotId robot);
  /// Per robot host: the kernel's UDP counters (datagrams in and out, errors, buffer drops) and
  /// the datagrams its nftables rules dropped ("nft_dropped").
  nlohmann::json counters() const;

 private:
  HostPlan plan_;
  std::map<RobotId, bool> has_rules_;
  std::map<RobotId, long long> dropped_before_;  // by rules since replaced
};

}  // namespace mrp::runner
