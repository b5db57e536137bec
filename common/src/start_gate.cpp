#include "mrp/start_gate.hpp"

#include <algorithm>
#include <optional>

namespace mrp {

namespace {

bool executesSettledPlan(const PeerView& p) {
  return p.has_state && !p.plans.empty() && p.executing_version == p.latestVersion() &&
         p.reported_latest_version == p.executing_version && p.settled;
}

/// The first robot of `robots` that has not received r's newest plan.
std::optional<RobotId> notSeenBy(const FleetPeers& peers, RobotId r,
                                 const std::vector<RobotId>& robots) {
  const std::uint32_t latest = peers.at(r).latestVersion();
  for (RobotId o : robots) {
    const SeenOf* seen = o == r ? nullptr : peers.at(o).seenOf(r);
    if (o != r && (seen == nullptr || seen->plan_version < latest)) return o;
  }
  return std::nullopt;
}

bool seenByAll(const FleetPeers& peers, RobotId r, const std::vector<RobotId>& robots) {
  return !notSeenBy(peers, r, robots);
}

/// What a robot that fails executesSettledPlan lacks.
std::string unsettled(RobotId r, const PeerView& p) {
  const std::string name = "robot " + std::to_string(r);
  if (!p.has_state) return name + " was never heard";
  if (p.plans.empty()) return name + " has no plan";
  if (p.executing_version != p.latestVersion() || p.reported_latest_version != p.executing_version)
    return name + " executes plan " + std::to_string(p.executing_version) + ", not its newest (" +
           std::to_string(std::max(p.latestVersion(), p.reported_latest_version)) + ")";
  return name + "'s plan " + std::to_string(p.latestVersion()) +
         " is not settled (made before the plans above it were final)";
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
  return startBlocker(peers, robots).empty();
}

std::string startBlocker(const FleetPeers& peers, const std::vector<RobotId>& robots) {
  const auto name = [](RobotId r) { return "robot " + std::to_string(r); };
  for (RobotId r : robots) {
    const PeerView& p = peers.at(r);
    if (!executesSettledPlan(p)) return unsettled(r, p);
    if (const auto o = notSeenBy(peers, r, robots))
      return name(*o) + " has not received plan " + std::to_string(p.latestVersion()) + " of " +
             name(r);
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    for (std::size_t j = i + 1; j < robots.size(); ++j) {
      const auto c =
          firstConflict(*peers.at(robots[i]).latestPlan(), *peers.at(robots[j]).latestPlan(), 0);
      if (c)
        return "the plans of " + name(robots[i]) + " and " + name(robots[j]) + " conflict (" +
               (c->swap ? "swap" : "vertex") + " at tick " + std::to_string(c->tick) + ")";
    }
  }
  return {};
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
