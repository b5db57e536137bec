// One robot's whole decision logic as a clock-free, transport-free state machine: asynchronous
// decentralized prioritized planning (ADPP, Cap et al., T-ASE 2015) with SIPP against the
// reservations of higher-priority robots, plan switches acknowledged by every live peer, moves
// gated by precedence and fencing, failure detection with quorum and dead reports, the
// coordinated mode, patience, escapes and yielding, and a behaviour that says what the robot
// wants (go to its goal, do market tasks). See docs/design.md section 9.
//
// It takes received samples and the current time, and returns the samples to publish and what
// the robot did. robot_agent/ carries it over DDS in one process per robot; the simulator
// (mrp/sim/fleet_sim.hpp) runs many of them over a simulated network on a virtual clock.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mrp/agent/behaviour.hpp"
#include "mrp/agent/coordinator_client.hpp"
#include "mrp/agent/delivery_watch.hpp"
#include "mrp/agent/execution_gate.hpp"
#include "mrp/agent/failure_detector.hpp"
#include "mrp/agent/joint_repair.hpp"
#include "mrp/agent/messages.hpp"
#include "mrp/agent/outbox.hpp"
#include "mrp/agent/peer_table.hpp"
#include "mrp/agent/plan_switch.hpp"
#include "mrp/agent/sample_checks.hpp"
#include "mrp/agent/team_robots.hpp"
#include "mrp/agent/wait_for.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/explore/belief_map.hpp"
#include "mrp/scenario.hpp"
#include "mrp/team/perception_check.hpp"
#include "mrp/tick_clock.hpp"

namespace mrp::agent {

struct AgentOptions {
  /// Ticks a robot may be blocked before it replans around the robots in its way.
  int patience_ticks = 8;
  /// Started after the others: off the map until it may enter its start cell.
  bool join_late = false;
  /// The transport's liveliness lease on state samples (mrp/agent/leases.hpp).
  std::chrono::milliseconds liveliness_lease{1000};
  /// Ask the coordinator for a plan and wait this long for it before planning by ourselves.
  bool coordinated = false;
  std::chrono::milliseconds coordinator_wait{10000};
  /// Stop by itself after this tick (0: only on STOP).
  int max_ticks = 0;
  /// The start of tick 0 when known beforehand (nullopt: from the runner's GO).
  std::optional<Time> epoch;
  /// Wall-clock limit of one planning call in seconds (0: none, for reproducible simulation).
  double plan_time_limit_s = 1.0;
  /// An exploring robot's sensor (scenario.explore): what it sees from a cell. Required there.
  std::function<explore::Observation(Cell)> sensor;
};

/// Counters for the robot's summary.
struct AgentStats {
  int replans = 0;
  int revived_peers = 0;
  int plan_failures = 0;
  int waiting_ticks = 0;
  std::map<std::string, int> waiting_by_reason;  // ticks, by why we could not move
  std::int64_t rejected_samples = 0;
  std::map<std::string, std::int64_t> rejected_by_reason;
  std::int64_t messages_sent = 0;
  std::int64_t messages_received = 0;
  double planning_time_s = 0.0;
  /// Joint repairs of deadlocks we led, and repaired paths we adopted.
  int repairs_led = 0;
  int repairs_adopted = 0;
  /// Deaths we declared: (robot, tick).
  std::vector<std::pair<RobotId, int>> dead_detected;
};

class AgentCore {
 public:
  /// `scenario` must outlive the core. `now`: when the robot's process starts.
  AgentCore(const Scenario& scenario, RobotId self, AgentOptions options, Time now);
  ~AgentCore();
  AgentCore(const AgentCore&) = delete;
  AgentCore& operator=(const AgentCore&) = delete;

  /// A sample received at `now` (any topic; those not for us are ignored).
  void receive(const Message& m, const Sender& from, Time now);
  /// The transport reports a writer gone (its liveliness expired, or it left).
  void writerLost(std::uint64_t writer, WriterLoss why, Time now);
  /// Beside teams: the world model's view of the robots around us (mrp/agent/team_robots.hpp;
  /// views of other robots are ignored, bad ones rejected).
  void see(const team::PerceptionSample& p);
  /// Something arrived since the last step: step again now rather than at the wake time.
  bool hasNews() const { return news_; }

  /// Makes the robot's decisions at `now`. Returns the time by which it must be called again
  /// at the latest (earlier when hasNews()).
  Time step(Time now);
  /// What to publish and record since the last call, in order.
  std::vector<Output> takeOutput() { return outbox_.take(); }
  /// STOP received, or past max_ticks: the robot is done.
  bool finished() const { return finished_; }

  RobotId id() const { return self_.id; }
  Cell cell() const { return progress_.heldCell(); }
  bool arrived() const;
  int lastTickDone() const { return last_tick_done_; }
  std::optional<TickClock> clock() const { return clock_; }
  const PlanSwitch& plans() const { return plans_; }
  const PeerTable& peers() const { return peers_; }
  const AgentStats& stats() const { return stats_; }
  const Behaviour& behaviour() const { return *behaviour_; }
  /// An explorer's belief of the map (null for the other behaviours).
  const explore::BeliefMap* belief() const;
  /// The summary the runner reads (robot-ID.summary.json), less the transport's counters.
  nlohmann::json summary() const;

 private:
  // Receiving (agent_core.cpp).
  void onReservation(const ReservationMsg& r, const Sender& from, Time now);
  void onState(const StateMsg& s, const Sender& from, Time now);
  /// The team robots we see, for the execution gate and the planner (null: no teams).
  const TeamRobots* teamsBeside() const { return team_robots_.empty() ? nullptr : &team_robots_; }
  void onDeadReport(const DeadReportMsg& r, const Sender& from, Time now);
  void onControl(const ControlMsg& c, Time now);
  void onCoordinatedPlan(const CoordinatedPlanMsg& p, Time now);
  void onRepair(const RepairMsg& m, const Sender& from, Time now);
  /// True for a sample about us (ours, echoed back, or forged: that one is counted as rejected).
  bool carriesOurId(RobotId id, const Sender& from);
  void reject(const std::string& reason);
  void declared(const std::vector<RobotId>& dead, Time now);

  // Time (agent_core.cpp).
  int tickAt(Time now) const { return clock_ ? clock_->tickAt(now) : -1; }
  bool started(Time now) const { return tickAt(now) >= 0; }
  void detectSilentPeers(Time now);
  void watchDelivery(Time now);
  /// One pass of the tick in progress: true once the tick is finished.
  bool executeTick(int tick, Time now);
  void finishTick(int tick, const std::optional<MoveBlock>& block, Time now);
  /// Between ticks: publishes news; returns when to look again.
  Time betweenTicks(Time now);
  Duration newsGap() const;

  // Planning (agent_replanning.cpp).
  void replanIfNeeded(int now, Time t);
  bool replanDue(int now);
  bool conflictsWithNewsOfOthers(const OwnPlan& ref, int from);
  /// Coordinated mode before the start: adopt the coordinator's plan, or wait for it. True
  /// while the robot must not plan by itself.
  bool followCoordinator(int now, Time t);
  bool plan(int now, bool escape, bool through_parked = false);
  SingleAgentResult planTowardsCutOffGoal(const ReservationTable& table, Cell anchor,
                                          int anchor_tick, const std::vector<Cell>& waypoints);
  /// The cells we may drive on (the behaviour's known map, or the scenario's) minus the dead's.
  Grid drivableWithoutDead() const;
  /// True if the dead robots' cells (closed in `without_dead`) close every way from `from` to
  /// our goal.
  bool cutOffFromGoal(const Grid& without_dead, Cell from) const;
  /// Planning again would meet the last failure's view: the same plans above us and the same
  /// cells to visit (the planner is deterministic).
  bool failureViewCurrent() const;
  /// A late joiner plans and enters only once it knows where every other robot may be: it
  /// holds the state and executing plan, or a report of the death, of each robot launched no
  /// later than itself and of each one it heard.
  bool knowsTheFleet() const;
  /// Not on the map yet, and a dead robot may hold our start: we can never enter.
  bool startHeldByDead() const;
  /// A peer that has waited `patience` / 2 ticks to enter the cell where we stay for good.
  std::optional<RobotId> peerWaitingForOurCell(int now);
  Deadline planDeadline(double seconds) const;

  // Deadlocks (agent_repair.cpp).
  /// What we wait for at the end of a tick (published in our state).
  void noteWait(int tick, const std::optional<MoveBlock>& block, bool moved);
  /// Leads, joins or ends a joint repair. True while we hold still for one.
  bool repairStep(int now, Time t);
  void startRepairIfDeadlocked(int now, Time t);
  void leadRepair(int now, Time t);
  void endRepairWithoutPlan(Time t);
  void adoptRepair(const JointRepair::Order& order, int now);
  void enterAfterRepair(const JointRepair::Order& order, int now);
  /// Proposes and publishes a repair's path as our newest plan; its version.
  std::uint32_t proposeJoint(TimedPath path);
  std::vector<RepairAgent> repairAgents() const;
  bool preStartStuck(Time t) const;
  /// Steps from `from` to `target` (exact to the goal; Manhattan to a waypoint).
  int distanceTo(Cell target, Cell from) const;
  JointRepair::Timeouts repairTimeouts() const;
  WaitBounds waitBounds() const;
  /// Where our current leg ends: the next waypoint, else the goal.
  Cell legTarget() const;
  /// Our newest plan is a repair's joint path, not yet walked to its end.
  bool jointHeld() const;
  /// A peer's plan we hold is one that a joint repair we adopted replaces.
  bool repairStale(const PeerView& p) const;

  // Publishing (agent_core.cpp).
  void publishReservation(const OwnPlan& plan);
  void publishState(int tick, Time now);
  bool settled() const;
  /// The newest plan was made against the plans above us we hold now (cached: the comparison
  /// is asked several times a step and the maps have an entry per robot above us).
  bool basisIsCurrent() const;
  /// Something our last state sample did not say yet (an ack, a new plan, settledness).
  bool unpublishedNews() const;
  PlanView planView() const;

  const Scenario& scenario_;
  /// An explorer knows the map's size only: every cell may be free as far as samples go (its
  /// own moves keep to the cells it knows free, mrp/agent/explore_behaviour.hpp).
  Grid map_outline_;
  const Grid& grid_;
  Agent self_;
  AgentOptions options_;
  DistanceTable distances_;  // to our goal
  PriorityKey priority_;
  // The robot knows the fleet's ids (to reject strangers) but nothing else of the others. The
  // fleet is the planning robots: team robots plan nothing and are kept clear of on their own.
  FleetIds fleet_;
  TeamRobots team_robots_;
  FleetIds all_robots_;  // planning and team robots: the ids a view may name
  SampleLimits limits_;

  std::optional<TickClock> clock_;
  PeerTable peers_;
  FailureDetector detector_;
  DeliveryWatch delivery_;
  Time delivery_checked_at_{};
  PlanSwitch plans_;
  Progress progress_;
  CoordinatorClient coordinator_;
  std::unique_ptr<Behaviour> behaviour_;
  std::vector<Cell> planned_waypoints_;  // the behaviour's cells the newest plan was made for
  Outbox outbox_;
  AgentStats stats_;

  Time created_at_;
  bool news_ = true;
  bool finished_ = false;
  bool ack_due_ = true;
  bool published_settled_ = false;
  std::uint32_t published_latest_version_ = 0;
  Time last_state_publish_{};
  // The tick in progress and the cell the robot was in when it began.
  int tick_in_progress_ = -1;
  Cell cell_before_tick_ = kNoCell;
  int last_tick_done_ = -1;
  BlockMemo block_memo_;  // the tick's block, while the robot behind it does not change
  int arrival_tick_ = -1;
  // By reporter: the robots its last dead report listed (the next one replaces that list).
  std::map<RobotId, std::set<RobotId>> listed_dead_by_;
  // Replanning triggers.
  std::uint32_t checked_version_ = 0;  // own plan version last checked for conflicts
  bool conflict_unresolved_ = false;
  bool revived_since_plan_ = false;  // a peer we had declared dead reported again
  int last_cut_off_check_tick_ = -1;
  int last_plan_failure_tick_ = -1000000;
  std::uint64_t failure_view_stamp_ = 0;  // the plans above us at that failure
  std::vector<Cell> failure_waypoints_;   // and the cells the behaviour wanted to visit
  bool last_plan_failed_ = false;
  // Yielding: how long each peer has waited for the cell we stay in, and whom we plan for.
  std::map<RobotId, int> waiting_for_us_;
  int last_yield_check_tick_ = -1;
  std::optional<RobotId> yielding_to_;
  // Deadlocks: what we wait for, the repair we lead or hold still for, what it replaced.
  WaitInfo waiting_;
  int stuck_ticks_ = 0;  // ticks without a step closer to the target than ever before
  Cell stuck_target_ = kNoCell;
  int best_distance_ = 0;
  JointRepair repair_;
  std::optional<JointRepair::Order> repair_order_;
  std::map<RobotId, std::uint32_t> repair_stale_;
  std::uint32_t joint_version_ = 0;
  Time repair_backoff_until_{};
  std::int64_t repair_budget_ = 20000;  // LaCAM iterations; doubles after a failed solve
  bool replan_after_repair_ = false;
  RepairId published_frozen_for_;
  mutable std::pair<std::uint64_t, std::uint64_t> basis_checked_{~0ull, ~0ull};
  mutable bool basis_current_ = false;
};

}  // namespace mrp::agent
