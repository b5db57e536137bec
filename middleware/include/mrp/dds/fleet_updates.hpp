// How received samples change what a process knows of a robot (mrp::PeerView). The agents and
// the runner share it, so they always agree on a robot's plans, progress and where a dead robot
// may be. Samples must have passed checkReservation / checkState first.
#pragma once

#include <cstddef>

#include "Reservation.h"
#include "RobotState.h"
#include "mrp/fleet_view.hpp"

namespace mrp::dds {

/// Stores a reservation's plan. False if it brings nothing new: a version already held, or one
/// older than the version the robot reports executing. Keeps the newest `max_versions` plans.
bool recordReservation(PeerView& peer, const mrp::msg::Reservation& r,
                       std::size_t max_versions = 8);

struct StateUpdate {
  bool accepted = false;       // false: older than the state already held
  bool plans_dropped = false;  // plans older than the one now executed were forgotten
};

/// Stores a state report (and when it arrived), and forgets the plans the robot has left behind.
StateUpdate recordState(PeerView& peer, const mrp::msg::RobotState& s);

}  // namespace mrp::dds
