#include "mrp/sim/fleet_sim.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <random>
#include <set>

#include "mrp/agent/leases.hpp"
#include "mrp/agent/peer_updates.hpp"
#include "mrp/agent/reservation_builder.hpp"
#include "mrp/agent/sample_checks.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/explore/exploration_verdict.hpp"
#include "mrp/explore/line_of_sight.hpp"
#include "mrp/partition.hpp"
#include "mrp/run_failure.hpp"
#include "mrp/run_verdict.hpp"
#include "mrp/start_gate.hpp"
#include "mrp/tick_limit.hpp"
#include "mrp/trajectory_log.hpp"

namespace mrp::sim {

namespace {

using agent::AgentCore;
using agent::Message;

/// 2026-01-01 00:00 UTC: the virtual clock starts on the real timeline (epochs are checked
/// against it).
const Time kOrigin = Time(std::chrono::seconds(1767225600));

class FleetSimulation {
 public:
  FleetSimulation(const Scenario& scenario, const SimOptions& options);
  SimResult run();

 private:
  int n() const { return static_cast<int>(scenario_.robots.size()); }
  int runnerEndpoint() const { return n(); }
  void launch(int i, Time now);
  void deliver(int to, const Message& m, const agent::Sender& from, Time at);
  void runnerReceive(const Message& m, Time at);
  void step(int i, Time now);
  void schedule(int i, Time at);
  /// The virtual mrp-run: true once the run is over.
  bool runnerPoll(Time now);
  void reportProgress(Time now);
  bool startIfReady(Time now);
  bool watchExecution(Time now);
  bool everyoneDone(int tick) const;
  /// Whether the dead cut robot `id` at `from` off from its goal (runner's view of the dead).
  /// `dead` sorted.
  bool cutOff(RobotId id, Cell from, Cell goal, const std::vector<Cell>& dead) const;
  /// The tick limit and idle limit of mrp-run (mrp/tick_limit.hpp), from the plans at GO.
  ProgressWatch progressWatch(int planned_makespan) const;
  bool limitReached(int tick);
  void finish(SimResult& result);
  void judgeExploration(SimResult& result) const;

  const Scenario& scenario_;
  SimOptions options_;
  std::vector<PartitionFault> partitions_;
  SimNetwork network_;
  std::mt19937_64 rng_;
  std::vector<std::unique_ptr<AgentCore>> cores_;
  std::vector<TrajectoryLog> logs_;
  std::vector<nlohmann::json> summaries_;
  std::vector<std::uint32_t> plans_before_start_;
  std::vector<Time> wake_of_;
  std::set<std::pair<Time, int>> wakes_;
  std::vector<int> touched_;
  std::vector<char> is_touched_;
  // The virtual runner: what it hears, when it launched, GO, kills, the end.
  agent::FleetIds fleet_;
  agent::SampleLimits limits_;
  std::map<RobotId, PeerView> seen_by_runner_;
  std::optional<TickClock> clock_;
  Time launched_at_{};
  Time next_poll_{};
  std::map<RobotId, int> killed_;
  mutable std::vector<Cell> cut_off_dead_;                    // cutOff's view of the dead
  mutable std::map<RobotId, std::pair<Cell, bool>> cut_off_;  // its answers for that view
  std::vector<bool> launched_;
  std::optional<ProgressWatch> progress_;
  int all_done_since_ = -1;
  std::string failure_;
  bool tick_limit_reached_ = false;
  int final_tick_ = -1;
  double planned_s_ = -1.0;
  std::map<TaskId, int> completions_;
  std::int64_t core_steps_ = 0;
  Stopwatch wall_;
  double next_progress_s_ = -1.0;  // the first report after progress_every_s
};

FleetSimulation::FleetSimulation(const Scenario& scenario, const SimOptions& options)
    : scenario_(scenario),
      options_(options),
      partitions_(scenario.faults.partitions),
      network_(static_cast<int>(scenario.robots.size()) + 1, options.network),
      rng_(options.network.seed * 7919 + 17) {
  partitions_.insert(partitions_.end(), options.partitions.begin(), options.partitions.end());
  cores_.resize(static_cast<std::size_t>(n()));
  logs_.resize(static_cast<std::size_t>(n()));
  summaries_.resize(static_cast<std::size_t>(n()));
  plans_before_start_.resize(static_cast<std::size_t>(n()));
  wake_of_.assign(static_cast<std::size_t>(n()), Time::max());
  is_touched_.assign(static_cast<std::size_t>(n()), 0);
  launched_.assign(static_cast<std::size_t>(n()), false);
  std::vector<RobotId> ids;
  for (int i = 0; i < n(); ++i) {
    const RobotSpec& r = scenario.robots[static_cast<std::size_t>(i)];
    ids.push_back(r.id);
    seen_by_runner_[r.id].id = r.id;
    logs_[static_cast<std::size_t>(i)] = {
        r.id, scenario.grid.cellOf(r.start), scenario.grid.cellOf(r.goal), {}};
  }
  fleet_ = agent::FleetIds(std::move(ids));
  limits_ = {&scenario.grid, &fleet_, std::max(10000, 4 * scenario.grid.size()), 1000};
  std::vector<double> loss(static_cast<std::size_t>(n()) + 1, options.network.loss);
  for (const auto& [id, p] : options.robot_loss)
    loss[static_cast<std::size_t>(scenario.indexOf(id))] = p;
  network_.setSenderLoss(std::move(loss));
  if (!partitions_.empty()) {
    network_.setLinkDown([this](int from, int to, Time at) {
      if (!clock_ || from == runnerEndpoint() || to == runnerEndpoint()) return false;
      const int tick = clock_->tickAt(at);
      return tick >= 0 &&
             partitioned(partitions_, scenario_.robots[static_cast<std::size_t>(from)].id,
                         scenario_.robots[static_cast<std::size_t>(to)].id, tick);
    });
  }
  network_.setAddressee([this](const Message& m) -> std::optional<int> {
    const auto* k = std::get_if<MarketMessage>(&m);
    if (k == nullptr || (k->kind != MarketMsgKind::Bid && k->kind != MarketMsgKind::Decline))
      return std::nullopt;
    const int index = scenario_.indexOf(k->to);
    return index < 0 ? runnerEndpoint() : index;  // to nobody that exists: the runner drops it
  });
}

void FleetSimulation::launch(int i, Time now) {
  const RobotSpec& r = scenario_.robots[static_cast<std::size_t>(i)];
  agent::AgentOptions o;
  o.patience_ticks = options_.patience_ticks;
  o.join_late = r.launch_tick > 0;
  double link_loss = options_.network.loss;
  for (const auto& [id, p] : options_.robot_loss)
    link_loss = std::max(link_loss, p);
  o.liveliness_lease = agent::livelinessLease(scenario_.step_ms, n() + 8, link_loss);
  o.plan_time_limit_s = 0.0;  // reproducible: no wall-clock limit
  if (scenario_.explore.enabled) {
    o.sensor = explore::simulatedSensor(scenario_.grid,
                                        explore::SensorModel{scenario_.explore.sensor_range});
  }
  cores_[static_cast<std::size_t>(i)] = std::make_unique<AgentCore>(scenario_, r.id, o, now);
  launched_[static_cast<std::size_t>(i)] = true;
  network_.join(i, now);
  schedule(i, now);
}

void FleetSimulation::schedule(int i, Time at) {
  Time& current = wake_of_[static_cast<std::size_t>(i)];
  if (current != Time::max()) wakes_.erase({current, i});
  current = at;
  if (at != Time::max()) wakes_.insert({at, i});
}

void FleetSimulation::deliver(int to, const Message& m, const agent::Sender& from, Time at) {
  if (to == runnerEndpoint()) return runnerReceive(m, at);
  AgentCore* core = cores_[static_cast<std::size_t>(to)].get();
  if (core == nullptr) return;
  core->receive(m, from, at);
  if (core->hasNews() && !is_touched_[static_cast<std::size_t>(to)]) {
    is_touched_[static_cast<std::size_t>(to)] = 1;
    touched_.push_back(to);
  }
}

void FleetSimulation::runnerReceive(const Message& m, Time at) {
  const int tick = -1;  // the runner checks samples as mrp-run's monitor does
  if (const auto* r = std::get_if<agent::ReservationMsg>(&m)) {
    if (!agent::checkReservation(*r, limits_, tick))
      agent::recordReservation(seen_by_runner_.at(r->robot), *r);
  } else if (const auto* s = std::get_if<agent::StateMsg>(&m)) {
    if (!agent::checkState(*s, limits_, tick))
      agent::recordState(seen_by_runner_.at(s->robot), *s, at);
  }
}

void FleetSimulation::step(int i, Time now) {
  AgentCore& core = *cores_[static_cast<std::size_t>(i)];
  ++core_steps_;
  const Time wake = core.step(now);
  for (agent::Output& o : core.takeOutput()) {
    if (auto* m = std::get_if<Message>(&o)) {
      if (!clock_) {
        if (const auto* r = std::get_if<agent::ReservationMsg>(m); r && r->robot == core.id())
          ++plans_before_start_[static_cast<std::size_t>(i)];
      }
      network_.send(i, *m, now);
    } else if (const auto* t = std::get_if<agent::ExecutedTick>(&o)) {
      logs_[static_cast<std::size_t>(i)].entries.push_back(
          {t->tick, t->cell, t->plan_version, t->step});
    } else if (const auto* e = std::get_if<agent::TaskEvent>(&o)) {
      if (e->kind == agent::TaskEvent::Kind::Done) ++completions_[e->task];
    } else if (const auto* n = std::get_if<agent::LogNote>(&o);
               n && n->log == agent::LogNote::Log::Event) {
      // The robots' own log lines, one level below the processes' (a fleet says a lot).
      spdlog::log(n->detail ? spdlog::level::trace : spdlog::level::debug, "robot {} tick {}: {}",
                  core.id(), clock_ ? clock_->tickAt(now) : -1, n->text);
    }
  }
  schedule(i, core.finished() ? Time::max() : std::max(wake, now + Duration(1)));
}

bool FleetSimulation::startIfReady(Time now) {
  std::vector<RobotId> initial;
  for (const RobotSpec& r : scenario_.robots)
    if (r.launch_tick == 0) initial.push_back(r.id);
  if (fleetReadyToStart(seen_by_runner_, initial)) {
    planned_s_ = std::chrono::duration<double>(now - launched_at_).count();
    int planned_makespan = 0;
    for (const auto& [id, p] : seen_by_runner_)
      if (const TimedPath* plan = p.latestPlan())
        planned_makespan = std::max(planned_makespan, plan->arrivalTick());
    progress_.emplace(progressWatch(planned_makespan));
    // GO, a little ahead so every robot hears it before tick 0.
    const Duration step = std::chrono::milliseconds(scenario_.step_ms);
    const Time epoch = now + std::max<Duration>(std::chrono::milliseconds(500), 2 * step);
    clock_ = TickClock(epoch, std::chrono::milliseconds(scenario_.step_ms));
    network_.send(runnerEndpoint(), agent::ControlMsg{agent::ControlCommand::Go, unixMs(epoch)},
                  now);
    return false;
  }
  if (now - launched_at_ > options_.start_timeout) {
    failure_ =
        "no acknowledged conflict-free plan for every robot within " +
        std::to_string(
            std::chrono::duration_cast<std::chrono::seconds>(options_.start_timeout).count()) +
        " s: " + startBlocker(seen_by_runner_, initial);
    return true;
  }
  return false;
}

bool FleetSimulation::cutOff(RobotId id, Cell from, Cell goal,
                             const std::vector<Cell>& dead) const {
  // Polled several times a tick: one search per robot, cell and view of the dead.
  if (dead != cut_off_dead_) {
    cut_off_dead_ = dead;
    cut_off_.clear();
  }
  const auto known = cut_off_.find(id);
  if (known != cut_off_.end() && known->second.first == from) return known->second.second;
  std::vector<Cell> blocked = dead;
  std::erase(blocked, from);
  const bool cut = !DistanceTable(scenario_.grid.withBlocked(blocked), goal).reachable(from);
  cut_off_[id] = {from, cut};
  return cut;
}

bool FleetSimulation::everyoneDone(int tick) const {
  // Where the others believe the dead robots may be, by the rule they use.
  std::vector<Cell> dead;
  for (const auto& [id, t] : killed_)
    for (const Cell c : seen_by_runner_.at(id).deadCells())
      dead.push_back(c);
  std::sort(dead.begin(), dead.end());
  for (int i = 0; i < n(); ++i) {
    const RobotSpec& r = scenario_.robots[static_cast<std::size_t>(i)];
    if (killed_.count(r.id)) continue;
    if (r.launch_tick > std::max(tick, 0)) return false;
    const PeerView& p = seen_by_runner_.at(r.id);
    if (!p.has_state) return false;
    const Cell goal = scenario_.grid.cellOf(r.goal);
    if (p.status == PeerStatus::Arrived) continue;
    // Cut off from its goal, it is done once parked (an explorer may still map what it
    // reaches, a market robot do its tasks).
    if (dead.empty() || p.cell == kNoCell || !agent::parkedForGood(p)) return false;
    if (std::binary_search(dead.begin(), dead.end(), goal)) continue;
    if (!cutOff(r.id, p.cell, goal, dead)) return false;
  }
  return scenario_.tasks.empty() || completions_.size() == scenario_.tasks.size();
}

bool FleetSimulation::watchExecution(Time now) {
  const int tick = clock_->tickAt(now);
  for (int i = 0; i < n(); ++i) {
    const RobotSpec& r = scenario_.robots[static_cast<std::size_t>(i)];
    if (!launched_[static_cast<std::size_t>(i)] && r.launch_tick > 0 && tick >= r.launch_tick)
      launch(i, now);
  }
  for (const auto& [id, at] : options_.kills) {
    const int i = scenario_.indexOf(id);
    if (tick < at || killed_.count(id) || i < 0 || !cores_[static_cast<std::size_t>(i)]) continue;
    // No goodbye: the robot stops where it is.
    summaries_[static_cast<std::size_t>(i)] = cores_[static_cast<std::size_t>(i)]->summary();
    cores_[static_cast<std::size_t>(i)].reset();
    schedule(i, Time::max());
    network_.kill(i, now);
    killed_[id] = tick;
  }
  if (tick >= 0 && everyoneDone(tick)) {
    if (all_done_since_ < 0) all_done_since_ = tick;
  } else {
    all_done_since_ = -1;
  }
  if (all_done_since_ >= 0 && tick >= all_done_since_ + 2) {
    final_tick_ = tick;
    return true;
  }
  return limitReached(tick);
}

ProgressWatch FleetSimulation::progressWatch(int planned_makespan) const {
  TickLimitInputs in;
  in.planned_makespan = planned_makespan;
  in.link_loss = options_.network.loss;
  for (const auto& [id, p] : options_.robot_loss)
    in.link_loss = std::max(in.link_loss, p);
  in.patience_ticks = options_.patience_ticks;
  in.partitions = partitions_;
  in.kills = options_.kills;
  const int fixed = options_.max_ticks > 0 ? options_.max_ticks : scenario_.max_ticks;
  return ProgressWatch(scenario_, in, deriveTickLimit(scenario_, in, fixed));
}

bool FleetSimulation::limitReached(int tick) {
  std::vector<Cell> cells;
  for (const RobotSpec& r : scenario_.robots) {
    const PeerView& p = seen_by_runner_.at(r.id);
    cells.push_back(p.has_state ? p.cell : kNoCell);
  }
  int done = 0;
  for (const auto& [task, times] : completions_)
    done += times;
  progress_->observe(tick, cells, done);
  const StopCause cause = progress_->stopCause(tick);
  if (cause == StopCause::None) return false;
  failure_ = progress_->describe(cause, tick);
  tick_limit_reached_ = true;
  final_tick_ = tick;
  return true;
}

void FleetSimulation::reportProgress(Time now) {
  if (!options_.progress) return;
  const double wall = wall_.seconds();
  if (next_progress_s_ < 0.0) next_progress_s_ = options_.progress_every_s;
  if (wall < next_progress_s_) return;
  next_progress_s_ = wall + options_.progress_every_s;
  SimProgress p;
  p.virtual_s = std::chrono::duration<double>(now - kOrigin).count();
  p.tick = clock_ ? clock_->tickAt(now) : -1;
  for (const auto& core : cores_)
    p.arrived += core && core->arrived();
  p.robots = n();
  p.deliveries = network_.stats().deliveries;
  p.wall_s = wall;
  options_.progress(p);
}

bool FleetSimulation::runnerPoll(Time now) {
  next_poll_ = now + options_.runner_poll;
  reportProgress(now);
  if (!clock_) return startIfReady(now);
  return watchExecution(now);
}

SimResult FleetSimulation::run() {
  network_.join(runnerEndpoint(), kOrigin);
  launched_at_ = kOrigin;
  std::uniform_int_distribution<std::int64_t> spread(0, options_.launch_spread.count());
  std::vector<std::pair<Time, int>> launches;
  for (int i = 0; i < n(); ++i) {
    if (scenario_.robots[static_cast<std::size_t>(i)].launch_tick == 0)
      launches.push_back({kOrigin + Duration(spread(rng_)), i});
  }
  std::sort(launches.begin(), launches.end());
  std::size_t next_launch = 0;
  next_poll_ = kOrigin;
  const auto deliver = [this](int to, const Message& m, const agent::Sender& from, Time at) {
    this->deliver(to, m, from, at);
  };
  const auto lost = [this](int to, std::uint64_t writer, Time at) {
    if (to == runnerEndpoint() || !cores_[static_cast<std::size_t>(to)]) return;
    cores_[static_cast<std::size_t>(to)]->writerLost(writer, agent::WriterLoss::LivelinessLost, at);
    if (!is_touched_[static_cast<std::size_t>(to)]) {
      is_touched_[static_cast<std::size_t>(to)] = 1;
      touched_.push_back(to);
    }
  };
  for (;;) {
    Time now = std::min(
        {network_.nextEvent(), next_poll_, wakes_.empty() ? Time::max() : wakes_.begin()->first,
         next_launch < launches.size() ? launches[next_launch].first : Time::max()});
    while (next_launch < launches.size() && launches[next_launch].first <= now)
      launch(launches[next_launch++].second, now);
    network_.deliverDue(now, deliver, lost);
    if (now >= next_poll_ && runnerPoll(now)) break;
    while (!wakes_.empty() && wakes_.begin()->first <= now) {
      const int i = wakes_.begin()->second;
      schedule(i, Time::max());
      if (!is_touched_[static_cast<std::size_t>(i)]) {
        is_touched_[static_cast<std::size_t>(i)] = 1;
        touched_.push_back(i);
      }
    }
    std::sort(touched_.begin(), touched_.end());
    for (const int i : std::exchange(touched_, {})) {
      is_touched_[static_cast<std::size_t>(i)] = 0;
      if (cores_[static_cast<std::size_t>(i)]) step(i, now);
    }
  }
  SimResult result;
  finish(result);
  result.wall_s = wall_.seconds();
  return result;
}

void FleetSimulation::finish(SimResult& result) {
  // The same judgement as mrp-run's, from the same kind of evidence.
  RunEvidence evidence;
  int horizon = std::max(final_tick_, 0);
  for (const TrajectoryLog& log : logs_)
    if (!log.entries.empty()) horizon = std::max(horizon, log.entries.back().tick);
  for (const TrajectoryLog& log : logs_)
    evidence.executed.push_back(executedPath(log, horizon));
  for (const auto& [id, tick] : killed_) {
    KilledRobot& k = evidence.killed[id];
    k.tick = tick;
    k.dead_cells = seen_by_runner_.at(id).deadCells();
    for (const auto& [version, plan] : seen_by_runner_.at(id).plans)
      k.planned_cells.insert(k.planned_cells.end(), plan.cells.begin(), plan.cells.end());
  }
  for (int i = 0; i < n(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (cores_[k]) summaries_[k] = cores_[k]->summary();
    if (!summaries_[k].is_object()) summaries_[k] = nlohmann::json::object();  // never launched
    for (const auto& c : summaries_[k].value("dead_cells", nlohmann::json::array()))
      evidence.believed_dead[scenario_.robots[k].id].push_back(c.get<Cell>());
    evidence.waits[scenario_.robots[k].id] = robotWaits(summaries_[k]);
  }
  evidence.task_completions = completions_;
  evidence.failure = failure_;
  evidence.tick_limit_reached = tick_limit_reached_;
  result.verdict = judgeRun(scenario_, evidence);
  result.executed = std::move(evidence.executed);
  result.planned_s = planned_s_;
  result.final_tick = final_tick_;
  for (int i = 0; i < n(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    SimRobotResult robot;
    robot.id = scenario_.robots[k].id;
    robot.status = toString(result.verdict.robots[k].outcome);
    if (killed_.count(robot.id)) robot.kill_tick = killed_.at(robot.id);
    robot.plans_before_start = plans_before_start_[k];
    robot.summary = summaries_[k];
    result.planning_time_s += robot.summary.value("planning_time_s", 0.0);
    if (const TimedPath* plan = seen_by_runner_.at(robot.id).latestPlan())
      result.planned_sum_of_costs += plan->arrivalTick();
    result.robots.push_back(std::move(robot));
  }
  result.network = network_.stats();
  result.core_steps = core_steps_;
  if (scenario_.explore.enabled) judgeExploration(result);
}

void FleetSimulation::judgeExploration(SimResult& result) const {
  explore::ExplorationEvidence e;
  for (const auto& core : cores_) {
    if (!core || !core->belief()) continue;
    e.beliefs.emplace(core->id(), *core->belief());
    if (core->cell() != kNoCell) e.survivor_cells.push_back(core->cell());
    for (const Cell c : core->peers().deadCells(kNoCell))
      e.believed_dead.push_back(c);
  }
  // Every robot's summary, the dead ones' taken at the kill (finish() has them all).
  for (const nlohmann::json& summary : summaries_)
    explore::addSummary(e, summary, scenario_.grid.width(), scenario_.grid.height());
  e.final_tick = final_tick_;
  std::vector<RobotId> ids;
  for (const RobotSpec& r : scenario_.robots)
    ids.push_back(r.id);
  explore::addDistances(e, ids, result.executed);
  const explore::ExplorationVerdict v = explore::judgeExploration(scenario_.grid, e);
  result.exploration_ok = v.ok && v.explored_tick >= 0;
  result.exploration = v.toJson();
}

}  // namespace

nlohmann::json SimResult::toJson(const Scenario& scenario) const {
  nlohmann::json robots_json = nlohmann::json::array();
  for (const SimRobotResult& r : robots) {
    robots_json.push_back(
        {{"id", r.id},
         {"status", r.status},
         {"plans_before_start", r.plans_before_start},
         {"replans", r.summary.value("replans", 0)},
         {"messages_sent", r.summary.value("messages_sent", 0)},
         {"planning_time_s", r.summary.value("planning_time_s", 0.0)},
         {"plan_failures", r.summary.value("plan_failures", 0)},
         {"waiting_ticks", r.summary.value("waiting_ticks", 0)},
         {"waiting_by_reason", r.summary.value("waiting_by_reason", nlohmann::json::object())},
         {"waiting_for", r.summary.value("waiting_for", nlohmann::json(nullptr))},
         {"repairs_led", r.summary.value("repairs_led", 0)},
         {"repairs_adopted", r.summary.value("repairs_adopted", 0)}});
  }
  nlohmann::json sent_by_topic = nlohmann::json::object();
  const std::array<const char*, kTopics> topics = {
      "reservations",      "states", "dead_reports", "control",     "plan_requests",
      "coordinated_plans", "market", "repairs",      "observations"};
  for (std::size_t t = 0; t < kTopics; ++t)
    sent_by_topic[topics[t]] = network.sent_by_topic[t];
  const RunVerdict& v = verdict;
  nlohmann::json out = {{"scenario", scenario.name},
                        {"robots_count", scenario.robots.size()},
                        {"success", v.success},
                        {"failure", v.failure},
                        {"planned_s", planned_s},
                        {"final_tick", final_tick},
                        {"arrived", v.arrived},
                        {"killed", v.killed},
                        {"goal_unreachable", v.goal_unreachable},
                        {"collisions", v.conflicts.size()},
                        {"sum_of_costs", v.sum_of_costs},
                        {"planned_sum_of_costs", planned_sum_of_costs},
                        {"makespan", v.makespan},
                        {"tasks", scenario.tasks.size()},
                        {"tasks_done", v.tasks_done},
                        {"tasks_lost", v.tasks_lost},
                        {"tasks_doubled", v.tasks_doubled},
                        {"tasks_impossible", v.tasks_impossible},
                        {"messages_sent", network.sent},
                        {"messages_by_topic", sent_by_topic},
                        {"deliveries", network.deliveries},
                        {"transmissions_lost", network.lost},
                        {"transmissions_cut", network.cut},
                        {"samples_superseded", network.superseded},
                        {"planning_time_s", planning_time_s},
                        {"wall_s", wall_s},
                        {"core_steps", core_steps},
                        {"robots", robots_json}};
  if (!exploration.is_null()) {
    out["exploration"] = exploration;
    out["success"] = success();
  }
  return out;
}

SimResult simulateFleet(const Scenario& scenario, const SimOptions& options) {
  return FleetSimulation(scenario, options).run();
}

}  // namespace mrp::sim
