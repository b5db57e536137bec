// The task market of one robot over DDS (docs/market.md): carries mrp::MarketNode's messages on
// the topic "mrp/market", tells the agent which cells to visit before its parking goal, and
// logs the tasks it completes to robot-ID.tasks.log for the runner.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "Market.h"
#include "mrp/dds/participant.hpp"
#include "mrp/deadline.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/market_node.hpp"
#include "mrp/plan_result.hpp"
#include "mrp/reservation_table.hpp"
#include "mrp/scenario.hpp"

namespace mrp::agent {

class MarketAgent {
 public:
  /// `on_change` is called (without our lock) when the cells to visit changed.
  MarketAgent(const Scenario& scenario, RobotId self, Cell start, dds::Participant& participant,
              const std::filesystem::path& log_dir, std::function<void()> on_change);
  ~MarketAgent();

  /// Time passes (tick -1 before the run): releases tasks, runs our auctions.
  void poll(int tick);
  /// `blocked`: every cell a dead robot may hold; tasks on or behind them cost "infeasible"
  /// (nobody bids for them) and leave the waypoints.
  void peerDead(RobotId id, const std::vector<Cell>& blocked);
  void peerAlive(RobotId id);
  /// The robot is in cell `c` at `tick`: a task whose next cell this is makes progress.
  void onCell(Cell c, int tick);

  /// Cells to visit, in order, before the robot's own goal.
  std::vector<Cell> waypoints() const;
  /// Changes whenever waypoints() may have.
  std::uint64_t version() const;
  /// The first plan waits for this: our market has gone quiet, or has run long enough.
  bool ready() const;
  nlohmann::json summary() const;

  /// SIPP segment by segment through `waypoints` to `goal`, concatenated.
  SingleAgentResult planThrough(const ReservationTable& table, Cell anchor, int anchor_tick,
                                const std::vector<Cell>& waypoints, Cell goal,
                                const Deadline& deadline);

 private:
  void onSample(const mrp::msg::MarketMessage& m, const dds::Handle& writer);
  void publish(const std::vector<MarketMessage>& out);
  void notifyIfChanged(std::unique_lock<std::mutex>& lock);
  std::int64_t nowMs() const;
  void logRecordChanges();
  /// Hands a death to the market: its cells close and its tasks are reclaimed.
  void applyDeath(RobotId id, const std::vector<Cell>& blocked);

  mutable std::mutex mutex_;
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
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::unique_ptr<dds::Subscription<mrp::msg::MarketMessage>> sub_;
  std::set<dds::Handle> own_writers_;
  std::function<void()> on_change_;
  std::uint64_t notified_version_ = 0;
  std::uint64_t version_ = 0;
  std::uint64_t logged_route_version_ = 0;
  std::int64_t started_ms_ = 0;
  std::int64_t quiet_since_ms_ = -1;
  std::int64_t first_quiet_ms_ = -1;  // since start: the time our market took to go quiet
  std::int64_t done_count_ = 0;
  std::ofstream log_;
  std::vector<OwnershipRecord> logged_records_;
  std::uint64_t logged_record_version_ = static_cast<std::uint64_t>(-1);
  int tick_ = -1;
  /// Deaths seen before the start, not yet handed to the market: (when, where it may be).
  std::map<RobotId, std::pair<std::int64_t, std::vector<Cell>>> deaths_before_start_;
};

}  // namespace mrp::agent
