#include "mrp/agent/peer_updates.hpp"

#include <algorithm>

namespace mrp::agent {

bool recordReservation(PeerView& peer, const ReservationMsg& r, std::size_t max_versions) {
  peer.priority = {r.priority, peer.id};
  if (r.plan_version < peer.executing_version || peer.plans.count(r.plan_version)) return false;
  peer.plans[r.plan_version] = TimedPath{r.first_tick, r.cells};
  if (r.plan_version == peer.latestVersion()) {
    // A basis names each robot once (a repeated one would not match the robots above).
    std::vector<RobotId> robots;
    robots.reserve(r.basis.size());
    for (const auto& [robot, version] : r.basis)
      robots.push_back(robot);
    std::sort(robots.begin(), robots.end());
    const bool distinct = std::adjacent_find(robots.begin(), robots.end()) == robots.end();
    peer.latest_basis_size = distinct ? r.basis.size() : ~std::size_t{0};
    peer.latest_basis_fingerprint = basisFingerprint(r.basis);
    peer.latest_joint = r.joint;
  }
  while (peer.plans.size() > max_versions)
    peer.plans.erase(peer.plans.begin());
  return true;
}

StateUpdate recordState(PeerView& peer, const StateMsg& s, Time now) {
  if (peer.has_state && s.tick < peer.state_tick) return {};
  const bool version_changed = !peer.has_state || s.plan_version != peer.executing_version;
  const bool progress_changed = version_changed || s.step_index != peer.step_index;
  peer.has_state = true;
  peer.last_heard = now;
  peer.state_tick = s.tick;
  peer.cell = s.cell;
  peer.executing_version = s.plan_version;
  peer.reported_latest_version = s.latest_plan_version;
  peer.settled = s.settled;
  peer.step_index = s.step_index;
  peer.status = s.status;
  peer.waiting = s.waiting;
  peer.target = s.target;
  peer.frozen_for = s.frozen_for;
  peer.seen = s.seen;
  std::size_t dropped = 0;
  // Older versions go when it switches (not looked for on every state: the plans' nodes are
  // far from the view in memory, and a fleet's states come by the thousand).
  if (version_changed && !peer.plans.empty() &&
      peer.plans.begin()->first < peer.executing_version) {
    dropped = std::erase_if(peer.plans,
                            [&](const auto& kv) { return kv.first < peer.executing_version; });
  }
  return {true, dropped > 0, progress_changed};
}

}  // namespace mrp::agent
