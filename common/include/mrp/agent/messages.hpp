// What robots, the runner and the coordinator say to each other, independent of any transport.
// The DDS types of idl/ carry the same fields (middleware/include/mrp/dds/wire.hpp converts);
// the in-process simulator carries these directly. Cells are indices y * width + x.
#pragma once

#include <cstdint>
#include <memory>
#include <utility>
#include <variant>
#include <vector>

#include "mrp/fleet_view.hpp"
#include "mrp/instance.hpp"
#include "mrp/market_node.hpp"

namespace mrp::agent {

/// A robot's plan as the others must respect it (on mrp/fleet, one per robot).
struct ReservationMsg {
  RobotId robot = 0;
  /// Smaller is higher priority (ties: smaller robot id).
  std::uint64_t priority = 0;
  std::uint32_t plan_version = 0;
  /// cells[k] is occupied at tick first_tick + k; the last one for ever after.
  int first_tick = 0;
  std::vector<Cell> cells;
  /// The plans of the higher-priority robots this plan was made against (robot, version).
  std::vector<std::pair<RobotId, std::uint32_t>> basis;
  /// Made by a joint solve (a repair's or the coordinator's) with the plans it replaces as its
  /// basis: final whatever the plans above, as long as none conflicts with it.
  bool joint = false;
};

/// What a robot reports every tick and whenever it has news (on mrp/fleet).
struct StateMsg {
  RobotId robot = 0;
  int tick = -1;  // -1: before the start
  Cell cell = kNoCell;
  std::uint32_t plan_version = 0;         // executing (0: none yet)
  std::uint32_t latest_plan_version = 0;  // newest published
  bool settled = false;
  int step_index = -1;
  PeerStatus status = PeerStatus::Starting;
  WaitInfo waiting;
  /// The cell its current leg ends at: its next waypoint, else its goal.
  Cell target = kNoCell;
  /// The joint repair it holds still for (none: not frozen).
  RepairId frozen_for;
  /// What it has received of the others, sorted by robot id. Shared: a state reaches every
  /// peer, and the list has one entry per robot.
  std::shared_ptr<const SeenList> seen;
};

/// Where a reporter believes a robot it has not heard for a while (or declared dead) may be.
struct DeadRobotEntry {
  RobotId robot = 0;
  int last_tick = -1;  // of the last state of it the reporter heard
  SeenOf knowledge;    // what the reporter had received of it
  std::vector<Cell> cells;
};
struct DeadReportMsg {
  RobotId reporter = 0;
  std::vector<DeadRobotEntry> dead;
};

enum class ControlCommand : std::uint32_t { Go = 0, Stop = 1 };
/// The runner's run control (topic mrp/control): GO fixes the epoch of tick 0, STOP ends.
struct ControlMsg {
  ControlCommand command = ControlCommand::Go;
  std::uint64_t epoch_ms = 0;  // since the Unix epoch (GO)
};

/// A robot asks the coordinator to plan it (topic mrp/plan_requests).
struct PlanRequestMsg {
  RobotId robot = 0;
  Cell start = kNoCell;
  Cell goal = kNoCell;
};

/// One robot's path in the coordinator's joint solution, cells[k] at tick k.
struct CoordinatedPlanMsg {
  RobotId robot = 0;
  std::uint32_t solution_id = 0;
  std::uint32_t robots_in_solution = 0;
  std::int64_t sum_of_costs = 0;
  std::vector<Cell> cells;
};

/// The joint repair of a deadlock (on mrp/fleet, one instance per resolver; see
/// mrp/agent/joint_repair.hpp): the resolver asks its members to hold still (Freeze), then
/// sends their joint paths (Plan), or lets them go (Release).
enum class RepairKind : std::uint8_t { Freeze = 0, Plan = 1, Release = 2 };
struct RepairPath {
  RobotId robot = 0;
  std::vector<Cell> cells;  // cells[k] at tick first_tick + k, the last one for ever after
};
struct RepairMsg {
  RepairKind kind = RepairKind::Freeze;
  RepairId id;
  /// Freeze: the robots that must hold still, sorted.
  std::vector<RobotId> members;
  /// Plan: the tick the paths start at, and one path per member on the map.
  int first_tick = 0;
  std::vector<RepairPath> paths;
};

/// What an exploring robot's sensor saw from one cell that it did not know before (topic
/// mrp/observations, one instance per robot and sequence number, kept for late joiners; see
/// docs/design.md section 11). Deltas join in any order to the same belief.
struct ObservationMsg {
  RobotId robot = 0;
  std::uint32_t seq = 0;  // 1, 2, ... per robot
  Cell from = kNoCell;    // the viewpoint
  std::vector<Cell> free;
  std::vector<Cell> blocked;
};

/// Everything a robot may receive or send.
using Message = std::variant<ReservationMsg, StateMsg, DeadReportMsg, ControlMsg, PlanRequestMsg,
                             CoordinatedPlanMsg, MarketMessage, RepairMsg, ObservationMsg>;

/// Who sent a sample, as far as the transport can tell: an opaque writer identity (a DDS writer
/// handle, or the simulator's sender and topic) and whether it is one of our own writers. A
/// sample with our id from a writer not ours is forged.
struct Sender {
  std::uint64_t writer = 0;
  bool ours = false;
};

/// Why the transport reports a writer gone.
enum class WriterLoss { LivelinessLost, Unmatched };

}  // namespace mrp::agent
