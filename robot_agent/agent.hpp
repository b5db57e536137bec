// One robot's process: the agent core (mrp/agent/agent_core.hpp), which makes every decision,
// carried over DDS. This adapter only moves samples between the DDS topics and the core, keeps
// the wall clock, writes the logs the runner reads, and lives and dies with the process.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <vector>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "Control.h"
#include "Coordination.h"
#include "DeadReport.h"
#include "Market.h"
#include "Perception.h"
#include "Reservation.h"
#include "RobotState.h"
#include "mrp/agent/agent_core.hpp"
#include "mrp/dds/participant.hpp"
#include "mrp/run_settings.hpp"
#include "mrp/scenario.hpp"

namespace mrp::agent {

struct AgentConfig {
  Scenario scenario;
  RobotId robot = 0;
  int domain = 0;
  /// Epoch of tick 0 in ms since the Unix epoch; nullopt: wait for the runner's GO.
  std::optional<std::uint64_t> epoch_ms;
  std::filesystem::path log_dir = ".";
  /// Exit by itself after this tick (0: only on STOP or a signal).
  int max_ticks = 0;
  /// Ticks a robot may be blocked before it replans around the robots in its way.
  int patience_ticks = 8;
  /// Started after the others: the robot is off the map until it may enter its start cell.
  bool join_late = false;
  /// Probability of dropping each outgoing RTPS message (fault injection), and its seed.
  double loss = 0.0;
  std::uint64_t loss_seed = 1;
  /// The worst loss of any robot in the run (leases are lengthened for it).
  double link_loss = 0.0;
  /// Ask the coordinator for a plan and wait this long for it before planning by ourselves.
  bool coordinated = false;
  int coordinator_wait_ms = 10000;
  /// Links from other robots that stick (fault injection, mrp::RobotSettings::StuckLink).
  std::vector<RobotSettings::StuckLink> stuck_links;
  /// No datagram to another robot (team robots only, mrp::RunSettings::comm_off).
  bool comm_off = false;
  /// Discovery, interfaces and test hosts of the run (docs/networking.md).
  NetworkSettings network;
};

/// What every robot process's participant has: its domain, name, tick length, fleet size and
/// fixed ports (index in the fleet + 1; 0 is the runner's).
dds::ParticipantConfig participantConfigOf(const AgentConfig& c);
/// The robot's trajectory log (robot-ID.log in the log folder), its header written; `columns`:
/// the line that names its columns. Throws InputError if it cannot be written.
std::ofstream openTrajectoryLog(const AgentConfig& c, const std::string& columns);
/// Writes robot-ID.summary.json in the log folder.
void writeSummaryFile(const AgentConfig& c, const nlohmann::json& summary);

class RobotAgent {
 public:
  explicit RobotAgent(AgentConfig config);
  ~RobotAgent();
  /// Runs until STOP, max_ticks or stop(); returns the process exit code.
  int run();
  /// Safe from a signal handler.
  void stop() { stop_requested_ = true; }

 private:
  /// A sample from a DDS listener thread, handed to the core under our lock.
  template <class Wire>
  void onSample(const Wire& w, const dds::Handle& writer);
  void onWriterLost(const dds::Handle& writer, dds::WriterLoss why);
  Sender senderOf(const dds::Handle& writer);
  /// Publishes and logs what the core asked for. Called with mutex_ held.
  void carryOut(std::vector<Output> outputs);
  void publish(const Message& m);
  void openLogs();
  /// The readers of every topic but the runner's control, made anew
  /// (AgentCore's RenewSubscriptions); called without mutex_, from the run loop only.
  void subscribe();
  /// The tick in progress, from the epoch the Fast DDS threads may read (-1: none yet).
  int tickNow() const;
  /// A sample the stuck-link fault keeps from us (`plans`: a reservation).
  bool stuck(RobotId from, bool plans) const;
  void writeSummary();

  AgentConfig config_;
  std::unique_ptr<dds::Participant> participant_;
  dds::Writer<mrp::msg::Reservation> reservation_writer_;
  dds::Writer<mrp::msg::RobotState> state_writer_;
  dds::Writer<mrp::msg::DeadReport> dead_report_writer_;
  dds::Writer<mrp::msg::PlanRequest> plan_request_writer_;
  dds::Writer<mrp::msg::MarketMessage> market_writer_;
  dds::Writer<mrp::msg::Repair> repair_writer_;
  dds::Writer<mrp::msg::Observation> observation_writer_;
  // States, reservations, dead reports and repairs: one reader of mrp/fleet.
  std::unique_ptr<dds::FleetSubscription> fleet_sub_;
  std::int64_t fleet_mismatched_before_ = 0;  // of the fleet readers renewed since
  std::unique_ptr<dds::Subscription<mrp::msg::Control>> control_sub_;
  std::unique_ptr<dds::Subscription<mrp::msg::CoordinatedPlan>> coordinated_sub_;
  std::unique_ptr<dds::Subscription<mrp::msg::MarketMessage>> market_sub_;
  std::unique_ptr<dds::Subscription<mrp::msg::Observation>> observation_sub_;
  // Beside teams: the world model's views of the team robots around us.
  std::unique_ptr<dds::Subscription<mrp::msg::Perception>> perception_sub_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::unique_ptr<AgentCore> core_;
  std::atomic<bool> stop_requested_{false};
  bool renew_due_ = false;
  std::atomic<int> subscriptions_made_{0};
  std::vector<std::shared_ptr<void>> retired_;  // muted readers of earlier subscribe() calls
  std::set<dds::Handle> own_writers_;
  std::map<dds::Handle, std::uint64_t> writer_ids_;
  // For the partition filter, which runs on Fast DDS threads without our lock (0: no epoch).
  std::atomic<std::uint64_t> shared_epoch_ms_{0};
  std::vector<RobotId> robot_by_participant_;  // participant id - 1 -> robot
  std::ofstream trajectory_;
  std::ofstream tasks_;
};

}  // namespace mrp::agent
