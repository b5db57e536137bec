// How received samples change what a process knows of a robot (mrp::PeerView). Agents, the
// runner and the simulator share it, so they always agree on a robot's plans, progress and where
// a dead robot may be. Samples must have passed the checks of mrp/agent/sample_checks.hpp.
#pragma once

#include <cstddef>

#include "mrp/agent/messages.hpp"
#include "mrp/fleet_view.hpp"

namespace mrp::agent {

/// Plan versions kept per robot (the newest; older ones than the executed one are dropped).
inline constexpr std::size_t kMaxKeptVersions = 8;

/// Stores a reservation's plan. False if it brings nothing new: a version already held, or one
/// older than the version the robot reports executing. Keeps the newest `max_versions` plans.
bool recordReservation(PeerView& peer, const ReservationMsg& r,
                       std::size_t max_versions = kMaxKeptVersions);

struct StateUpdate {
  bool accepted = false;          // false: older than the state already held
  bool plans_dropped = false;     // plans older than the one now executed were forgotten
  bool progress_changed = false;  // another executed plan or step than before
};

/// Stores a state report received at `now`, and forgets the plans the robot has left behind.
StateUpdate recordState(PeerView& peer, const StateMsg& s, Time now);

}  // namespace mrp::agent
