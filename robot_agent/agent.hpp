// One robot's process: asynchronous decentralized prioritized planning (Cap et al., T-ASE 2015)
// over DDS, and precedence-safe execution on the shared tick clock (DESIGN.md section 4).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>

#include "Control.h"
#include "Coordination.h"
#include "DeadReport.h"
#include "Reservation.h"
#include "RobotState.h"
#include "mrp/dds/participant.hpp"
#include "mrp/dds/validation.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/fleet_view.hpp"
#include "mrp/input_error.hpp"
#include "mrp/reservation_table.hpp"
#include "mrp/scenario.hpp"
#include "mrp/single_agent_planner.hpp"

namespace mrp::agent {

class MarketAgent;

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
};

class RobotAgent {
 public:
  explicit RobotAgent(AgentConfig config);
  ~RobotAgent();
  /// Runs until STOP, max_ticks or stop(); returns the process exit code.
  int run();
  /// Safe from a signal handler.
  void stop() { stop_requested_ = true; }

 private:
  using Clock = std::chrono::system_clock;

  // DDS callbacks (Fast DDS threads).
  void onReservation(const mrp::msg::Reservation& r, const dds::Handle& writer);
  void onState(const mrp::msg::RobotState& s, const dds::Handle& writer);
  void onControl(const mrp::msg::Control& c);
  void onWriterLost(const dds::Handle& writer, dds::WriterLoss why);
  void onDeadReport(const mrp::msg::DeadReport& r, const dds::Handle& writer);
  /// True for a sample about us (ours, echoed back, or forged: that one is counted as rejected).
  bool carriesOurId(RobotId id, const dds::Handle& writer);
  void declareDead(PeerView& p);
  void detectSilentPeers();
  /// True while we have heard from a strict majority of the fleet (us included) recently.
  bool hearsMajority(std::chrono::steady_clock::time_point now) const;
  /// True if every peer we hear that has more news of `p` (silent) than we have has reported
  /// where it believes `p` may be; a death also needs hearsMajority.
  bool othersReportedWhatTheyKnow(const PeerView& p,
                                  std::chrono::steady_clock::time_point now) const;
  /// Publishes where we believe the silent peers (dead, or silent for half a lease) may be,
  /// when that changed.
  void reportSilentPeers(std::chrono::steady_clock::time_point now);
  /// What the last dead report said of each silent peer: its last tick and our news of it.
  std::vector<std::pair<RobotId, std::pair<int, SeenOf>>> reported_silent_;
  bool heard_majority_ = false;
  /// Silent peers whose death had to wait for the report of a peer with more news of them.
  mutable std::set<RobotId> deaths_awaiting_reports_;
  std::chrono::steady_clock::time_point majority_since_{};
  // How long a peer may stay silent before it counts as dead.
  std::chrono::milliseconds silenceLease() const;
  // The shortest time between two state samples sent for news rather than for a tick.
  std::chrono::microseconds newsGap() const;

  // Main loop steps, called with mutex_ held.
  int currentTick() const;
  void replanIfNeeded(int now);
  /// `through_parked`: robots parked for good (parkedForGood) hold their cells only for the
  /// patience window, not for ever.
  bool plan(int now, bool escape, bool through_parked = false);
  /// At its goal, or at the end of the plan it executes: it will not move by itself.
  bool parkedForGood(const PeerView& p) const;
  /// A peer that has waited `patience` ticks to enter the cell where we stay for good.
  std::optional<RobotId> peerWaitingForOurCell(int now);
  void keepOutOfTheWayOf(ReservationTable& table, const PeerView& p, int now,
                         int anchor_tick) const;
  /// Through `waypoints` (a market robot's tasks; none without a market) to `target`.
  SingleAgentResult planRoute(const ReservationTable& table, Cell anchor, int anchor_tick,
                              const std::vector<Cell>& waypoints, Cell target,
                              const Deadline& deadline) const;
  /// Through `waypoints` (a market robot's tasks) to the reachable cell closest to our goal.
  SingleAgentResult planTowardsCutOffGoal(const ReservationTable& table, Cell anchor,
                                          int anchor_tick,
                                          const std::vector<Cell>& waypoints) const;
  void reserveOverduePath(ReservationTable& table, const PeerView& p, int now,
                          int anchor_tick) const;
  void onCoordinatedPlan(const mrp::msg::CoordinatedPlan& p);
  /// Coordinated mode before the start: adopt the coordinator's plan, or wait for it. True
  /// while the robot must not plan by itself.
  bool followCoordinator(int now);
  bool holdsCoordinatedPlan() const;
  void switchIfAcknowledged();
  bool acknowledgedByAll(std::uint32_t version) const;
  void executeTick(std::unique_lock<std::mutex>& lock, int now);
  /// `late`: the tick is over; a move would be decided on news of the next one, so none is made.
  bool tryAdvance(int now, std::optional<MoveBlock>& block, bool late);
  void publishReservation(const OwnPlan& plan);
  void publishState(int tick);
  void logTick(int tick);
  void writeSummary();
  std::vector<const PeerView*> peersView() const;
  PeerView& peer(RobotId id);
  void reject(const std::string& reason);
  bool arrived() const;
  const std::map<RobotId, std::uint32_t>& higherPriorityVersions() const;
  bool higherPrioritySettled() const;
  bool settled() const;
  /// Something our last state sample did not say yet (an ack, a new plan, settledness).
  bool unpublishedNews() const;

  AgentConfig config_;
  Instance instance_;
  Agent self_;
  PriorityKey priority_;
  std::set<RobotId> fleet_;
  DistanceTable distances_;
  dds::SampleLimits limits_;

  std::unique_ptr<dds::Participant> participant_;
  eprosima::fastdds::dds::DataWriter* reservation_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* state_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* dead_report_writer_ = nullptr;
  std::unique_ptr<dds::Subscription<mrp::msg::DeadReport>> dead_report_sub_;
  std::unique_ptr<dds::Subscription<mrp::msg::Reservation>> reservation_sub_;
  std::unique_ptr<dds::Subscription<mrp::msg::RobotState>> state_sub_;
  std::unique_ptr<dds::Subscription<mrp::msg::Control>> control_sub_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::map<RobotId, PeerView> peers_;
  std::map<dds::Handle, RobotId> writers_;
  std::optional<std::uint64_t> epoch_ms_;
  // For the partition filter, which runs on Fast DDS threads without our lock (0: no epoch).
  std::atomic<std::uint64_t> shared_epoch_ms_{0};
  std::vector<RobotId> robot_by_participant_;  // participant id - 1 -> robot
  // Coordinated mode: the coordinator's plan for us, once received and checked; the version
  // under which we adopted it; whether we gave up waiting and plan by ourselves.
  eprosima::fastdds::dds::DataWriter* plan_request_writer_ = nullptr;
  std::unique_ptr<dds::Subscription<mrp::msg::CoordinatedPlan>> coordinated_sub_;
  std::optional<Path> coordinated_path_;
  std::int64_t coordinator_soc_ = -1;
  std::uint32_t coordinated_version_ = 0;
  bool coordinator_given_up_ = false;
  std::chrono::steady_clock::time_point coordinator_deadline_{};
  bool stop_commanded_ = false;
  std::atomic<bool> stop_requested_{false};
  bool peers_changed_ = true;
  bool ack_due_ = true;
  bool published_settled_ = false;
  std::uint32_t published_latest_version_ = 0;
  std::set<dds::Handle> own_writers_;
  Clock::time_point last_state_publish_{};
  std::vector<std::pair<RobotId, int>> dead_detected_;

  // Own plan and progress.
  std::optional<OwnPlan> executing_;
  std::optional<OwnPlan> pending_;
  std::uint32_t next_version_ = 1;
  std::map<RobotId, std::uint32_t> planned_against_;  // higher-priority versions of our last plan
  // Derived from peers_ whenever one of them changes (plans, liveness, reported version): asked
  // several times per loop turn, and the finality check sorts the robots above us.
  void refreshHigherView() const;
  mutable std::map<RobotId, std::uint32_t> higher_versions_;
  mutable bool higher_final_ = false;
  mutable bool higher_dirty_ = true;
  std::set<RobotId> dirty_peers_;      // plan or liveness changed since the last check
  std::uint32_t checked_version_ = 0;  // own plan version last checked for conflicts
  bool conflict_unresolved_ = false;
  Cell cell_;
  /// True for the cell we are in: a dead robot's possible cells that we hold are not its.
  bool standsOn(Cell c) const { return entered_ && c == cell_; }
  bool revived_since_plan_ = false;  // a peer we had declared dead reported again
  int last_cut_off_check_tick_ = -1;
  /// Every cell a dead robot may hold, less the one we stand in.
  std::vector<Cell> deadCellsNotOurs() const;
  /// True if the dead robots' cells (closed in `without_dead`) close every way from `from` to
  /// our goal.
  bool cutOffFromGoal(const Grid& without_dead, Cell from) const;
  int step_ = 0;
  bool entered_ = true;
  int blocked_ticks_ = 0;
  /// The robot in the cell we are waiting to enter, and its latest plan version when we noticed.
  std::optional<std::pair<RobotId, std::uint32_t>> occupied_by_;
  int last_tick_done_ = -1;
  int arrival_tick_ = -1;
  int last_plan_failure_tick_ = -1000000;

  // Statistics for the summary.
  int replans_ = 0;
  int revived_peers_ = 0;
  int plan_failures_ = 0;
  int waiting_ticks_ = 0;
  std::map<std::string, int> waiting_by_reason_;  // ticks, by why we could not move
  // Yielding: how long each peer has waited for the cell we stay in, and whom we plan for.
  std::map<RobotId, int> waiting_for_us_;
  int last_yield_check_tick_ = -1;
  std::optional<RobotId> yielding_to_;
  std::int64_t rejected_samples_ = 0;
  std::int64_t messages_sent_ = 0;
  std::int64_t messages_received_ = 0;
  double planning_time_s_ = 0.0;
  std::map<std::string, std::int64_t> rejected_by_reason_;
  std::ofstream trajectory_;

  // Task market (scenarios with tasks; robot_agent/market_agent.hpp): the cells to visit before
  // the goal, and those the current plan was made for.
  std::unique_ptr<MarketAgent> market_;
  std::vector<Cell> planned_waypoints_;
  bool marketReplanDue() const;
};

}  // namespace mrp::agent
