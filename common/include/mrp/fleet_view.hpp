// What one robot knows of the others, learnt from their reservations and states: their plans
// (every version not yet superseded), their progress, and whether they are alive. The execution
// rule (precedence) and the replanning rule (ADPP) are decided from this view alone.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <ranges>
#include <string>
#include <utility>
#include <vector>

#include "mrp/death_reports.hpp"
#include "mrp/instance.hpp"
#include "mrp/quorum.hpp"
#include "mrp/seen_of.hpp"
#include "mrp/tick_clock.hpp"
#include "mrp/timed_path.hpp"

namespace mrp {

/// Smaller is higher priority; ties are broken by robot id.
struct PriorityKey {
  std::uint64_t value = 0;
  RobotId id = 0;
  auto operator<=>(const PriorityKey&) const = default;
};

/// What a robot reports doing; the order of mrp::msg::RobotStatus.
enum class PeerStatus : std::uint8_t {
  Starting,
  Planning,
  Waiting,
  Moving,
  Arrived,
  Failed,
  Stopped
};

/// A robot that has not confirmed our progress may not know where we are: we move at most this
/// many steps beyond what every live peer has confirmed (robot state `seen_versions`).
inline constexpr int kUnconfirmedSteps = 1;

/// What a robot has received of the others (its state's seen list), sorted by robot id. One list
/// is shared by every robot that holds the state: it has an entry per robot of the fleet.
struct SeenList {
  std::vector<std::pair<RobotId, SeenOf>> entries;
  /// nullptr if the robot is not listed (binary search: entries must be sorted by id).
  const SeenOf* find(RobotId id) const;
};

/// What keeps a robot from moving, as robots report it to each other (deadlock detection).
enum class WaitReason : std::uint8_t {
  None,
  Occupied,       // a robot stands in the next cell
  Precedence,     // a robot planned to visit the next cell before us
  DeadCell,       // a dead robot may be in the next cell
  Unconfirmed,    // a peer has not confirmed our progress (fencing)
  NoQuorum,       // we hear too few robots to move (fencing)
  Late,           // the tick was over before we could decide
  Acknowledging,  // a new plan waits for every live peer's acknowledgement
  NoPlan,         // planning failed and we hold no plan
  Frozen,         // held still for a joint repair (mrp/agent/joint_repair.hpp)
  PlanUnknown,    // a robot executes a plan we have not received yet
  NoView          // beside teams: our view of the team robots around us has not come
};

const char* toString(WaitReason reason);

/// Whom and what a robot waits for, and for how long (deadlock detection, docs/design.md
/// section 10).
struct WaitInfo {
  /// The robot in the way (0 with a reason that names none, e.g. NoQuorum or NoPlan).
  RobotId robot = 0;
  Cell cell = kNoCell;  // the cell we wait to enter
  WaitReason reason = WaitReason::None;
  int ticks = 0;  // consecutive ticks blocked
  bool operator==(const WaitInfo&) const = default;
};

/// A joint repair: the robot that leads it and its own sequence number (0: none).
struct RepairId {
  RobotId resolver = 0;
  std::uint32_t seq = 0;
  bool valid() const { return seq != 0; }
  auto operator<=>(const RepairId&) const = default;
};

struct PeerView {
  RobotId id = 0;
  PriorityKey priority;
  bool alive = true;
  /// Plans by version; versions older than the one the peer reports executing are dropped.
  std::map<std::uint32_t, TimedPath> plans;
  /// The higher-priority plan versions that latestPlan() was made against (its reservation's
  /// basis). Only the latest plan's is kept: plans are pruned from the oldest, never the latest.
  /// Its size and order-independent fingerprint (mrp::basisFingerprint): the basis itself has
  /// an entry per robot above the peer, and every robot keeps one of every peer.
  std::size_t latest_basis_size = 0;
  std::uint64_t latest_basis_fingerprint = 0;
  /// latestPlan() was made by a joint solve (ReservationMsg::joint): final without its basis.
  bool latest_joint = false;
  // Latest state report (tick -1: sent before the epoch).
  bool has_state = false;
  Time last_heard{};
  int state_tick = -1;
  Cell cell = kNoCell;
  std::uint32_t executing_version = 0;  // 0: not executing any plan yet
  std::uint32_t reported_latest_version = 0;
  bool settled = false;
  int step_index = -1;
  PeerStatus status = PeerStatus::Starting;
  WaitInfo waiting;
  Cell target = kNoCell;
  RepairId frozen_for;
  /// What this peer has received of the other robots (and of us); see seenOf.
  std::shared_ptr<const SeenList> seen;
  /// By reporter: where the others believe this robot may be if it is dead.
  DeathReports reported_dead;

  /// What this peer reports having received of robot `id` (nullptr: nothing).
  const SeenOf* seenOf(RobotId id) const { return seen ? seen->find(id) : nullptr; }
  /// Replaces the seen list (tests and the runner; states bring theirs already shared).
  void setSeen(std::vector<std::pair<RobotId, SeenOf>> entries);

  /// What we have received of this robot, as a peer reports it in SeenOf.
  SeenOf knowledge() const { return {latestVersion(), executing_version, step_index}; }

  std::uint32_t latestVersion() const { return plans.empty() ? 0 : plans.rbegin()->first; }
  const TimedPath* latestPlan() const { return plans.empty() ? nullptr : &plans.rbegin()->second; }
  /// The plan it reports executing, if we hold it.
  const TimedPath* executingPlan() const {
    const auto it = plans.find(executing_version);
    return it == plans.end() ? nullptr : &it->second;
  }
  /// It reports executing a plan we have not received (it switched before it heard us).
  bool executesUnknownPlan() const {
    return has_state && executing_version != 0 && executingPlan() == nullptr;
  }
  /// Where a robot declared dead may be for ever. It moves at most kUnconfirmedSteps beyond
  /// what we confirmed, and we confirm only what it reported, so: its reported cell and the
  /// next kUnconfirmedSteps + 1 steps of its plan, and the first steps of any newer plan it
  /// may have switched to. (A robot cut off by a partition stops there too, see
  /// docs/reliability.md.)
  /// With the cells of every dead report about it. Also a report made on news older than ours
  /// counts: it may hold a plan we never received (a reporter that hears the robot again stops
  /// listing it, and until its next report arrives the extra cells only cost a detour).
  std::vector<Cell> deadCells() const;
  /// Whether `c` is one of deadCells() (without building them: move checks ask per step).
  bool mayBeDeadAt(Cell c) const;
  /// The same from our own news alone: what we report to the others.
  std::vector<Cell> deadCellsFromOurNews() const;
  /// The plans this peer may be following now: the one it reports, and every newer one it may
  /// switch to before we hear about it (a view of `plans`, by version).
  auto candidatePlans() const {
    return std::ranges::subrange(plans.lower_bound(executing_version), plans.end());
  }
};

/// An order-independent 64-bit fingerprint of a set of (robot, plan version) pairs: the sum of a
/// strong mix of each pair. Two different sets share one with probability about 2^-64.
std::uint64_t basisEntryFingerprint(RobotId robot, std::uint32_t version);
template <class Map>
std::uint64_t basisFingerprint(const Map& basis) {
  std::uint64_t f = 0;
  for (const auto& [robot, version] : basis)
    f += basisEntryFingerprint(robot, version);
  return f;
}

/// True when the plans of the live robots above `below` are final: each was made against
/// exactly the latest plans that `peers` holds of the live robots above it, and none reports a
/// plan newer than the one held. None of them then has a reason to change, so a robot below may
/// replan once against them; decided from their reservations alone, without news rippling
/// down the priority order robot by robot. Each basis is compared by its fingerprint (linear in
/// the robots above; entry by entry it was quadratic, with a basis per peer in memory).
bool plansAboveAreFinal(const std::vector<const PeerView*>& peers, const PriorityKey& below);
/// The same for `above`, the robots above in priority order (dead ones and ones without a plan
/// are skipped): what plansAboveAreFinal decides once it has sorted them.
bool plansAboveAreFinalInOrder(const std::vector<const PeerView*>& above);

/// This robot's own plan as the execution rule needs it.
struct OwnPlan {
  RobotId id = 0;
  PriorityKey priority;
  std::uint32_t version = 0;
  TimedPath path;
  /// Planned through the cells of robots parked for good, which will step aside when we wait
  /// at them: conflicts with those robots are expected and no reason to replan.
  bool through_parked = false;
};

/// Why a move is not allowed now, for logs and statistics.
struct MoveBlock {
  RobotId peer = 0;
  WaitReason kind = WaitReason::None;
  std::string reason() const { return toString(kind); }
};

/// The precedence rule of docs/design.md section 4 (after Honig et al., RA-L 2019) for entering
/// own.path.cells[step]: no peer may be reported in that cell (dead peers also block the next
/// cell of their plan), and every visit of a peer to it that is planned before ours (by start
/// tick, then priority) must be reported finished, in every plan the peer may be following.
/// A live peer reported executing a plan we do not hold may go anywhere: no move until it comes.
std::optional<MoveBlock> moveBlockedBy(const OwnPlan& own, int step,
                                       const std::vector<const PeerView*>& peers);

/// Fencing, so that a robot that others may declare dead (killed, or cut off by a partition)
/// is where they think it is: we may take step `step` of our plan (a move, or entering the map
/// at step 0) only while the robots we hear (counting us) are a quorum (mrp/quorum.hpp),
/// and every peer we hear has confirmed, from our state, our plan version and a step no more
/// than kUnconfirmedSteps before the one we are leaving; a peer that holds our plan but still
/// reports an older one executing counts as having confirmed its step 0 (it takes us to be in
/// the first steps of every newer plan it holds). See docs/reliability.md.
std::optional<MoveBlock> progressUnconfirmed(const OwnPlan& own, int step,
                                             const std::vector<const PeerView*>& peers,
                                             const Quorum& quorum);

}  // namespace mrp
