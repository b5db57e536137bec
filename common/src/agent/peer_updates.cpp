#include "mrp/agent/peer_updates.hpp"

namespace mrp::agent {

bool recordReservation(PeerView& peer, const ReservationMsg& r, std::size_t max_versions) {
  peer.priority = {r.priority, peer.id};
  if (r.plan_version < peer.executing_version || peer.plans.count(r.plan_version)) return false;
  peer.plans[r.plan_version] = TimedPath{r.first_tick, r.cells};
  if (r.plan_version == peer.latestVersion()) {
    peer.latest_basis.clear();
    for (const auto& [robot, version] : r.basis)
      peer.latest_basis[robot] = version;
  }
  while (peer.plans.size() > max_versions)
    peer.plans.erase(peer.plans.begin());
  return true;
}

StateUpdate recordState(PeerView& peer, const StateMsg& s, Time now) {
  if (peer.has_state && s.tick < peer.state_tick) return {};
  peer.has_state = true;
  peer.last_heard = now;
  peer.state_tick = s.tick;
  peer.cell = s.cell;
  peer.executing_version = s.plan_version;
  peer.reported_latest_version = s.latest_plan_version;
  peer.settled = s.settled;
  peer.step_index = s.step_index;
  peer.status = s.status;
  peer.seen = s.seen;
  const auto dropped =
      std::erase_if(peer.plans, [&](const auto& kv) { return kv.first < peer.executing_version; });
  return {true, dropped > 0};
}

}  // namespace mrp::agent
