// Switching plans only when the others know the new one (docs/design.md section 4): a robot
// that replans publishes the new version and keeps executing the old one until every live peer
// has reported (in its state's seen list) that it holds the new one. Waiting is always safe
// under the precedence rule; a plan executed unseen is not.
#pragma once

#include <cstdint>
#include <map>
#include <optional>

#include "mrp/agent/peer_table.hpp"
#include "mrp/fleet_view.hpp"

namespace mrp::agent {

class PlanSwitch {
 public:
  /// The plan being executed (nullopt before the first switch).
  const std::optional<OwnPlan>& executing() const { return executing_; }
  /// A published plan waiting for every live peer's acknowledgement.
  const std::optional<OwnPlan>& pending() const { return pending_; }
  /// The newest of the two: what the others must respect now.
  const OwnPlan* newest() const {
    return pending_ ? &*pending_ : executing_ ? &*executing_ : nullptr;
  }
  bool hasPlan() const { return executing_ || pending_; }

  /// The version the next plan gets.
  std::uint32_t nextVersion() const { return next_version_; }
  /// The newest version published (0: none).
  std::uint32_t latestVersion() const { return next_version_ - 1; }
  /// Takes `plan` as the pending plan, numbered with nextVersion(); returns it for publishing.
  const OwnPlan& propose(OwnPlan plan);
  /// The higher-priority plan versions our last planning attempt was made against (the basis
  /// a reservation carries; set even when the attempt failed, so that we do not retry on the
  /// same view).
  const std::map<RobotId, std::uint32_t>& basis() const { return basis_; }
  void setBasis(std::map<RobotId, std::uint32_t> basis) {
    basis_ = std::move(basis);
    ++basis_stamp_;
  }
  /// Changes whenever basis() does.
  std::uint64_t basisStamp() const { return basis_stamp_; }

  /// True if every live peer we have heard reports holding `version` of our plans.
  bool acknowledgedByAll(const PeerTable& peers, RobotId self, std::uint32_t version) const;
  /// The smallest live peer id that does not acknowledge our pending plan yet (0: none).
  RobotId firstUnacknowledging(const PeerTable& peers, RobotId self) const;
  /// Executes the pending plan once acknowledged by all; true if it switched.
  bool switchIfAcknowledged(const PeerTable& peers, RobotId self);

 private:
  std::optional<OwnPlan> executing_;
  std::optional<OwnPlan> pending_;
  std::uint32_t next_version_ = 1;
  std::map<RobotId, std::uint32_t> basis_;
  std::uint64_t basis_stamp_ = 0;
};

}  // namespace mrp::agent
