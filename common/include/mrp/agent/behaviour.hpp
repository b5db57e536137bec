// What a robot wants, apart from how it moves safely. A behaviour says where the robot goes (the
// cells to visit before its goal), when it is ready for its first plan, and when it wants a new
// one; it may speak its own protocol (the market's). The agent core (mrp/agent/agent_core.hpp)
// turns that into reservations, acknowledged plan switches and precedence-safe moves, the same
// for every behaviour.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "mrp/agent/messages.hpp"
#include "mrp/agent/outbox.hpp"
#include "mrp/deadline.hpp"
#include "mrp/plan_result.hpp"
#include "mrp/reservation_table.hpp"
#include "mrp/tick_clock.hpp"

namespace mrp::agent {

/// The core's plans as a behaviour may judge them.
struct PlanView {
  const OwnPlan* pending = nullptr;
  const OwnPlan* executing = nullptr;
  int executed_step = 0;
  /// The cells to visit that the newest plan was made for.
  const std::vector<Cell>* planned_waypoints = nullptr;
  /// The newest plan is a joint repair's not yet walked: it goes to the first cell to visit
  /// only, and the rest is planned once it is walked.
  bool first_leg_only = false;
};

class Behaviour {
 public:
  virtual ~Behaviour() = default;

  /// Time passes (`tick` -1 before the start).
  virtual void poll(int tick, Time now, Outbox& out) = 0;
  /// A message of the behaviour's own protocol. True if waypoints() may have changed.
  virtual bool receive(const Message& m, const Sender& from, Time now, Outbox& out) = 0;
  /// The first plan waits for this.
  virtual bool readyToPlan(Time now) const = 0;
  /// Cells to visit, in order, before the robot's goal.
  virtual std::vector<Cell> waypoints() const = 0;
  /// The behaviour's own reason for a new plan (the cells to visit changed).
  virtual bool replanDue(const PlanView& plans) const = 0;
  /// A route from `anchor` at `anchor_tick` through `waypoints` to `target` against `table`.
  virtual SingleAgentResult planRoute(const ReservationTable& table, Cell anchor, int anchor_tick,
                                      const std::vector<Cell>& waypoints, Cell target,
                                      const Deadline& deadline) = 0;
  /// The robot is in cell `c` at `tick`.
  virtual void onCell(Cell c, int tick, Outbox& out) = 0;
  /// A peer was declared dead at `now`; `blocked`: every cell a dead robot may hold for ever.
  virtual void peerDead(RobotId id, const std::vector<Cell>& blocked, Time now, Outbox& out) = 0;
  /// A peer we had declared dead reported again.
  virtual void peerAlive(RobotId id) = 0;
  /// For the robot's summary (null: nothing to add).
  virtual nlohmann::json summary() const = 0;
  /// The cells the robot knows it may drive on, when that is not the whole scenario map (an
  /// explorer's known-free cells): a joint repair plans its paths on these. Null: the map.
  virtual const Grid* knownMap() const { return nullptr; }
};

}  // namespace mrp::agent
