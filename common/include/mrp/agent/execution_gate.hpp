// The execution gate: whether the robot may take the next step of the plan it executes, by the
// precedence rule and fencing of mrp/fleet_view.hpp (docs/design.md section 4), and where the
// robot is along that plan. Moves follow the tick clock; a late message only delays a move.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "mrp/agent/team_robots.hpp"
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
/// entered the map). `teams`: the map's team robots; a cell our view of tick now - 1 says one of
/// them may stand in is not entered, nor any without that view (mrp/agent/team_robots.hpp).
bool tryAdvance(Progress& progress, const OwnPlan& plan, int now,
                const std::vector<const PeerView*>& peers, const Quorum& quorum, bool late,
                std::optional<MoveBlock>& block, const TeamRobots* teams = nullptr);

/// What the gate's answer about one peer depends on. While a peer that blocked our move looks the
/// same, it blocks it still.
struct PeerStamp {
  Cell cell = kNoCell;
  bool alive = true;
  bool has_state = false;
  int step_index = -1;
  std::uint32_t executing_version = 0;
  // Plans are only added, never replaced, and dropped from the oldest: a count and the oldest
  // version tell any change.
  std::size_t plan_count = 0;
  std::uint32_t oldest_plan = 0;
  PriorityKey priority;
  std::uint64_t death_reports = 0;
  std::shared_ptr<const SeenList> seen;  // held, so a new list is never at an old one's address

  static PeerStamp of(const PeerView& p);
  bool operator==(const PeerStamp&) const = default;
};

/// The last block of a tick, kept while nothing it rests on changed. A waiting robot is woken by
/// every sample that reaches it, and the gate reads every peer: checked again on each, the
/// waits of a tick cost the fleet's size squared per robot. A remembered block is a real one
/// (the same peer still blocks the same step), so skipping the check never lets a robot move
/// that the gate would stop; it may name that peer where a full check would name another.
class BlockMemo {
 public:
  /// The robot behind the remembered block (0: none).
  RobotId peer() const { return valid_ ? block_.peer : 0; }
  /// The block remembered for this tick, plan and step, if `behind` (the robot peer() names, as
  /// it is now) did not change since.
  std::optional<MoveBlock> recall(int tick, const OwnPlan& plan, const Progress& progress,
                                  const PeerView& behind) const;
  /// Keeps `block` (found by tryAdvance for this tick) and `behind`, the robot it names. Blocks
  /// without one robot behind them (no quorum, a late tick) are not kept.
  void remember(int tick, const OwnPlan& plan, const Progress& progress,
                const std::optional<MoveBlock>& block, const PeerView* behind);

 private:
  bool valid_ = false;
  int tick_ = -1;
  std::uint32_t version_ = 0;
  int step_ = -1;
  bool entered_ = false;
  MoveBlock block_;
  PeerStamp peer_;
};

}  // namespace mrp::agent
