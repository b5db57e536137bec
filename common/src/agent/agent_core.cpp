#include "mrp/agent/agent_core.hpp"

#include <algorithm>
#include <sstream>

#include "mrp/agent/explore_behaviour.hpp"
#include "mrp/agent/go_to_goal.hpp"
#include "mrp/agent/market_behaviour.hpp"
#include "mrp/agent/peer_updates.hpp"
#include "mrp/input_error.hpp"

namespace mrp::agent {

namespace {

// A robot's possible cells when dead: its cell and a few steps of each plan version we keep.
constexpr std::size_t kMaxReportedDeadCells = 1 + kMaxKeptVersions * (kUnconfirmedSteps + 2);

Agent agentOf(const Scenario& scenario, RobotId id) {
  const int index = scenario.indexOf(id);
  if (index < 0) {
    throw InputError(scenario.file.string() + ": no robot with id " + std::to_string(id));
  }
  const RobotSpec& r = scenario.robots[static_cast<std::size_t>(index)];
  return {r.id, scenario.grid.cellOf(r.start), scenario.grid.cellOf(r.goal)};
}

PriorityKey priorityOf(const Scenario& scenario, const Agent& self, const DistanceTable& to_goal) {
  if (scenario.planner.order != PriorityOrder::LongestDistanceFirst) return {0, self.id};
  return {static_cast<std::uint64_t>(DistanceTable::kUnreachable - to_goal.at(self.start)),
          self.id};
}

Duration deliveryPatience(const AgentOptions& options, const Scenario& scenario) {
  // DDS repairs a lost sample within a heartbeat or two (one tick); two leases cover heavy loss.
  return std::max<Duration>(2 * options.liveliness_lease,
                            10 * std::chrono::milliseconds(scenario.step_ms));
}

}  // namespace

AgentCore::AgentCore(const Scenario& scenario, RobotId self, AgentOptions options, Time now)
    : scenario_(scenario),
      map_outline_(
          scenario.explore.enabled
              ? Grid(scenario.grid.width(), scenario.grid.height(),
                     std::vector<std::uint8_t>(static_cast<std::size_t>(scenario.grid.size()), 1))
              : Grid()),
      grid_(scenario.explore.enabled ? map_outline_ : scenario.grid),
      self_(agentOf(scenario, self)),
      options_(options),
      distances_(grid_, self_.goal),
      priority_(priorityOf(scenario, self_, distances_)),
      fleet_(FleetIds(scenario.planningRobotIds())),
      team_robots_(scenario),
      all_robots_(scenario.robotIds()),
      peers_(self, fleet_, priority_),
      detector_(self, fleet_.quorum(), options.liveliness_lease),
      delivery_(deliveryPatience(options, scenario)),
      created_at_(now),
      repair_(self, repairTimeouts()) {
  limits_ = {&grid_, &fleet_, std::max(10000, 4 * grid_.size()), 1000};
  if (options_.epoch)
    clock_ = TickClock(*options_.epoch, std::chrono::milliseconds(scenario.step_ms));
  progress_.cell = options_.join_late ? kNoCell : self_.start;
  progress_.entered = !options_.join_late;
  if (options_.coordinated) {
    coordinator_ = CoordinatorClient(now + options_.coordinator_wait);
    outbox_.publish(PlanRequestMsg{self_.id, self_.start, self_.goal});
    ++stats_.messages_sent;
  }
  if (scenario.explore.enabled) {
    if (!options_.sensor) throw std::invalid_argument("an exploring robot needs a sensor");
    behaviour_ = std::make_unique<ExploreBehaviour>(
        grid_.width(), grid_.height(), self_.id, self_.start,
        explore::SensorModel{scenario.explore.sensor_range}, options_.sensor, peers_, priority_,
        scenario.explore.distributed);
  } else if (scenario.tasks.empty()) {
    behaviour_ = std::make_unique<GoToGoal>(grid_, self_.goal, distances_);
  } else {
    behaviour_ = std::make_unique<MarketBehaviour>(scenario, self_.id, self_.start, now);
  }
}

AgentCore::~AgentCore() = default;

const explore::BeliefMap* AgentCore::belief() const {
  const auto* e = dynamic_cast<const ExploreBehaviour*>(behaviour_.get());
  return e != nullptr ? &e->belief() : nullptr;
}

void AgentCore::reject(const std::string& reason) {
  ++stats_.rejected_samples;
  ++stats_.rejected_by_reason[reason];
}

bool AgentCore::carriesOurId(RobotId id, const Sender& from) {
  // Our own samples come back to us; one with our id from another writer is forged.
  if (id != self_.id) return false;
  if (!from.ours) reject("forged own id");
  return true;
}

void AgentCore::receive(const Message& m, const Sender& from, Time now) {
  std::visit(
      [&](const auto& msg) {
        using T = std::decay_t<decltype(msg)>;
        if constexpr (std::is_same_v<T, ReservationMsg>) {
          onReservation(msg, from, now);
        } else if constexpr (std::is_same_v<T, StateMsg>) {
          onState(msg, from, now);
        } else if constexpr (std::is_same_v<T, DeadReportMsg>) {
          onDeadReport(msg, from, now);
        } else if constexpr (std::is_same_v<T, ControlMsg>) {
          onControl(msg, now);
        } else if constexpr (std::is_same_v<T, CoordinatedPlanMsg>) {
          onCoordinatedPlan(msg, now);
        } else if constexpr (std::is_same_v<T, MarketMessage>) {
          if (behaviour_->receive(m, from, now, outbox_)) news_ = true;
        } else if constexpr (std::is_same_v<T, RepairMsg>) {
          onRepair(msg, from, now);
        } else if constexpr (std::is_same_v<T, ObservationMsg>) {
          ++stats_.messages_received;
          if (auto why = checkObservation(msg, limits_)) return reject(*why);
          if (behaviour_->receive(m, from, now, outbox_)) news_ = true;
        }
        // Plan requests are for the coordinator.
      },
      m);
}

void AgentCore::onReservation(const ReservationMsg& r, const Sender& from, Time now) {
  ++stats_.messages_received;
  if (team_robots_.contains(r.robot)) return;  // a team leader's route, for the other leaders
  if (carriesOurId(r.robot, from)) return;
  if (auto why = checkReservation(r, limits_, tickAt(now))) return reject(*why);
  PeerView& p = peers_.peer(r.robot);
  peers_.noteWriter(from.writer, p.id);
  peers_.markHigherDirty(p.id);  // as it was: it may leave the robots above us
  if (!recordReservation(p, r)) return;
  peers_.reindex(p.id);
  detector_.noteNews(p.id);
  peers_.markChanged(p.id);
  news_ = true;
  ack_due_ = true;
}

void AgentCore::onState(const StateMsg& s, const Sender& from, Time now) {
  ++stats_.messages_received;
  if (team_robots_.contains(s.robot)) return;  // we see team robots (see): no peer of ours
  if (carriesOurId(s.robot, from)) return;
  if (auto why = checkState(s, limits_, tickAt(now))) return reject(*why);
  PeerView& p = peers_.peer(s.robot);
  peers_.noteWriter(from.writer, p.id);
  const std::uint32_t reported_before = p.reported_latest_version;
  const StateUpdate update = recordState(p, s, now);
  if (!update.accepted) return;  // older than what we have
  if (update.progress_changed || update.plans_dropped) peers_.reindex(p.id);
  detector_.noteNews(p.id);
  if (update.plans_dropped || p.reported_latest_version != reported_before)
    peers_.markHigherDirty(p.id);
  // A killed process sends nothing new (each sample reaches a reader once), so a report after
  // we declared the peer dead means it was only starved or its messages were lost.
  if (!p.alive) {
    p.alive = true;
    outbox_.event("robot " + std::to_string(p.id) + ", taken for dead, reports again");
    detector_.noteChange();
    peers_.markChanged(p.id);
    ++stats_.revived_peers;
    revived_since_plan_ = true;
    behaviour_->peerAlive(p.id);
  }
  news_ = true;
}

void AgentCore::see(const team::PerceptionSample& p) {
  if (p.observer != self_.id || team_robots_.empty()) return;  // another robot's view
  ++stats_.messages_received;
  if (auto why = team::checkPerception(p, scenario_.grid, all_robots_)) return reject(*why);
  team_robots_.see(p.seen);
  news_ = true;
}

void AgentCore::onDeadReport(const DeadReportMsg& r, const Sender& from, Time now) {
  ++stats_.messages_received;
  if (carriesOurId(r.reporter, from)) return;
  if (auto why = checkDeadReport(r, limits_, tickAt(now), kMaxReportedDeadCells))
    return reject(*why);
  // Each report replaces the reporter's previous one: a robot it no longer lists reported again.
  // A robot resends its whole list on each death it sees: an entry it repeats is no news (a
  // fleet of 1000 with 50 deaths receives 10^9 such entries).
  std::set<RobotId> listed;
  bool changed = false;
  for (const DeadRobotEntry& d : r.dead) {
    if (d.robot == self_.id) continue;  // we know better
    listed.insert(d.robot);
    PeerView& p = peers_.peer(d.robot);
    if (!p.reported_dead.record(r.reporter, d.knowledge, d.cells)) continue;
    changed = true;
    // Dead before we ever heard it (we joined late): the reports are all we will learn of it.
    if (!p.has_state && p.alive) {
      p.alive = false;
      outbox_.event("robot " + std::to_string(p.id) + " reported dead before we heard it");
      behaviour_->peerDead(p.id, peers_.deadCells(progress_.heldCell()), now, outbox_);
    }
    if (!p.alive) peers_.markChanged(p.id);  // more places where it may be
  }
  // Only the robots its previous report listed can have left the list (a loop over the fleet
  // per report was cubic in the fleet's size).
  std::set<RobotId>& before = listed_dead_by_[r.reporter];
  for (const RobotId id : before) {
    PeerView* p = peers_.find(id);
    if (!listed.count(id) && p != nullptr) changed |= p->reported_dead.erase(r.reporter);
  }
  before = std::move(listed);
  if (!changed) return;
  detector_.noteChange();
  news_ = true;
}

void AgentCore::onControl(const ControlMsg& c, Time now) {
  ++stats_.messages_received;
  if (c.command == ControlCommand::Go) {
    if (!plausibleEpoch(c.epoch_ms, now)) return reject("implausible epoch");
    if (!clock_) {
      clock_ = TickClock(fromUnixMs(c.epoch_ms), std::chrono::milliseconds(scenario_.step_ms));
      outbox_.event("GO: tick 0 starts at " + std::to_string(c.epoch_ms) + " ms");
    }
  } else if (c.command == ControlCommand::Stop) {
    if (!finished_) outbox_.event("STOP");
    finished_ = true;
  } else {
    return reject("unknown control command");
  }
  news_ = true;
}

void AgentCore::onCoordinatedPlan(const CoordinatedPlanMsg& p, Time now) {
  if (!coordinator_.enabled()) return;
  ++stats_.messages_received;
  if (p.robot != self_.id) return;  // someone else's part of the solution
  if (auto why = checkCoordinatedPlan(p, limits_, self_.start, self_.goal))
    return reject("coordinated plan: " + *why);
  if (coordinator_.offer(p, tickAt(now))) news_ = true;
}

void AgentCore::writerLost(std::uint64_t writer, WriterLoss why, Time now) {
  // Before the start, a large fleet starves processes of CPU for longer than the DDS lease, and
  // a false death costs a round of replanning for everyone below; there the longer lease of
  // detectSilentPeers decides, and only a participant that left counts at once.
  if (why == WriterLoss::LivelinessLost && !started(now)) return;
  const std::optional<RobotId> id = peers_.robotOfWriter(writer);
  if (!id) return;
  if (detector_.writerLost(peers_, *id, now, started(now))) declared({*id}, now);
}

void AgentCore::declared(const std::vector<RobotId>& dead, Time now) {
  if (dead.empty()) return;
  for (const RobotId id : dead) {
    stats_.dead_detected.push_back({id, tickAt(now)});
    outbox_.event("robot " + std::to_string(id) + " declared dead at tick " +
                  std::to_string(tickAt(now)));
    // Where the dead may be is closed for ever, to the behaviour's costs too.
    behaviour_->peerDead(id, peers_.deadCells(progress_.heldCell()), now, outbox_);
  }
  news_ = true;
}

void AgentCore::detectSilentPeers(Time now) {
  // Nothing crosses a lease before the detector's next deadline unless news of silent peers
  // arrive or the run starts (the leases change then).
  const bool is_started = started(now);
  if (!detector_.mustLook(now, is_started)) return;
  declared(detector_.detect(peers_, now, is_started), now);
  if (auto report = detector_.report(peers_, now, is_started)) {
    outbox_.publish(std::move(*report));
    ++stats_.messages_sent;
  }
}

void AgentCore::watchDelivery(Time now) {
  // Once a tick is often enough for a remedy that waits seconds.
  const Duration step = std::chrono::milliseconds(scenario_.step_ms);
  if (now - delivery_checked_at_ < step) return;
  delivery_checked_at_ = now;
  const Duration lease = detector_.silenceLease(started(now));
  const auto lease_ticks = static_cast<int>((lease + step - Duration(1)) / step);
  if (!delivery_.renewDue(peers_, now, lease, lease_ticks)) return;
  outbox_.event("news of a robot stopped reaching us: renewing our subscriptions");
  outbox_.renewSubscriptions();
}

Time AgentCore::step(Time now) {
  const int tick = tickAt(now);
  if (options_.max_ticks > 0 && tick > options_.max_ticks) finished_ = true;
  if (finished_) return now;
  detectSilentPeers(now);
  watchDelivery(now);
  if (tick >= 0 && tick > last_tick_done_) {
    if (!executeTick(tick, now)) return clock_->within(tick, 0.6);
    detectSilentPeers(now);
  }
  return betweenTicks(now);
}

bool AgentCore::executeTick(int tick, Time now) {
  if (tick != tick_in_progress_) {
    tick_in_progress_ = tick;
    cell_before_tick_ = progress_.cell;
  }
  // Decide within the first part of the tick, so followers can still move once a leader's
  // report of this tick arrives.
  const Time decide_by = clock_->within(tick, 0.6);
  replanIfNeeded(tick, now);
  if (plans_.switchIfAcknowledged(peers_, self_.id)) progress_.step = 0;
  news_ = false;
  // A process starved past the end of the tick may already hold the others' reports of the
  // next one: a move decided on them, logged and reported as this tick's, would put two
  // robots in one cell in the same tick. Such a tick is waited.
  const bool late = now >= clock_->startOf(tick + 1);
  std::optional<MoveBlock> block;
  bool moved = false;
  if (repair_.frozen()) {
    // Held still for a joint repair: its resolver plans from where we stand.
    block = MoveBlock{repair_.frozenFor().resolver, WaitReason::Frozen};
    finishTick(tick, block, now);
    return true;
  }
  if (plans_.executing() && !plans_.pending()) {
    const OwnPlan& plan = *plans_.executing();
    const PeerView* behind = block_memo_.peer() ? peers_.find(block_memo_.peer()) : nullptr;
    if (!late && behind) block = block_memo_.recall(tick, plan, progress_, *behind);
    if (!block) {
      moved = tryAdvance(progress_, plan, tick, peers_.view(), fleet_.quorum(), late, block,
                         teamsBeside());
      block_memo_.remember(tick, plan, progress_, block,
                           block ? peers_.find(block->peer) : nullptr);
    }
  }
  if (!moved && block && now < decide_by) return false;  // wait for news of the others
  finishTick(tick, block, now);
  return true;
}

void AgentCore::finishTick(int tick, const std::optional<MoveBlock>& block, Time now) {
  if (block || plans_.pending()) {
    ++stats_.waiting_ticks;
    ++stats_.waiting_by_reason[block ? block->reason() : toString(WaitReason::Acknowledging)];
    if (block) ++progress_.blocked_ticks;
  } else {
    progress_.blocked_ticks = 0;
  }
  // Whom we wait for in our next cell, and which plan of theirs we saw then (replanDue).
  if (block && block->kind == WaitReason::Occupied) {
    if (!progress_.occupied_by || progress_.occupied_by->first != block->peer) {
      const PeerView* p = peers_.find(block->peer);
      progress_.occupied_by = {block->peer, p == nullptr ? 0u : p->latestVersion()};
    }
  } else if (!block) {
    progress_.occupied_by.reset();
  }
  if (progress_.entered) behaviour_->onCell(progress_.cell, tick, outbox_);
  const Cell cell = progress_.cell;
  noteWait(tick, block, cell != cell_before_tick_);
  if (cell != cell_before_tick_ && cell == self_.goal) arrival_tick_ = tick;
  if (cell != self_.goal) arrival_tick_ = -1;
  if (tick == 0 && cell == self_.goal) arrival_tick_ = 0;
  const OwnPlan* executing = plans_.executing() ? &*plans_.executing() : nullptr;
  outbox_.executed({tick, cell, executing ? executing->version : 0, progress_.step});
  publishState(tick, now);
  last_tick_done_ = tick;
}

Time AgentCore::betweenTicks(Time now) {
  const int tick = tickAt(now);
  replanIfNeeded(tick, now);
  if (plans_.switchIfAcknowledged(peers_, self_.id)) progress_.step = 0;
  news_ = false;
  // Before the epoch, and between decisions, keep the others informed. Acknowledgements and
  // changes of our own plan or settledness go out at once (a little throttled): the robots
  // below wait for them. Before the start nobody moves: between news a keep-alive within the
  // silence lease is enough, and every sample saved is N datagrams saved while the fleet plans.
  const Duration step = std::chrono::milliseconds(scenario_.step_ms);
  const Duration since_publish = now - last_state_publish_;
  const Duration keep_alive =
      tick < 0 ? std::max<Duration>(step, detector_.silenceLease(false) / 4) : step;
  if ((unpublishedNews() && since_publish >= newsGap()) || since_publish >= keep_alive)
    publishState(std::max(last_tick_done_, -1), now);
  Time wake_at = now + (unpublishedNews() ? newsGap() : step / 2);
  if (clock_) wake_at = std::min(wake_at, clock_->startOf(last_tick_done_ + 1));
  return wake_at;
}

Duration AgentCore::newsGap() const {
  // Each state sample is one datagram per robot, so the fleet's extra states cost N^2 datagrams
  // per round: keep them within about 20000 datagrams a second (50 us each), which two cores
  // carry beside the per-tick states, but never wait longer than a tick.
  const Duration step = std::chrono::milliseconds(scenario_.step_ms);
  const auto fleet = static_cast<std::int64_t>(fleet_.size());
  return std::clamp(Duration(50 * fleet * fleet), step / 16, step);
}

bool AgentCore::arrived() const {
  const auto& executing = plans_.executing();
  return executing && !plans_.pending() && progress_.entered && progress_.cell == self_.goal &&
         progress_.step + 1 >= static_cast<int>(executing->path.cells.size());
}

bool AgentCore::settled() const {
  // A joint solution (the coordinator's, or a repair's) does not wait.
  if (coordinator_.holdsItsPlan(plans_) || jointHeld()) return true;
  return plans_.hasPlan() && basisIsCurrent() && peers_.higherPrioritySettled();
}

bool AgentCore::basisIsCurrent() const {
  const std::pair stamps{plans_.basisStamp(), peers_.higherVersionsStamp()};
  if (stamps != basis_checked_) {
    basis_checked_ = stamps;
    basis_current_ = plans_.basis() == peers_.higherPriorityVersions();
  }
  return basis_current_;
}

bool AgentCore::unpublishedNews() const {
  return ack_due_ || settled() != published_settled_ ||
         plans_.latestVersion() != published_latest_version_ ||
         repair_.frozenFor() != published_frozen_for_;
}

PlanView AgentCore::planView() const {
  PlanView v;
  v.pending = plans_.pending() ? &*plans_.pending() : nullptr;
  v.executing = plans_.executing() ? &*plans_.executing() : nullptr;
  v.executed_step = progress_.step;
  v.planned_waypoints = &planned_waypoints_;
  v.first_leg_only = jointHeld();
  return v;
}

void AgentCore::publishReservation(const OwnPlan& plan) {
  ReservationMsg r;
  r.robot = self_.id;
  r.priority = plan.priority.value;
  r.plan_version = plan.version;
  r.first_tick = plan.path.first_tick;
  r.cells = plan.path.cells;
  r.basis.assign(plans_.basis().begin(), plans_.basis().end());
  r.joint = plan.version == joint_version_ || coordinator_.holdsItsPlan(plans_);
  outbox_.publish(std::move(r));
  ++stats_.messages_sent;
  // The plan goes into the trajectory log as a comment, so a run can be replayed by eye: which
  // plan a robot waited on, and what it had reserved.
  std::ostringstream line;
  line << "plan " << plan.version << " first_tick " << plan.path.first_tick << " cells";
  for (const Cell c : plan.path.cells)
    line << ' ' << c;
  outbox_.note(LogNote::Log::Trajectory, line.str());
  outbox_.event("published plan " + std::to_string(plan.version) + " from tick " +
                    std::to_string(plan.path.first_tick) + ", arriving at tick " +
                    std::to_string(plan.path.arrivalTick()),
                true);
}

void AgentCore::publishState(int tick, Time now) {
  StateMsg s;
  s.robot = self_.id;
  s.tick = tick;
  s.cell = progress_.cell;
  const auto& executing = plans_.executing();
  s.plan_version = executing ? executing->version : 0;
  s.latest_plan_version = plans_.latestVersion();
  s.settled = settled();
  published_settled_ = s.settled;
  published_latest_version_ = s.latest_plan_version;
  s.step_index = executing ? progress_.step : -1;
  s.waiting = waiting_;
  s.target = legTarget();
  s.frozen_for = repair_.frozenFor();
  published_frozen_for_ = s.frozen_for;
  s.status = arrived() ? PeerStatus::Arrived
             : !plans_.hasPlan()
                 ? (stats_.plan_failures > 0 ? PeerStatus::Failed : PeerStatus::Starting)
             : plans_.pending()        ? PeerStatus::Planning
             : progress_.blocked_ticks ? PeerStatus::Waiting
                                       : PeerStatus::Moving;
  auto seen = std::make_shared<SeenList>();
  seen->entries.reserve(peers_.all().size());
  for (const PeerView& p : peers_.all()) {
    const RobotId id = p.id;
    if (p.plans.empty() && !p.has_state) continue;
    seen->entries.push_back(
        {id, {p.latestVersion(), p.executing_version, p.step_index, p.state_tick}});
  }
  s.seen = std::move(seen);
  outbox_.publish(std::move(s));
  ++stats_.messages_sent;
  ack_due_ = false;
  last_state_publish_ = now;
}

nlohmann::json AgentCore::summary() const {
  nlohmann::json dead = nlohmann::json::array();
  for (const auto& [id, tick] : stats_.dead_detected)
    dead.push_back({{"robot", id}, {"tick", tick}});
  const auto& executing = plans_.executing();
  nlohmann::json out{
      {"robot", self_.id},
      {"arrived", arrived()},
      {"arrival_tick", arrival_tick_},
      {"plan_version", executing ? executing->version : 0},
      {"planned_arrival_tick", executing ? executing->path.arrivalTick() : -1},
      {"planned_first_tick", executing ? executing->path.first_tick : -1},
      {"replans", stats_.replans},
      {"plan_failures", stats_.plan_failures},
      {"waiting_ticks", stats_.waiting_ticks},
      {"waiting_by_reason", stats_.waiting_by_reason},
      {"planning_time_s", stats_.planning_time_s},
      {"messages_sent", stats_.messages_sent},
      {"messages_received", stats_.messages_received},
      {"rejected_samples", stats_.rejected_samples},
      {"rejected_by_reason", stats_.rejected_by_reason},
      {"dead_peers_detected", dead},
      // Where we believe the dead may be: the runner checks a survivor's claim of being cut off
      // from its goal against these.
      {"dead_cells", peers_.deadCells(progress_.heldCell())},
      {"revived_peers", stats_.revived_peers},
      {"deaths_awaiting_reports", detector_.deathsAwaitingReports()},
      {"repairs_led", stats_.repairs_led},
      {"repairs_adopted", stats_.repairs_adopted},
      {"subscriptions_renewed", delivery_.renewals()},
      {"waiting_for", waiting_.reason == WaitReason::None
                          ? nlohmann::json(nullptr)
                          : nlohmann::json{{"robot", waiting_.robot},
                                           {"cell", waiting_.cell},
                                           {"reason", toString(waiting_.reason)},
                                           {"ticks", waiting_.ticks}}},
      {"coordinated_plan", coordinator_.adoptedAny()},
      {"coordinator_fallback", coordinator_.gaveUp()},
      {"coordinator_solution_soc", coordinator_.solutionSoc()},
      {"last_tick", last_tick_done_},
      {"peers_with_plans", std::count_if(peers_.all().begin(), peers_.all().end(),
                                         [](const PeerView& p) { return !p.plans.empty(); })}};
  if (nlohmann::json b = behaviour_->summary(); !b.is_null())
    out[scenario_.explore.enabled ? "explore" : "market"] = std::move(b);
  return out;
}

}  // namespace mrp::agent
