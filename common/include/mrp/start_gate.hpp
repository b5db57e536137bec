// When a fleet may start executing (the runner's GO): decided from what is heard of the robots
// (mrp::PeerView, kept as the agents keep it), so that a process and a simulator decide alike.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "mrp/fleet_view.hpp"

namespace mrp {

using FleetPeers = std::map<RobotId, PeerView>;

/// Every robot in `robots` has reported a state and lists every other one as seen.
bool fleetDiscovered(const FleetPeers& peers, const std::vector<RobotId>& robots);

/// Every robot executes its newest plan, made against settled robots above it, every other
/// robot has seen that plan, and the plans are pairwise conflict-free: the moment to start.
bool fleetReadyToStart(const FleetPeers& peers, const std::vector<RobotId>& robots);

/// Why fleetReadyToStart is false, in words: the first robot that keeps the fleet from starting
/// and what it lacks (empty when the fleet may start). For the runners' failure text.
std::string startBlocker(const FleetPeers& peers, const std::vector<RobotId>& robots);

/// How far the fleet is from the start: robots with a plan, robots that pass the start's first
/// condition (a settled plan they execute) and its second (a plan every robot has seen).
struct StartReadiness {
  int planned = 0;
  int settled = 0;
  int acknowledged = 0;
  bool operator==(const StartReadiness&) const = default;
};
StartReadiness startReadiness(const FleetPeers& peers, const std::vector<RobotId>& robots);

}  // namespace mrp
