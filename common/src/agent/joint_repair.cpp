#include "mrp/agent/joint_repair.hpp"

#include <algorithm>

namespace mrp::agent {

JointRepair::Order JointRepair::receive(const RepairMsg& m, Time now) {
  Order order;
  if (m.kind == RepairKind::Freeze) {
    if (!std::binary_search(m.members.begin(), m.members.end(), self_)) return order;
    // Of two repairs at once, the one led by the smaller id wins; its resolver's rivals see us
    // holding still for it and let their own members go.
    const bool take = !frozen() || m.id.resolver < frozen_for_.resolver ||
                      (m.id.resolver == frozen_for_.resolver && m.id.seq > frozen_for_.seq);
    if (!take || m.id == frozen_for_) return order;
    frozen_for_ = m.id;
    frozen_at_ = now;
    order.changed = true;
    return order;
  }
  if (m.id != frozen_for_ || leading_ == frozen_for_) return order;
  frozen_for_ = {};
  order.changed = true;
  if (m.kind != RepairKind::Plan) return order;
  order.plan = true;
  order.first_tick = m.first_tick;
  order.all = m.paths;
  for (const RepairPath& p : m.paths) {
    if (p.robot == self_) order.path = p;
  }
  return order;
}

bool JointRepair::expire(const PeerTable& peers, Time now) {
  if (!frozen() || leading_ == frozen_for_) return false;
  const PeerView* resolver = peers.find(frozen_for_.resolver);
  if ((resolver != nullptr && !resolver->alive) || now - frozen_at_ > timeouts_.hold) {
    frozen_for_ = {};
    return true;
  }
  return false;
}

RepairMsg JointRepair::start(std::vector<RobotId> members, Time now) {
  leading_ = {self_, ++seq_};
  members_ = std::move(members);
  started_at_ = now;
  frozen_for_ = leading_;
  frozen_at_ = now;
  RepairMsg m;
  m.kind = RepairKind::Freeze;
  m.id = leading_;
  m.members = members_;
  return m;
}

JointRepair::Gather JointRepair::gather(const PeerTable& peers, Time now) const {
  if (frozen_for_ != leading_ || now - started_at_ > timeouts_.gather) return Gather::Abort;
  bool all = true;
  for (const RobotId id : members_) {
    if (id == self_) continue;
    const PeerView* p = peers.find(id);
    if (p == nullptr || !p->alive) continue;  // the dead are obstacles, not members
    if (p->frozen_for == leading_) continue;
    if (p->frozen_for.valid() && p->frozen_for.resolver < self_) return Gather::Abort;
    all = false;
  }
  return all ? Gather::Ready : Gather::Waiting;
}

std::vector<RobotId> JointRepair::liveMembers(const PeerTable& peers) const {
  std::vector<RobotId> live;
  for (const RobotId id : members_) {
    const PeerView* p = peers.find(id);
    if (id == self_ || (p != nullptr && p->alive)) live.push_back(id);
  }
  return live;
}

RepairMsg JointRepair::plan(int first_tick, std::vector<RepairPath> paths) {
  RepairMsg m;
  m.kind = RepairKind::Plan;
  m.id = leading_;
  m.first_tick = first_tick;
  m.paths = std::move(paths);
  leading_ = {};
  frozen_for_ = {};
  return m;
}

RepairMsg JointRepair::release() {
  RepairMsg m;
  m.kind = RepairKind::Release;
  m.id = leading_;
  // We may hold still for a repair led by a smaller id by now: that one stands.
  if (frozen_for_ == leading_) frozen_for_ = {};
  leading_ = {};
  return m;
}

}  // namespace mrp::agent
