// Deadlock detection from the robots' own reports (docs/design.md section 10). Every robot says
// in its state whom it waits for, why, and for how long; a robot follows that chain from itself
// through its peers' latest states. No central process: each robot sees the deadlocks it is in.
#pragma once

#include <optional>
#include <vector>

#include "mrp/agent/peer_table.hpp"

namespace mrp::agent {

/// True for the reasons that name the robot in the way (the others name none, or are a matter
/// of communication, which no joint plan can fix: fencing, quorum, a late tick).
bool waitsOnARobot(WaitReason reason);
/// True for the waits a joint repair may end: a robot in the way or on the plan, a dead robot's
/// cells, or no plan at all.
bool repairableWait(WaitReason reason);

struct WaitBounds {
  /// Every robot of a cycle of waits has waited at least this long.
  int cycle_ticks = 8;
  /// We have waited this long, whatever we wait for (a chain that ends at a robot parked for
  /// good, a cycle we are behind, no plan).
  int wait_ticks = 24;
};

struct Deadlock {
  /// The chain of waits from us: chain[0] is us, chain[k] waits for chain[k + 1].
  std::vector<RobotId> chain;
  /// The last robot of the chain waits for us.
  bool cycle = false;
  /// The robots of the chain that see the deadlock themselves by these bounds; the smallest id
  /// of them leads the repair.
  std::vector<RobotId> seeing;
};

/// The chain of waits from us (`self`, waiting as `own`) through the live peers' reports. It
/// ends at a robot that waits on no robot, at a robot already in the chain, or at one we do not
/// know alive.
std::vector<RobotId> waitChain(RobotId self, const WaitInfo& own, const PeerTable& peers);

/// A deadlock we are in, if any: a cycle through us whose robots have all waited
/// bounds.cycle_ticks, or our own repairable wait of bounds.wait_ticks.
std::optional<Deadlock> detectDeadlock(RobotId self, const WaitInfo& own, const PeerTable& peers,
                                       const WaitBounds& bounds);

/// True if we lead the repair of `d`: the smallest id among the robots that see it.
bool leadsRepair(RobotId self, const Deadlock& d);

}  // namespace mrp::agent
