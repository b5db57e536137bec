// The reservation table a robot plans against (docs/design.md section 4): the plans of the live
// robots above it (ADPP, Cap et al. T-ASE 2015), where the dead may be for ever, the starts of
// the robots below it (RPP), and the ways of robots it makes room for. Pure: the view in, the
// table out.
#pragma once

#include <optional>

#include "mrp/agent/peer_table.hpp"
#include "mrp/agent/team_robots.hpp"
#include "mrp/reservation_table.hpp"

namespace mrp::agent {

/// At its goal, or at the end of the plan it executes: it will not move by itself.
bool parkedForGood(const PeerView& p);

struct ReservationRequest {
  PriorityKey self;
  /// The tick now (-1 before the start) and the tick the new plan starts at.
  int now = -1;
  int anchor_tick = 0;
  int patience_ticks = 8;
  /// The cell we stand in (kNoCell before entering): a dead robot's cells there are not its.
  Cell held_cell = kNoCell;
  /// Around the robots in the way, each held for the patience window (an escape).
  bool escape = false;
  /// Robots parked for good hold their cells only for the patience window, not for ever: we
  /// plan through them and they step aside when we wait at them.
  bool through_parked = false;
  /// A peer waiting for the cell we stay in: keep out of its way (we yield).
  std::optional<RobotId> yielding_to;
  /// RPP: never cross the start cells of lower-priority robots.
  bool avoid_lower_priority_starts = false;
  /// The team robots we see (mrp/agent/team_robots.hpp): a hint only, the execution gate keeps
  /// us clear of them. Each holds its cells for the patience window, a dead one for ever
  /// (unless that is our `goal`: we wait for it there instead).
  const TeamRobots* team_robots = nullptr;
  Cell goal = kNoCell;
};

/// The table is one the calling thread reuses, valid until its next call: its storage is kept
/// from plan to plan (a fleet of a thousand robots plans against a thousand paths each time).
const ReservationTable& buildReservations(const Grid& grid, const PeerTable& peers,
                                          const ReservationRequest& request);

}  // namespace mrp::agent
