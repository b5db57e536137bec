// The joint repair of a deadlock (docs/design.md section 10), as a pure state machine. The robot
// that leads it (mrp/agent/wait_for.hpp says which) asks every live robot to hold still
// (Freeze); once every one reports holding still for it, it plans them all jointly from where
// they stand to where they are going (prioritized planning with restarts, then LaCAM within a
// budget) and sends the paths (Plan). Each robot adopts its path as a new plan version, switched
// with the usual acknowledgements and executed under precedence and fencing, so safety never rests
// on the repair. A repair that cannot gather or solve lets the robots go (Release) and is tried
// again later with twice the budget.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "mrp/agent/messages.hpp"
#include "mrp/agent/peer_table.hpp"
#include "mrp/deadline.hpp"
#include "mrp/grid.hpp"
#include "mrp/tick_clock.hpp"

namespace mrp::agent {

/// One robot of a repair: where it stands (kNoCell: not on the map yet) and where it goes (for a
/// robot not on the map: where it enters, and `then` where it drives from there).
struct RepairAgent {
  RobotId id = 0;
  Cell from = kNoCell;
  Cell target = kNoCell;
  Cell then = kNoCell;
};

/// The paths of a joint plan, one per robot on the map, from `from` to a target: its own, or
/// the nearest free cell when its own is taken by another robot's target or lies on the way of
/// a robot not yet on the map (a shortest one from where it enters to `then`, which it must be
/// able to drive once the others are parked; only where it enters if that leaves no target),
/// or where it stands when its target is unreachable. `grid` has the dead robots' cells blocked.
/// Prioritized planning with restarts, else LaCAM (mrp/lacam.hpp) within `iterations`.
/// Collision-free by the validator, or nullopt.
std::optional<std::vector<RepairPath>> solveRepair(const Grid& grid,
                                                   const std::vector<RepairAgent>& agents,
                                                   std::int64_t iterations,
                                                   const Deadline& deadline);

class JointRepair {
 public:
  struct Timeouts {
    Duration gather{};  // a resolver waits this long for its members to hold still
    Duration hold{};    // a member holds still this long at most without a Plan
  };
  JointRepair(RobotId self, Timeouts timeouts) : self_(self), timeouts_(timeouts) {}

  // As a member.
  /// What a received repair message asks of us.
  struct Order {
    bool changed = false;  // frozen or released by it
    /// A Plan for the repair we hold still for: our path (nullopt if it has none for us, when
    /// we are not on the map yet: we then plan by ourselves again).
    bool plan = false;
    std::optional<RepairPath> path;
    int first_tick = 0;
    /// Every member's path: a robot not on the map plans its entry around them.
    std::vector<RepairPath> all;
  };
  Order receive(const RepairMsg& m, Time now);
  /// The repair we hold still for (invalid: none).
  RepairId frozenFor() const { return frozen_for_; }
  bool frozen() const { return frozen_for_.valid(); }
  /// Lets go of a repair whose resolver died or that took too long. True if we were released.
  bool expire(const PeerTable& peers, Time now);

  // As the resolver.
  bool leading() const { return leading_.valid(); }
  RepairId lead() const { return leading_; }
  /// Starts a repair of `members` (sorted, us included): the Freeze to send. We hold still too.
  RepairMsg start(std::vector<RobotId> members, Time now);
  enum class Gather { Waiting, Ready, Abort };
  /// Ready once every live member reports holding still for our repair; Abort if one holds
  /// still for a repair led by a smaller id, or the gathering took too long.
  Gather gather(const PeerTable& peers, Time now) const;
  /// The members, less those no longer alive.
  std::vector<RobotId> liveMembers(const PeerTable& peers) const;
  /// Ends our repair with its paths (we hold still no more).
  RepairMsg plan(int first_tick, std::vector<RepairPath> paths);
  /// Ends our repair without a plan.
  RepairMsg release();

 private:
  RobotId self_;
  Timeouts timeouts_;
  RepairId frozen_for_;
  Time frozen_at_{};
  RepairId leading_;
  std::uint32_t seq_ = 0;
  std::vector<RobotId> members_;
  Time started_at_{};
};

}  // namespace mrp::agent
