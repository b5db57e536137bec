// How received DDS samples change what a process knows of a robot: the wire types converted
// (mrp/dds/wire.hpp) and recorded by the core's rules (mrp/agent/peer_updates.hpp), for the
// processes that read the wire types directly (the runner). Samples must have passed the checks.
#pragma once

#include <cstddef>

#include "mrp/agent/peer_updates.hpp"
#include "mrp/dds/wire.hpp"

namespace mrp::dds {

using agent::StateUpdate;

inline bool recordReservation(PeerView& peer, const mrp::msg::Reservation& r,
                              std::size_t max_versions = agent::kMaxKeptVersions) {
  return agent::recordReservation(peer, fromWire(r), max_versions);
}
inline StateUpdate recordState(PeerView& peer, const mrp::msg::RobotState& s) {
  return agent::recordState(peer, fromWire(s), wallClock());
}

}  // namespace mrp::dds
