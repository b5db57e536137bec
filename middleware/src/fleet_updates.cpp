#include "mrp/dds/fleet_updates.hpp"

#include <chrono>

namespace mrp::dds {

bool recordReservation(PeerView& peer, const mrp::msg::Reservation& r, std::size_t max_versions) {
  peer.priority = {r.priority(), peer.id};
  if (r.plan_version() < peer.executing_version || peer.plans.count(r.plan_version())) return false;
  peer.plans[r.plan_version()] =
      TimedPath{r.first_tick(), Path(r.cells().begin(), r.cells().end())};
  if (r.plan_version() == peer.latestVersion()) {
    peer.latest_basis.clear();
    for (const auto& b : r.basis())
      peer.latest_basis[b.robot_id()] = b.plan_version();
  }
  while (peer.plans.size() > max_versions)
    peer.plans.erase(peer.plans.begin());
  return true;
}

StateUpdate recordState(PeerView& peer, const mrp::msg::RobotState& s) {
  if (peer.has_state && s.tick() < peer.state_tick) return {};
  peer.has_state = true;
  peer.last_heard = std::chrono::steady_clock::now();
  peer.state_tick = s.tick();
  peer.cell = s.cell();
  peer.executing_version = s.plan_version();
  peer.reported_latest_version = s.latest_plan_version();
  peer.settled = s.settled();
  peer.step_index = s.step_index();
  peer.status = static_cast<PeerStatus>(s.status());
  peer.seen.clear();
  for (const auto& v : s.seen_versions())
    peer.seen[v.robot_id()] = {v.plan_version(), v.executing_version(), v.step_index()};
  const auto dropped =
      std::erase_if(peer.plans, [&](const auto& kv) { return kv.first < peer.executing_version; });
  return {true, dropped > 0};
}

}  // namespace mrp::dds
