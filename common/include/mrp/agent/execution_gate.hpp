// The execution gate: whether the robot may take the next step of the plan it executes, by the
// precedence rule and fencing of mrp/fleet_view.hpp (docs/design.md section 4), and where the
// robot is along that plan. Moves follow the tick clock; a late message only delays a move.
#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "mrp/fleet_view.hpp"

namespace mrp::agent {

/// Where the robot is and how far along its executed plan.
struct Progress {
  Cell cell = kNoCell;
  int step = 0;
  /// False for a late joiner until it enters its start cell.
  bool entered = true;
  /// Consecutive ticks a move was blocked (patience counts these).
  int blocked_ticks = 0;
  /// The robot in the cell we wait to enter, and its latest plan version when we noticed.
  std::optional<std::pair<RobotId, std::uint32_t>> occupied_by;

  /// True for the cell we are in: a dead robot's possible cells that we hold are not its.
  bool standsOn(Cell c) const { return entered && c == cell; }
  /// The cell we stand in, or kNoCell before entering.
  Cell heldCell() const { return entered ? cell : kNoCell; }
};

/// Takes the next step of `plan` due at tick `now` if the execution rule allows it; `block`
/// says why not. `late`: the tick is over, so a move would be decided on news of the next one
/// and none is made. Planned waits that are due cost no time. True if the robot moved (or
/// entered the map).
bool tryAdvance(Progress& progress, const OwnPlan& plan, int now,
                const std::vector<const PeerView*>& peers, std::size_t fleet_size, bool late,
                std::optional<MoveBlock>& block);

}  // namespace mrp::agent
