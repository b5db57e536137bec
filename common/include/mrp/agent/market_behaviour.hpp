// Doing market tasks (docs/market.md): one robot's side of the task market (mrp::MarketNode)
// carried in the core's messages, the cells of the tasks it owns to visit before its parking
// goal, and the task events the runner counts (every task done exactly once).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "mrp/agent/behaviour.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/market_node.hpp"
#include "mrp/scenario.hpp"
#include "mrp/task_sequence.hpp"

namespace mrp::agent {

class MarketBehaviour final : public Behaviour {
 public:
  /// `scenario` must outlive us. `now`: when the market starts (its pacing counts from here).
  MarketBehaviour(const Scenario& scenario, RobotId self, Cell start, Time now);
  ~MarketBehaviour() override;

  void poll(int tick, Time now, Outbox& out) override;
  bool receive(const Message& m, const Sender& from, Time now, Outbox& out) override;
  bool readyToPlan(Time now) const override;
  std::vector<Cell> waypoints() const override;
  bool replanDue(const PlanView& plans) const override;
  /// SIPP segment by segment through `waypoints` to `target`, concatenated.
  SingleAgentResult planRoute(const ReservationTable& table, Cell anchor, int anchor_tick,
                              const std::vector<Cell>& waypoints, Cell target,
                              const Deadline& deadline) override;
  void onCell(Cell c, int tick, Outbox& out) override;
  void peerDead(RobotId id, const std::vector<Cell>& blocked, Time now, Outbox& out) override;
  void peerAlive(RobotId id) override;
  nlohmann::json summary() const override;

  const MarketNode& node() const { return *node_; }

 private:
  void publish(std::vector<MarketMessage> out, Outbox& box) const;
  void noteRecordChanges(Outbox& out);
  /// Hands a death to the market: its cells close and its tasks are reclaimed.
  void applyDeath(RobotId id, const std::vector<Cell>& blocked, Outbox& out);
  std::uint64_t routeVersion() const { return node_->routeVersion() + version_; }

  const Scenario& scenario_;
  Grid grid_;
  std::unique_ptr<DistanceCache> distances_;  // static map: the planner's heuristic
  Grid market_grid_;                          // the map less the dead robots' cells
  std::unique_ptr<DistanceCache> market_distances_;
  std::unique_ptr<TaskCostModel> model_;
  Cell start_;
  Cell cell_;  // where the robot is (its start before the run)
  std::unique_ptr<MarketNode> node_;
  std::map<TaskId, int> progress_;  // cells of the task reached so far
  std::uint64_t notified_version_ = 0;
  std::uint64_t version_ = 0;
  std::uint64_t noted_route_version_ = 0;
  std::int64_t started_ms_ = 0;
  std::int64_t quiet_since_ms_ = -1;
  std::int64_t first_quiet_ms_ = -1;  // since start: the time our market took to go quiet
  std::int64_t done_count_ = 0;
  std::vector<OwnershipRecord> noted_records_;
  std::uint64_t noted_record_version_ = static_cast<std::uint64_t>(-1);
  int tick_ = -1;
  /// Deaths seen before the start, not yet handed to the market: (when, where it may be).
  std::map<RobotId, std::pair<std::int64_t, std::vector<Cell>>> deaths_before_start_;
};

}  // namespace mrp::agent
