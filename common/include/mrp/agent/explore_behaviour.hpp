// Exploration as a behaviour of the agent core (docs/design.md section 11): Distributed Greedy
// Mapping. The robot keeps a belief of the map from its own sensor and the deltas the others
// publish, goes to the closest cell that shows unknown cells the paths of the robots above it
// will not see, and drives home (its goal) once it sees nothing left to explore. It moves only
// through cells it knows free; reservations, precedence and fencing are the core's, as for
// every behaviour.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <vector>

#include "mrp/agent/behaviour.hpp"
#include "mrp/agent/peer_table.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/explore/belief_map.hpp"
#include "mrp/explore/line_of_sight.hpp"

namespace mrp::agent {

class ExploreBehaviour final : public Behaviour {
 public:
  /// What the robot's sensor sees from a cell (a simulated sensor on the true map).
  using Sensor = std::function<explore::Observation(Cell)>;
  /// `peers` (the core's) must outlive us; robots of smaller `priority` choose first.
  /// `distributed` false: the robot shares its map but claims nothing (the baseline).
  /// The robot's goal (home) is the core's: planRoute() gets it as its last leg.
  ExploreBehaviour(int width, int height, RobotId self, Cell start, explore::SensorModel model,
                   Sensor sensor, const PeerTable& peers, PriorityKey priority,
                   bool distributed = true);

  void poll(int tick, Time now, Outbox& out) override;
  bool receive(const Message& m, const Sender& from, Time now, Outbox& out) override;
  bool readyToPlan(Time) const override { return sensed_start_; }
  std::vector<Cell> waypoints() const override;
  bool replanDue(const PlanView& plans) const override;
  SingleAgentResult planRoute(const ReservationTable& table, Cell anchor, int anchor_tick,
                              const std::vector<Cell>& waypoints, Cell target,
                              const Deadline& deadline) override;
  void onCell(Cell c, int tick, Outbox& out) override;
  void peerDead(RobotId id, const std::vector<Cell>& blocked, Time now, Outbox& out) override;
  void peerAlive(RobotId) override;
  nlohmann::json summary() const override;
  const Grid* knownMap() const override { return &known_free_; }

  const explore::BeliefMap& belief() const { return belief_; }
  /// Nothing left that we see to explore: we are going home.
  bool done() const { return done_; }

 private:
  /// Takes in what we sensed from `c`, publishing what was new.
  void sense(Cell c, Outbox& out);
  /// A robot we hear for the first time after the start gets our whole belief in one delta:
  /// the history of a robot that died before it joined is in no live writer's history.
  void greetLateJoiners(int tick, Outbox& out);
  void publish(ObservationMsg m, Outbox& out);
  /// Joins cells into the belief; true if it changed.
  bool join(Cell from, const std::vector<Cell>& free, const std::vector<Cell>& blocked);
  /// The unknown cells the current paths of the live robots above us will see from `tick` on.
  std::vector<std::uint8_t> claims(int tick) const;
  /// A way from `from` to `to` through cells we know free and no dead robot may hold.
  bool wayOpen(Cell from, Cell to) const;
  /// Chooses the target again if it shows nothing unclaimed any more; true if it changed.
  bool retarget(int tick);

  RobotId self_;
  Cell start_;
  explore::SensorModel model_;
  Sensor sensor_;
  const PeerTable& peers_;
  PriorityKey priority_;
  bool distributed_;
  explore::BeliefMap belief_;
  Grid known_free_;
  DistanceCache known_distances_;  // on known_free_
  bool belief_changed_ = true;     // since the target was last checked
  bool sensed_start_ = false;
  Cell at_ = kNoCell;
  int tick_ = -1;
  std::optional<Cell> target_;
  bool done_ = false;
  std::uint32_t seq_ = 0;
  std::set<Cell> unreachable_;            // targets no plan reached since the map last grew
  std::vector<std::uint8_t> dead_cells_;  // every cell a dead robot may hold for ever
  std::vector<int> known_since_;          // per cell the tick we first knew it (-1: not yet)
  std::set<RobotId> heard_;               // peers whose state we had by the start or greeted since
  int deltas_sent_ = 0;
  std::int64_t delta_bytes_ = 0;       // their payload, as CDR lays it out (no padding)
  std::vector<std::uint8_t> sensed_;   // cells our own sensor saw
  std::vector<std::uint8_t> visited_;  // cells we were in
  Cell last_cell_;
  int repeated_visits_ = 0;  // moves into a cell we had been in
  int targets_chosen_ = 0;
};

}  // namespace mrp::agent
