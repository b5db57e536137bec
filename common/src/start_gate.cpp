#include "mrp/start_gate.hpp"

#include <algorithm>

namespace mrp {

namespace {

bool executesSettledPlan(const PeerView& p) {
  return p.has_state && !p.plans.empty() && p.executing_version == p.latestVersion() &&
         p.reported_latest_version == p.executing_version && p.settled;
}

bool seenByAll(const FleetPeers& peers, RobotId r, const std::vector<RobotId>& robots) {
  const std::uint32_t latest = peers.at(r).latestVersion();
  return std::all_of(robots.begin(), robots.end(), [&](RobotId o) {
    if (o == r) return true;
    const SeenOf* seen = peers.at(o).seenOf(r);
    return seen != nullptr && seen->plan_version >= latest;
  });
}

}  // namespace

bool fleetDiscovered(const FleetPeers& peers, const std::vector<RobotId>& robots) {
  for (RobotId r : robots) {
    const PeerView& p = peers.at(r);
    if (!p.has_state) return false;
    for (RobotId o : robots) {
      if (o != r && !p.seenOf(o)) return false;
    }
  }
  return true;
}

bool fleetReadyToStart(const FleetPeers& peers, const std::vector<RobotId>& robots) {
  for (RobotId r : robots) {
    if (!executesSettledPlan(peers.at(r)) || !seenByAll(peers, r, robots)) return false;
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    for (std::size_t j = i + 1; j < robots.size(); ++j) {
      if (firstConflict(*peers.at(robots[i]).latestPlan(), *peers.at(robots[j]).latestPlan(), 0))
        return false;
    }
  }
  return true;
}

StartReadiness startReadiness(const FleetPeers& peers, const std::vector<RobotId>& robots) {
  StartReadiness out;
  for (RobotId r : robots) {
    if (peers.at(r).plans.empty()) continue;
    ++out.planned;
    if (executesSettledPlan(peers.at(r))) ++out.settled;
    if (seenByAll(peers, r, robots)) ++out.acknowledged;
  }
  return out;
}

}  // namespace mrp
