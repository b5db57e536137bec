#include "mrp/agent/plan_switch.hpp"

namespace mrp::agent {

const OwnPlan& PlanSwitch::propose(OwnPlan plan) {
  plan.version = next_version_++;
  pending_ = std::move(plan);
  return *pending_;
}

bool PlanSwitch::acknowledgedByAll(const PeerTable& peers, RobotId self,
                                   std::uint32_t version) const {
  for (const PeerView& p : peers.all()) {
    if (!p.alive || !p.has_state) continue;
    const SeenOf* seen = p.seenOf(self);
    if (seen == nullptr || seen->plan_version < version) return false;
  }
  return true;
}

RobotId PlanSwitch::firstUnacknowledging(const PeerTable& peers, RobotId self) const {
  if (!pending_) return 0;
  RobotId first = 0;
  for (const PeerView& p : peers.all()) {
    if (!p.alive || !p.has_state) continue;
    const SeenOf* seen = p.seenOf(self);
    if ((seen == nullptr || seen->plan_version < pending_->version) && (first == 0 || p.id < first))
      first = p.id;
  }
  return first;
}

bool PlanSwitch::switchIfAcknowledged(const PeerTable& peers, RobotId self) {
  if (!pending_ || !acknowledgedByAll(peers, self, pending_->version)) return false;
  executing_ = std::move(pending_);
  pending_.reset();
  return true;
}

}  // namespace mrp::agent
