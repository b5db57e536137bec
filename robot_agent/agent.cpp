#include "agent.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "market_agent.hpp"
#include "mrp/dds/fleet_updates.hpp"
#include "mrp/partition.hpp"
#include "mrp/reservation_table.hpp"
#include "mrp/single_agent_planner.hpp"

namespace mrp::agent {

namespace {

constexpr int kReplanLeadTicks = 2;  // a new plan starts this many ticks ahead, time for acks
constexpr std::size_t kMaxKeptVersions = 8;
// A robot's possible cells when dead: its cell and a few steps of each plan version we keep.
constexpr std::size_t kMaxReportedDeadCells = 1 + kMaxKeptVersions * (kUnconfirmedSteps + 2);

std::uint64_t nowMs() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

}  // namespace

RobotAgent::RobotAgent(AgentConfig config)
    : config_(std::move(config)),
      instance_(config_.scenario.instance()),
      distances_(instance_.grid, [&] {
        const int index = config_.scenario.indexOf(config_.robot);
        if (index < 0) {
          throw InputError(config_.scenario.file.string() + ": no robot with id " +
                           std::to_string(config_.robot));
        }
        return instance_.agents[static_cast<std::size_t>(index)].goal;
      }()) {
  self_ = instance_.agents[static_cast<std::size_t>(config_.scenario.indexOf(config_.robot))];
  // The agent knows the fleet's ids (to reject strangers) but nothing else of the others.
  for (const Agent& a : instance_.agents)
    fleet_.insert(a.id);
  priority_ = {0, self_.id};
  if (config_.scenario.planner.order == PriorityOrder::LongestDistanceFirst) {
    priority_.value =
        static_cast<std::uint64_t>(DistanceTable::kUnreachable - distances_.at(self_.start));
  }
  limits_ = {&instance_.grid, &fleet_, std::max(10000, 4 * instance_.grid.size()), 1000};
  cell_ = config_.join_late ? kNoCell : self_.start;
  entered_ = !config_.join_late;
  epoch_ms_ = config_.epoch_ms;
  if (epoch_ms_) shared_epoch_ms_ = *epoch_ms_;

  std::filesystem::create_directories(config_.log_dir);
  trajectory_.open(config_.log_dir / ("robot-" + std::to_string(self_.id) + ".log"));
  if (!trajectory_)
    throw InputError(config_.log_dir.string() + ": cannot write the trajectory log");
  trajectory_ << "# robot " << self_.id << " start " << self_.start << " goal " << self_.goal
              << " width " << instance_.grid.width() << "\n# tick cell plan_version step\n"
              << std::flush;

  dds::ParticipantConfig pc;
  pc.domain = config_.domain;
  pc.name = "mrp_robot_" + std::to_string(self_.id);
  pc.step_ms = config_.scenario.step_ms;
  pc.max_robots = static_cast<int>(fleet_.size()) + 8;
  pc.max_tasks = std::max(1, static_cast<int>(config_.scenario.tasks.size()));
  pc.loss = config_.loss;
  pc.link_loss = std::max(config_.loss, config_.link_loss);
  // Fixed, distinct ports per robot: index in the fleet + 1 (0 is the runner's).
  if (const int index = config_.scenario.indexOf(self_.id); index + 1 <= 110)
    pc.participant_id = index + 1;
  pc.loss_seed = config_.loss_seed;
  if (!config_.scenario.faults.partitions.empty()) {
    for (const Agent& a : instance_.agents)
      robot_by_participant_.push_back(a.id);  // participant id = index + 1
    pc.link_down = [this](int participant_id) {
      const int index = participant_id - 1;
      if (index < 0 || index >= static_cast<int>(robot_by_participant_.size())) return false;
      const std::uint64_t epoch = shared_epoch_ms_.load();
      const std::uint64_t now = nowMs();
      if (epoch == 0 || now < epoch) return false;
      const int tick = static_cast<int>((now - epoch) / config_.scenario.step_ms);
      return partitioned(config_.scenario.faults.partitions, self_.id,
                         robot_by_participant_[static_cast<std::size_t>(index)], tick);
    };
  }
  participant_ = std::make_unique<dds::Participant>(pc);
  reservation_writer_ = participant_->createWriter(dds::kReservationTopic);
  state_writer_ = participant_->createWriter(dds::kStateTopic);
  dead_report_writer_ = participant_->createWriter(dds::kDeadReportTopic);
  reservation_sub_ = std::make_unique<dds::Subscription<mrp::msg::Reservation>>(
      *participant_, dds::kReservationTopic,
      [this](const auto& r, const auto& w) { onReservation(r, w); },
      [this](const auto& w, dds::WriterLoss why) { onWriterLost(w, why); });
  state_sub_ = std::make_unique<dds::Subscription<mrp::msg::RobotState>>(
      *participant_, dds::kStateTopic, [this](const auto& s, const auto& w) { onState(s, w); },
      [this](const auto& w, dds::WriterLoss why) { onWriterLost(w, why); });
  dead_report_sub_ = std::make_unique<dds::Subscription<mrp::msg::DeadReport>>(
      *participant_, dds::kDeadReportTopic,
      [this](const auto& r, const auto& w) { onDeadReport(r, w); });
  if (config_.coordinated) {
    coordinator_deadline_ =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(config_.coordinator_wait_ms);
    coordinated_sub_ = std::make_unique<dds::Subscription<mrp::msg::CoordinatedPlan>>(
        *participant_, dds::kCoordinatedPlanTopic,
        [this](const auto& p, const auto&) { onCoordinatedPlan(p); });
    plan_request_writer_ = participant_->createWriter(dds::kPlanRequestTopic);
    mrp::msg::PlanRequest request;
    request.robot_id(self_.id);
    request.start(self_.start);
    request.goal(self_.goal);
    plan_request_writer_->write(&request);
    ++messages_sent_;
  }
  control_sub_ = std::make_unique<dds::Subscription<mrp::msg::Control>>(
      *participant_, dds::kControlTopic, [this](const auto& c, const auto&) { onControl(c); });
  // --- task market hook (market_agent.cpp) ---
  if (!config_.scenario.tasks.empty()) {
    market_ = std::make_unique<MarketAgent>(config_.scenario, self_.id, self_.start, *participant_,
                                            config_.log_dir, [this] {
                                              std::lock_guard lock(mutex_);
                                              peers_changed_ = true;
                                              wake_.notify_all();
                                            });
  }
}

bool RobotAgent::marketReplanDue() const {
  // Replan when the cells to visit are no longer what is left of the planned ones.
  const std::vector<Cell> now = market_->waypoints();
  if (now.size() > planned_waypoints_.size()) return true;
  if (!std::equal(now.begin(), now.end(), planned_waypoints_.end() - static_cast<long>(now.size())))
    return true;
  // And the plan must still pass them: a robot that crossed a task cell while it was auctioning
  // that task (it may not complete it then) keeps the task if the award is declined, and has to
  // go back for it.
  if (pending_) return !visitsInOrder(pending_->path.cells, 0, now);
  if (executing_)
    return !visitsInOrder(executing_->path.cells, static_cast<std::size_t>(step_), now);
  return false;
}

RobotAgent::~RobotAgent() {
  // Readers (and their listeners) before the participant that owns them.
  market_.reset();
  coordinated_sub_.reset();
  control_sub_.reset();
  state_sub_.reset();
  reservation_sub_.reset();
  participant_.reset();
}

PeerView& RobotAgent::peer(RobotId id) {
  auto [it, inserted] = peers_.try_emplace(id);
  if (inserted) it->second.id = id;
  return it->second;
}

void RobotAgent::reject(const std::string& reason) {
  ++rejected_samples_;
  ++rejected_by_reason_[reason];
}

bool RobotAgent::carriesOurId(RobotId id, const dds::Handle& writer) {
  // Our own samples come back to us; one with our id from another writer is forged.
  if (id != self_.id) return false;
  if (!own_writers_.count(writer)) reject("forged own id");
  return true;
}

void RobotAgent::onReservation(const mrp::msg::Reservation& r, const dds::Handle& writer) {
  std::lock_guard lock(mutex_);
  ++messages_received_;
  if (carriesOurId(r.robot_id(), writer)) return;
  if (auto why = dds::checkReservation(r, limits_, currentTick())) return reject(*why);
  PeerView& p = peer(r.robot_id());
  writers_[writer] = p.id;
  if (!dds::recordReservation(p, r, kMaxKeptVersions)) return;
  dirty_peers_.insert(p.id);
  higher_dirty_ = true;
  peers_changed_ = true;
  ack_due_ = true;
  wake_.notify_all();
}

void RobotAgent::onState(const mrp::msg::RobotState& s, const dds::Handle& writer) {
  std::lock_guard lock(mutex_);
  ++messages_received_;
  if (carriesOurId(s.robot_id(), writer)) return;
  if (auto why = dds::checkState(s, limits_, currentTick())) return reject(*why);
  PeerView& p = peer(s.robot_id());
  writers_[writer] = p.id;
  const std::uint32_t reported_before = p.reported_latest_version;
  const dds::StateUpdate update = dds::recordState(p, s);
  if (!update.accepted) return;  // older than what we have
  if (update.plans_dropped || p.reported_latest_version != reported_before) higher_dirty_ = true;
  // A killed process sends nothing new (each sample reaches a reader once), so a report after
  // we declared the peer dead means it was only starved or its messages were lost.
  if (!p.alive) {
    p.alive = true;
    dirty_peers_.insert(p.id);
    higher_dirty_ = true;
    ++revived_peers_;
    revived_since_plan_ = true;
    if (market_) market_->peerAlive(p.id);
  }
  peers_changed_ = true;
  wake_.notify_all();
}

void RobotAgent::onCoordinatedPlan(const mrp::msg::CoordinatedPlan& p) {
  std::lock_guard lock(mutex_);
  ++messages_received_;
  if (p.robot_id() != self_.id) return;  // someone else's part of the solution
  if (auto why = dds::checkCoordinatedPlan(p, limits_, self_.start, self_.goal))
    return reject("coordinated plan: " + *why);
  // Too late once we plan by ourselves or the run has started: keep what the others know.
  if (coordinated_version_ != 0 || coordinator_given_up_ || currentTick() >= 0) return;
  coordinated_path_ = Path(p.cells().begin(), p.cells().end());
  coordinator_soc_ = p.sum_of_costs();
  peers_changed_ = true;
  wake_.notify_all();
}

bool RobotAgent::followCoordinator(int now) {
  if (!config_.coordinated || coordinator_given_up_ || coordinated_version_ != 0) return false;
  if (coordinated_path_) {
    // Its plan becomes our reservation, executed like any other (precedence, acknowledgements).
    OwnPlan p{self_.id, priority_, next_version_++, TimedPath{0, *coordinated_path_}};
    coordinated_version_ = p.version;
    planned_against_ = higherPriorityVersions();
    publishReservation(p);
    pending_ = std::move(p);
    peers_changed_ = true;
    return true;
  }
  if (now < 0 && std::chrono::steady_clock::now() < coordinator_deadline_) return true;
  coordinator_given_up_ = true;  // absent, dead or too slow: plan by ourselves
  return false;
}

bool RobotAgent::holdsCoordinatedPlan() const {
  const OwnPlan* ref = pending_ ? &*pending_ : executing_ ? &*executing_ : nullptr;
  return ref && coordinated_version_ != 0 && ref->version == coordinated_version_;
}

void RobotAgent::onControl(const mrp::msg::Control& c) {
  std::lock_guard lock(mutex_);
  ++messages_received_;
  const std::uint64_t now = nowMs();
  if (c.command() == mrp::msg::GO) {
    // An epoch more than a day away is garbage, not a run.
    if (c.epoch_ms() + 86400000ull < now || c.epoch_ms() > now + 86400000ull)
      return reject("implausible epoch");
    if (!epoch_ms_) {
      epoch_ms_ = c.epoch_ms();
      shared_epoch_ms_ = c.epoch_ms();
    }
  } else if (c.command() == mrp::msg::STOP) {
    stop_commanded_ = true;
  } else {
    return reject("unknown control command");
  }
  wake_.notify_all();
}

void RobotAgent::onWriterLost(const dds::Handle& writer, dds::WriterLoss why) {
  std::lock_guard lock(mutex_);
  // Before the start, a large fleet starves processes of CPU for longer than the DDS lease, and
  // a false death costs a round of replanning for everyone below; there the longer lease of
  // detectSilentPeers decides, and only a participant that left counts at once.
  if (why == dds::WriterLoss::LivelinessLost && currentTick() < 0) return;
  const auto it = writers_.find(writer);
  if (it == writers_.end()) return;
  // Cut off from the majority, we would take a partition for deaths (detectSilentPeers).
  PeerView& p = peer(it->second);
  const auto now = std::chrono::steady_clock::now();
  if (!hearsMajority(now) || !othersReportedWhatTheyKnow(p, now)) return;
  declareDead(p);
  wake_.notify_all();
}

void RobotAgent::declareDead(PeerView& p) {
  if (!p.alive) return;
  p.alive = false;
  dirty_peers_.insert(p.id);
  higher_dirty_ = true;
  dead_detected_.push_back({p.id, currentTick()});
  peers_changed_ = true;
  if (market_) {
    // Where the dead may be is closed for ever, to the market's costs too.
    market_->peerDead(p.id, deadCellsNotOurs());
  }
}

void RobotAgent::detectSilentPeers() {
  // Fast DDS 2.9 does not report a killed writer's lost liveliness while any other writer of
  // the same kind is alive (eProsima/Fast-DDS#4373), so the lease is also kept here, on the
  // arrival times of state samples, which every robot sends each tick.
  const auto now = std::chrono::steady_clock::now();
  // Before the start a false death costs much (the market reclaims the robot's tasks, everyone
  // below replans, and the extra traffic starves more processes) and a real one little (nobody
  // moves yet): a longer lease then.
  const auto lease = silenceLease();
  // Deaths are declared only while we hear a majority of the fleet. A robot cut off from it
  // cannot tell a partition from deaths, and it would place the robots of the other side at
  // the cells it last heard of, while they go on moving. When the majority is heard again,
  // every silent peer gets a fresh lease: its reports may still be on their way, and until they
  // come it is alive for us, so fencing holds us where it may be (it must confirm our moves).
  const bool majority = hearsMajority(now);
  if (majority && !heard_majority_) majority_since_ = now;
  heard_majority_ = majority;
  if (majority) {
    for (auto& [id, p] : peers_) {
      if (p.alive && p.has_state && now - std::max(p.last_heard, majority_since_) > lease &&
          othersReportedWhatTheyKnow(p, now)) {
        declareDead(p);
      }
    }
  }
  reportSilentPeers(now);
}

bool RobotAgent::othersReportedWhatTheyKnow(const PeerView& dead,
                                            std::chrono::steady_clock::time_point now) const {
  // A peer that heard it later, or received a plan of it that we never did, knows better where
  // it stopped (after a partition, only the robots of its side do): wait for its report. Those
  // reports cover every place it may be, for every robot it moved with the confirmations of
  // (any two majorities share a robot, and fencing bounds it by what that robot confirmed).
  const auto recent = silenceLease() / 2;
  const SeenOf ours = dead.knowledge();
  for (const auto& [id, p] : peers_) {
    if (id == dead.id || !p.alive || !p.has_state || now - p.last_heard > recent) continue;
    const auto seen = p.seen.find(dead.id);
    if (seen == p.seen.end() || knowsAsMuch(ours, seen->second)) continue;
    const auto report = dead.reported_dead.find(id);
    // A report made on an older state than our last one still counts: under loss, a reporter
    // may have missed the robot's last state but received its last plan, which we missed.
    if (report == dead.reported_dead.end() ||
        !knowsAsMuch(report->second.knowledge, seen->second)) {
      deaths_awaiting_reports_.insert(dead.id);
      return false;
    }
  }
  return true;
}

void RobotAgent::reportSilentPeers(std::chrono::steady_clock::time_point now) {
  // Silent for half a lease is reported already, before we take it for dead: a peer that
  // waits for our report before it declares a death must not wait for us while we wait for it.
  const auto recent = silenceLease() / 2;
  std::vector<std::pair<RobotId, std::pair<int, SeenOf>>> silent;
  for (const auto& [id, p] : peers_) {
    if (p.has_state && (!p.alive || now - p.last_heard > recent))
      silent.push_back({id, {p.state_tick, p.knowledge()}});
  }
  if (silent == reported_silent_) return;
  reported_silent_ = std::move(silent);
  mrp::msg::DeadReport report;
  report.reporter(self_.id);
  for (const auto& [id, news] : reported_silent_) {
    const PeerView& p = peers_.at(id);
    mrp::msg::DeadRobot d;
    d.robot_id(id);
    d.last_tick(news.first);
    d.plan_version(news.second.plan_version);
    d.executing_version(news.second.executing_version);
    d.step_index(news.second.step_index);
    const auto cells = p.deadCellsFromOurNews();
    d.cells(std::vector<std::int32_t>(cells.begin(), cells.end()));
    report.dead().push_back(std::move(d));
  }
  dead_report_writer_->write(&report);
  ++messages_sent_;
}

void RobotAgent::onDeadReport(const mrp::msg::DeadReport& r, const dds::Handle& writer) {
  std::lock_guard lock(mutex_);
  ++messages_received_;
  if (carriesOurId(r.reporter(), writer)) return;
  if (auto why = dds::checkDeadReport(r, limits_, currentTick(), kMaxReportedDeadCells))
    return reject(*why);
  // Each report replaces the reporter's previous one: a robot it no longer lists reported again.
  std::set<RobotId> listed;
  for (const auto& d : r.dead()) {
    if (d.robot_id() == self_.id) continue;  // we know better
    listed.insert(d.robot_id());
    PeerView& p = peer(d.robot_id());
    p.reported_dead[r.reporter()] = {{d.plan_version(), d.executing_version(), d.step_index()},
                                     std::vector<Cell>(d.cells().begin(), d.cells().end())};
    if (!p.alive) dirty_peers_.insert(p.id);  // more places where it may be
  }
  for (auto& [id, p] : peers_) {
    if (!listed.count(id)) p.reported_dead.erase(r.reporter());
  }
  higher_dirty_ = true;
  peers_changed_ = true;
  wake_.notify_all();
}

bool RobotAgent::hearsMajority(std::chrono::steady_clock::time_point now) const {
  // "Recently" is half a lease (at least 1.5 ticks): when a partition starts, the peers across
  // it fall silent within a tick of each other, so when the first of them has been silent for
  // a lease the others have been silent for longer than that too.
  const auto recent = silenceLease() / 2;
  std::size_t heard = 1;  // us
  for (const auto& [id, p] : peers_) {
    if (p.alive && p.has_state && now - p.last_heard <= recent) ++heard;
  }
  return 2 * heard > fleet_.size();
}

std::chrono::milliseconds RobotAgent::silenceLease() const {
  const int lease_ms = participant_->livelinessLeaseMs();
  if (currentTick() >= 0) return std::chrono::milliseconds(lease_ms);
  // Before the start: three leases, and at least 100 ms per robot beyond 2 s (discovery and
  // the first plans of 50 processes starve some of them for seconds on 2 cores).
  const int fleet = static_cast<int>(fleet_.size());
  return std::chrono::milliseconds(std::max(3 * lease_ms, 2000 + 100 * fleet));
}

std::chrono::microseconds RobotAgent::newsGap() const {
  // Each state sample is one datagram per robot, so the fleet's extra states cost N^2 datagrams
  // per round: keep them within about 20000 datagrams a second (50 us each), which two cores
  // carry beside the per-tick states, but never wait longer than a tick.
  const auto step = std::chrono::microseconds(1000 * config_.scenario.step_ms);
  const auto fleet = static_cast<std::int64_t>(fleet_.size());
  return std::clamp(std::chrono::microseconds(50 * fleet * fleet), step / 16, step);
}

int RobotAgent::currentTick() const {
  if (!epoch_ms_) return -1;
  const std::uint64_t now = nowMs();
  if (now < *epoch_ms_) return -1;
  return static_cast<int>((now - *epoch_ms_) /
                          static_cast<std::uint64_t>(config_.scenario.step_ms));
}

std::vector<const PeerView*> RobotAgent::peersView() const {
  std::vector<const PeerView*> out;
  out.reserve(peers_.size());
  for (const auto& [id, p] : peers_)
    out.push_back(&p);
  return out;
}

void RobotAgent::replanIfNeeded(int now) {
  // A late robot plans only once it knows the clock: its plan must start in the present.
  if (config_.join_late && !epoch_ms_) return;
  if (followCoordinator(now)) return;
  const int from = std::max(now, 0);
  if (market_) {
    market_->poll(now);
    if (!executing_ && !pending_ && !market_->ready()) return;  // first plan after the market
  }
  bool need = (!executing_ && !pending_) || (market_ && marketReplanDue());
  const OwnPlan* ref = pending_ ? &*pending_ : executing_ ? &*executing_ : nullptr;
  // A plan that stops short of our goal was made while dead robots cut us off from it; a robot
  // we took for dead (only cut off from us, or starved) that reports again may reopen the way.
  // The plan may also have been made with a view of the dead that changed since: look again
  // every patience ticks whether the way is open.
  if (ref && ref->path.cells.back() != self_.goal && now >= 0) {
    if (revived_since_plan_ || now - last_cut_off_check_tick_ >= config_.patience_ticks) {
      last_cut_off_check_tick_ = now;
      const Grid without_dead = instance_.grid.withBlocked(deadCellsNotOurs());
      if (!cutOffFromGoal(without_dead, entered_ ? cell_ : self_.start)) need = true;
    }
  }
  revived_since_plan_ = false;
  // The robot in the cell we wait to enter made a new plan: it steps aside for us (it yields
  // only once we wait for it). Our plan, late by our wait, may now be timed to meet it on its
  // way out, and precedence would then hold us both for good: plan again against its new one.
  if (occupied_by_ && now >= 0) {
    const auto it = peers_.find(occupied_by_->first);
    if (it != peers_.end() && it->second.alive &&
        it->second.latestVersion() != occupied_by_->second) {
      occupied_by_->second = it->second.latestVersion();
      need = true;
    }
  }
  if (ref) {
    // Only what changed since the last look needs checking (a plan found conflict-free stays
    // so for later ticks); a new plan of ours is checked against everyone.
    const bool all = ref->version != checked_version_ || conflict_unresolved_;
    for (const auto& [id, p] : peers_) {
      if (!all && !dirty_peers_.count(id)) continue;
      if (p.alive && p.priority < priority_) {
        // A plan made through parked robots conflicts with them on purpose: they will yield.
        if (ref->through_parked && parkedForGood(p)) continue;
        const TimedPath* theirs = p.latestPlan();
        if (theirs && firstConflict(ref->path, *theirs, from)) need = true;
      } else if (!p.alive) {
        // A dead robot is an obstacle for ever: replan if it stands on what is left of our way.
        const int first_step = ref == &*executing_ ? step_ : 0;
        for (const Cell dead : p.deadCells()) {
          if (standsOn(dead)) continue;
          for (std::size_t k = static_cast<std::size_t>(first_step); k < ref->path.cells.size();
               ++k) {
            if (ref->path.cells[k] == dead) need = true;
          }
        }
      }
      if (need) break;
    }
    checked_version_ = ref->version;
    dirty_peers_.clear();
  }
  // Before the start, replan on any change above us, not only on a conflict: the fleet then
  // converges to exactly the in-process prioritized plan, whatever order messages came in. To
  // keep that from rippling (a robot would replan on every change of every robot above it),
  // wait until everyone above has settled.
  // The coordinator's joint plan is kept unless it conflicts (a robot above fell back).
  if (now < 0 && !need && !holdsCoordinatedPlan() && higherPriorityVersions() != planned_against_ &&
      higherPrioritySettled()) {
    need = true;
  }
  const bool escape = blocked_ticks_ >= config_.patience_ticks;
  const std::optional<RobotId> yield_to = peerWaitingForOurCell(now);
  conflict_unresolved_ = false;
  if (yield_to && !pending_ && now != last_plan_failure_tick_) {
    yielding_to_ = *yield_to;
    plan(now, false);
    yielding_to_.reset();
    waiting_for_us_.clear();
  } else if ((need || escape) && now != last_plan_failure_tick_) {
    // No way past the robots parked for good above us: plan through their cells anyway. We
    // then wait at such a cell and its robot steps aside (peerWaitingForOurCell).
    const bool planned = plan(now, escape) || (now >= 0 && plan(now, escape, true));
    if (!planned && need) conflict_unresolved_ = true;  // try again next tick
  } else if (need) {
    conflict_unresolved_ = true;
  }
}

void RobotAgent::refreshHigherView() const {
  if (!higher_dirty_) return;
  higher_versions_.clear();
  for (const auto& [id, p] : peers_) {
    if (p.alive && p.priority < priority_ && !p.plans.empty())
      higher_versions_[id] = p.latestVersion();
  }
  higher_final_ = plansAboveAreFinal(peersView(), priority_);
  higher_dirty_ = false;
}

const std::map<RobotId, std::uint32_t>& RobotAgent::higherPriorityVersions() const {
  refreshHigherView();
  return higher_versions_;
}

bool RobotAgent::higherPrioritySettled() const {
  refreshHigherView();
  return higher_final_;
}

bool RobotAgent::settled() const {
  if (holdsCoordinatedPlan()) return true;  // a joint solution does not wait for the others
  return (pending_ || executing_) && planned_against_ == higherPriorityVersions() &&
         higherPrioritySettled();
}

bool RobotAgent::unpublishedNews() const {
  return ack_due_ || settled() != published_settled_ ||
         next_version_ - 1 != published_latest_version_;
}

void RobotAgent::reserveOverduePath(ReservationTable& table, const PeerView& p, int now,
                                    int anchor_tick) const {
  // A robot above us that is behind its schedule (waiting for someone, perhaps us) will still
  // walk the rest of its plan, later than planned: keep out of its way as if it went on from
  // where it is at our first tick, so that we step aside instead of both waiting for ever.
  if (now < 0 || !p.has_state || p.executing_version == 0 ||
      p.latestVersion() != p.executing_version)
    return;
  const TimedPath* plan = p.executingPlan();
  if (!plan) return;
  const TimedPath& path = *plan;
  const int step = std::max(p.step_index, 0);
  if (step >= static_cast<int>(path.cells.size()) || path.first_tick + step >= anchor_tick) return;
  const Path rest(path.cells.begin() + step, path.cells.end());
  table.reserveVertexRange(rest.front(), std::max(now, 0), anchor_tick);
  table.reservePath(rest, anchor_tick);
}

std::vector<Cell> RobotAgent::deadCellsNotOurs() const {
  std::vector<Cell> dead;
  for (const auto& [id, p] : peers_) {
    if (p.alive) continue;
    for (const Cell c : p.deadCells())
      if (!standsOn(c)) dead.push_back(c);
  }
  return dead;
}

bool RobotAgent::cutOffFromGoal(const Grid& without_dead, Cell from) const {
  return without_dead.passable(from) && !DistanceTable(without_dead, self_.goal).reachable(from);
}

SingleAgentResult RobotAgent::planTowardsCutOffGoal(const ReservationTable& table, Cell anchor,
                                                    int anchor_tick,
                                                    const std::vector<Cell>& waypoints) const {
  // When dead robots cut us off from our goal for ever, staying where we are may block the
  // way of others: go as close to the goal as we still can, where we are out of the way. A
  // market robot first does its tasks (the market left out those the dead cut off): one that
  // kept its old plan waited for ever in front of a dead cell, and in the way of the robots
  // with tasks behind it (market soak seeds 8 and 15).
  const Grid without_dead = instance_.grid.withBlocked(deadCellsNotOurs());
  if (!cutOffFromGoal(without_dead, anchor)) return {};  // only busy: keep trying as usual
  const DistanceTable from_here(without_dead, anchor);
  std::vector<Cell> candidates;
  for (Cell c = 0; c < without_dead.size(); ++c) {
    if (from_here.reachable(c) && distances_.reachable(c)) candidates.push_back(c);
  }
  std::sort(candidates.begin(), candidates.end(), [&](Cell a, Cell b) {
    return std::pair(distances_.at(a), from_here.at(a)) <
           std::pair(distances_.at(b), from_here.at(b));
  });
  for (std::size_t k = 0; k < std::min<std::size_t>(candidates.size(), 5); ++k) {
    SingleAgentResult r =
        planRoute(table, anchor, anchor_tick, waypoints, candidates[k], Deadline::inSeconds(0.2));
    if (r.solved()) return r;
  }
  return {};
}

SingleAgentResult RobotAgent::planRoute(const ReservationTable& table, Cell anchor, int anchor_tick,
                                        const std::vector<Cell>& waypoints, Cell target,
                                        const Deadline& deadline) const {
  if (market_) return market_->planThrough(table, anchor, anchor_tick, waypoints, target, deadline);
  if (target == self_.goal)
    return planSipp(table, distances_, {anchor, target, anchor_tick}, deadline);
  return planSipp(table, DistanceTable(instance_.grid, target), {anchor, target, anchor_tick},
                  deadline);
}

std::optional<RobotId> RobotAgent::peerWaitingForOurCell(int now) {
  // A robot parked on its goal (or done with its plan) never leaves it by itself; one that
  // waits to enter that cell would wait for ever. We step aside after half the waiter's
  // patience: at full patience the waiter, which hears of its own wait a tick before we do,
  // always gave up first and replanned through our cell again, and the two of them (and every
  // robot below the waiter) stood still for good (soak seed 28).
  if (now < 0 || !executing_ || pending_ ||
      step_ + 1 < static_cast<int>(executing_->path.cells.size()))
    return std::nullopt;
  for (const auto& [id, p] : peers_) {
    const TimedPath* plan = p.executingPlan();
    const bool waits_for_us = p.alive && p.status == PeerStatus::Waiting && plan &&
                              p.step_index + 1 < static_cast<int>(plan->cells.size()) &&
                              plan->cells[static_cast<std::size_t>(p.step_index + 1)] == cell_;
    int& ticks = waiting_for_us_[id];
    if (!waits_for_us) {
      ticks = 0;
    } else if (now != last_yield_check_tick_ &&
               ++ticks >= std::max(1, config_.patience_ticks / 2)) {
      last_yield_check_tick_ = now;
      return id;
    }
  }
  last_yield_check_tick_ = now;
  return std::nullopt;
}

void RobotAgent::keepOutOfTheWayOf(ReservationTable& table, const PeerView& p, int now,
                                   int anchor_tick) const {
  // It goes first: it enters our cell the tick after we leave it and walks the rest of its
  // plan from there. Keep out of each of its cells from then until `patience` ticks after it
  // would pass, so that a late start of its new plan (it replans against ours) still fits; we
  // may go ahead of it down a corridor to a side cell. (Keeping out of all its remaining cells
  // until it had passed them left a robot parked in a corridor nowhere to go: it never
  // yielded, and the waiter and every robot below it stood still; soak seed 28.)
  const TimedPath* plan = p.executingPlan();
  if (!plan) return;
  const TimedPath& path = *plan;
  const int step = std::max(p.step_index, 0);
  const int n = static_cast<int>(path.cells.size());
  if (step >= n) return;
  const int slack = config_.patience_ticks;
  table.reserveVertexRange(path.cells[static_cast<std::size_t>(step)], std::max(now, 0),
                           anchor_tick + slack);
  for (int k = step + 1; k < n; ++k) {
    const Cell c = path.cells[static_cast<std::size_t>(k)];
    const int at = anchor_tick + (k - step);
    if (k + 1 == n) {
      table.reserveForever(c, at);
    } else {
      table.reserveVertexRange(c, at, at + slack);
    }
  }
}

bool RobotAgent::parkedForGood(const PeerView& p) const {
  if (p.status == PeerStatus::Arrived) return true;
  const TimedPath* plan = p.executingPlan();
  return plan && p.latestVersion() == p.executing_version &&
         p.step_index + 1 >= static_cast<int>(plan->cells.size());
}

bool RobotAgent::plan(int now, bool escape, bool through_parked) {
  const Stopwatch watch;
  planned_against_ = higherPriorityVersions();
  const int from = std::max(now, 0);
  const bool fresh = !executing_ || !entered_;
  const Cell anchor = fresh ? self_.start : cell_;
  const int anchor_tick = now < 0 ? 0 : now + kReplanLeadTicks;
  ReservationTable table(instance_.grid);
  for (const auto& [id, p] : peers_) {
    if (yielding_to_ == id) keepOutOfTheWayOf(table, p, now, anchor_tick);
    if (!p.alive) {
      for (const Cell dead : p.deadCells())
        if (!standsOn(dead)) table.reserveForever(dead, 0);
      continue;
    }
    if (through_parked && p.cell != kNoCell && parkedForGood(p)) {
      table.reserveVertexRange(p.cell, from, from + config_.patience_ticks);
      continue;
    }
    if (p.priority < priority_) {
      if (const TimedPath* theirs = p.latestPlan()) {
        table.reservePath(theirs->cells, theirs->first_tick);
        table.reserveVertexRange(theirs->cells.front(), from, theirs->first_tick - 1);
        reserveOverduePath(table, p, now, anchor_tick);
      }
    } else if (config_.scenario.planner.avoid_lower_priority_starts && !p.plans.empty()) {
      table.reserveForever(p.plans.begin()->second.cells.front(), 0);  // RPP
    }
    if (escape && p.cell != kNoCell) {
      // Around the robots in the way; one parked at its goal will not leave it.
      if (p.status == PeerStatus::Arrived) {
        table.reserveForever(p.cell, from);
      } else {
        table.reserveVertexRange(p.cell, from, from + config_.patience_ticks);
      }
    }
  }
  std::vector<Cell> waypoints;
  if (market_) waypoints = market_->waypoints();
  SingleAgentResult result =
      planRoute(table, anchor, anchor_tick, waypoints, self_.goal, Deadline::inSeconds(1.0));
  if (!result.solved() && now >= 0)
    result = planTowardsCutOffGoal(table, anchor, anchor_tick, waypoints);
  planning_time_s_ += watch.seconds();
  blocked_ticks_ = 0;
  if (!result.solved()) {
    ++plan_failures_;
    last_plan_failure_tick_ = now;
    return false;
  }
  planned_waypoints_ = std::move(waypoints);
  OwnPlan p{self_.id, priority_, next_version_++, TimedPath{anchor_tick, result.path}};
  p.through_parked = through_parked;
  if (p.version > 1) ++replans_;
  publishReservation(p);
  pending_ = std::move(p);
  peers_changed_ = true;
  return true;
}

bool RobotAgent::acknowledgedByAll(std::uint32_t version) const {
  for (const auto& [id, p] : peers_) {
    if (!p.alive || !p.has_state) continue;
    const auto it = p.seen.find(self_.id);
    if (it == p.seen.end() || it->second.plan_version < version) return false;
  }
  return true;
}

void RobotAgent::switchIfAcknowledged() {
  if (!pending_ || !acknowledgedByAll(pending_->version)) return;
  executing_ = std::move(pending_);
  pending_.reset();
  step_ = 0;
}

bool RobotAgent::tryAdvance(int now, std::optional<MoveBlock>& block, bool late) {
  block.reset();
  if (!executing_ || pending_) return false;
  const TimedPath& path = executing_->path;
  const int n = static_cast<int>(path.cells.size());
  // What keeps us from entering path.cells[step] now (precedence, unconfirmed progress).
  const auto blockedAt = [&](int step) {
    if (late) {
      block = MoveBlock{0, "late: the tick was over"};
    } else {
      block = moveBlockedBy(*executing_, step, peersView());
      if (!block) block = progressUnconfirmed(*executing_, step, peersView(), fleet_.size());
    }
    return block.has_value();
  };
  if (!entered_) {
    if (now < path.first_tick || blockedAt(0)) return false;
    entered_ = true;
    cell_ = path.cells.front();
    step_ = 0;
    return true;
  }
  // Planned waits that are already due cost no time when we are late.
  while (step_ + 1 < n && path.cells[static_cast<std::size_t>(step_ + 1)] == cell_ &&
         path.first_tick + step_ + 1 <= now) {
    ++step_;
  }
  if (step_ + 1 >= n || path.first_tick + step_ + 1 > now) return false;
  const Cell next = path.cells[static_cast<std::size_t>(step_ + 1)];
  if (next == cell_ || blockedAt(step_ + 1)) return false;
  ++step_;
  cell_ = next;
  return true;
}

void RobotAgent::executeTick(std::unique_lock<std::mutex>& lock, int now) {
  const auto tick_start = std::chrono::milliseconds(
      *epoch_ms_ +
      static_cast<std::uint64_t>(now) * static_cast<std::uint64_t>(config_.scenario.step_ms));
  // Decide within the first part of the tick, so followers can still move once a leader's
  // report of this tick arrives.
  const auto decide_by =
      Clock::time_point(tick_start + std::chrono::milliseconds(config_.scenario.step_ms * 6 / 10));
  std::optional<MoveBlock> block;
  const Cell before = cell_;
  const auto tick_end =
      Clock::time_point(tick_start + std::chrono::milliseconds(config_.scenario.step_ms));
  for (;;) {
    detectSilentPeers();
    replanIfNeeded(now);
    switchIfAcknowledged();
    peers_changed_ = false;
    // A process starved past the end of the tick may already hold the others' reports of the
    // next one: a move decided on them, logged and reported as this tick's, would put two
    // robots in one cell in the same tick (seen under full ctest load). Such a tick is waited.
    if (tryAdvance(now, block, Clock::now() >= tick_end) || !block) break;
    if (Clock::now() >= decide_by || stop_requested_) break;
    wake_.wait_until(lock, decide_by, [&] { return peers_changed_ || stop_requested_.load(); });
  }
  if (block || pending_) {
    ++waiting_ticks_;
    ++waiting_by_reason_[block ? block->reason : "new plan not yet acknowledged"];
    if (block) ++blocked_ticks_;
  } else {
    blocked_ticks_ = 0;
  }
  // Whom we wait for in our next cell, and which plan of theirs we saw then (see replanIfNeeded).
  if (block && block->reason == "occupied") {
    if (!occupied_by_ || occupied_by_->first != block->peer) {
      const auto it = peers_.find(block->peer);
      occupied_by_ = {block->peer, it == peers_.end() ? 0u : it->second.latestVersion()};
    }
  } else if (!block) {
    occupied_by_.reset();
  }
  if (market_ && entered_) market_->onCell(cell_, now);
  if (cell_ != before && cell_ == self_.goal) arrival_tick_ = now;
  if (cell_ != self_.goal) arrival_tick_ = -1;
  if (now == 0 && cell_ == self_.goal) arrival_tick_ = 0;
  logTick(now);
  publishState(now);
  last_tick_done_ = now;
}

bool RobotAgent::arrived() const {
  return executing_ && !pending_ && entered_ && cell_ == self_.goal &&
         step_ + 1 >= static_cast<int>(executing_->path.cells.size());
}

void RobotAgent::publishReservation(const OwnPlan& plan) {
  mrp::msg::Reservation r;
  r.robot_id(self_.id);
  r.priority(plan.priority.value);
  r.plan_version(plan.version);
  r.first_tick(plan.path.first_tick);
  r.cells(std::vector<std::int32_t>(plan.path.cells.begin(), plan.path.cells.end()));
  std::vector<mrp::msg::BasisEntry> basis;
  basis.reserve(planned_against_.size());
  for (const auto& [id, version] : planned_against_) {
    mrp::msg::BasisEntry b;
    b.robot_id(id);
    b.plan_version(version);
    basis.push_back(b);
  }
  r.basis(std::move(basis));
  reservation_writer_->write(&r);
  ++messages_sent_;
  // The plan goes into the trajectory log as a comment, so a run can be replayed by eye: which
  // plan a robot waited on, and what it had reserved.
  trajectory_ << "# plan " << plan.version << " first_tick " << plan.path.first_tick << " cells";
  for (const Cell c : plan.path.cells)
    trajectory_ << ' ' << c;
  trajectory_ << '\n';
}

void RobotAgent::publishState(int tick) {
  mrp::msg::RobotState s;
  s.robot_id(self_.id);
  s.tick(tick);
  s.cell(cell_);
  s.plan_version(executing_ ? executing_->version : 0);
  s.latest_plan_version(next_version_ - 1);
  s.settled(settled());
  published_settled_ = s.settled();
  published_latest_version_ = s.latest_plan_version();
  s.step_index(executing_ ? step_ : -1);
  using Status = mrp::msg::RobotStatus;
  s.status(arrived()                  ? Status::ARRIVED
           : !executing_ && !pending_ ? (plan_failures_ > 0 ? Status::FAILED : Status::STARTING)
           : pending_                 ? Status::PLANNING
           : blocked_ticks_ > 0       ? Status::WAITING
                                      : Status::MOVING);
  std::vector<mrp::msg::SeenVersion> seen;
  for (const auto& [id, p] : peers_) {
    if (p.plans.empty() && !p.has_state) continue;
    mrp::msg::SeenVersion v;
    v.robot_id(id);
    v.plan_version(p.latestVersion());
    v.executing_version(p.executing_version);
    v.step_index(p.step_index);
    seen.push_back(v);
  }
  s.seen_versions(std::move(seen));
  state_writer_->write(&s);
  ++messages_sent_;
  ack_due_ = false;
  last_state_publish_ = Clock::now();
}

void RobotAgent::logTick(int tick) {
  trajectory_ << tick << ' ' << cell_ << ' ' << (executing_ ? executing_->version : 0) << ' '
              << step_ << '\n'
              << std::flush;
}

void RobotAgent::writeSummary() {
  nlohmann::json dead = nlohmann::json::array();
  for (const auto& [id, tick] : dead_detected_)
    dead.push_back({{"robot", id}, {"tick", tick}});
  nlohmann::json rejected = rejected_by_reason_;
  const nlohmann::json summary{
      {"robot", self_.id},
      {"arrived", arrived()},
      {"arrival_tick", arrival_tick_},
      {"plan_version", executing_ ? executing_->version : 0},
      {"planned_arrival_tick", executing_ ? executing_->path.arrivalTick() : -1},
      {"planned_first_tick", executing_ ? executing_->path.first_tick : -1},
      {"replans", replans_},
      {"plan_failures", plan_failures_},
      {"waiting_ticks", waiting_ticks_},
      {"waiting_by_reason", waiting_by_reason_},
      {"planning_time_s", planning_time_s_},
      {"messages_sent", messages_sent_},
      {"messages_received", messages_received_},
      {"rejected_samples", rejected_samples_},
      {"rejected_by_reason", rejected},
      {"dead_peers_detected", dead},
      // Where we believe the dead may be: the runner checks a survivor's claim of being cut off
      // from its goal against these.
      {"dead_cells", deadCellsNotOurs()},
      {"revived_peers", revived_peers_},
      {"deaths_awaiting_reports", deaths_awaiting_reports_},
      {"coordinated_plan", coordinated_version_ != 0},
      {"coordinator_fallback", coordinator_given_up_},
      {"coordinator_solution_soc", coordinator_soc_},
      {"loss_probability", config_.loss},
      {"rtps_messages_out", participant_->lossCounters().sent.load()},
      {"rtps_messages_dropped", participant_->lossCounters().dropped.load()},
      {"rtps_messages_partitioned", participant_->lossCounters().partitioned.load()},
      {"last_tick", last_tick_done_},
      {"peers_with_plans", std::count_if(peers_.begin(), peers_.end(),
                                         [](const auto& kv) { return !kv.second.plans.empty(); })}};
  nlohmann::json out = summary;
  if (market_) out["market"] = market_->summary();
  std::ofstream(config_.log_dir / ("robot-" + std::to_string(self_.id) + ".summary.json"))
      << out.dump(2) << "\n";
}

int RobotAgent::run() {
  std::unique_lock lock(mutex_);
  // Our own writers' handles, to tell our samples (echoed back) from a forger's.
  own_writers_.insert(reservation_writer_->get_instance_handle());
  own_writers_.insert(state_writer_->get_instance_handle());
  own_writers_.insert(dead_report_writer_->get_instance_handle());
  const auto step = std::chrono::milliseconds(config_.scenario.step_ms);
  while (!stop_requested_ && !stop_commanded_) {
    const int now = currentTick();
    if (config_.max_ticks > 0 && now > config_.max_ticks) break;
    detectSilentPeers();
    if (now >= 0 && now > last_tick_done_) {
      executeTick(lock, now);
      continue;
    }
    replanIfNeeded(now);
    switchIfAcknowledged();
    peers_changed_ = false;
    // Before the epoch, and between decisions, keep the others informed. Acknowledgements and
    // changes of our own plan or settledness go out at once (a little throttled): the robots
    // below wait for them.
    // Before the start nobody moves: between news a keep-alive within the silence lease is
    // enough, and every sample saved is N datagrams saved while the fleet plans.
    const auto since_publish = Clock::now() - last_state_publish_;
    const auto keep_alive = currentTick() < 0 ? std::max<Clock::duration>(step, silenceLease() / 4)
                                              : Clock::duration(step);
    if ((unpublishedNews() && since_publish >= newsGap()) || since_publish >= keep_alive) {
      publishState(std::max(last_tick_done_, -1));
    }
    Clock::time_point wake_at =
        Clock::now() + (unpublishedNews() ? Clock::duration(newsGap()) : Clock::duration(step / 2));
    if (epoch_ms_) {
      const auto next_tick = std::chrono::milliseconds(
          *epoch_ms_ + static_cast<std::uint64_t>(last_tick_done_ + 1) *
                           static_cast<std::uint64_t>(config_.scenario.step_ms));
      wake_at = std::min(wake_at, Clock::time_point(next_tick));
    }
    wake_.wait_until(lock, wake_at,
                     [&] { return peers_changed_ || stop_commanded_ || stop_requested_.load(); });
  }
  writeSummary();
  return 0;
}

}  // namespace mrp::agent
