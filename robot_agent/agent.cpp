#include "agent.hpp"

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "mrp/agent/leases.hpp"
#include "mrp/dds/wire.hpp"
#include "mrp/explore/line_of_sight.hpp"
#include "mrp/input_error.hpp"
#include "mrp/partition.hpp"

namespace mrp::agent {

namespace {

AgentOptions optionsOf(const AgentConfig& c) {
  AgentOptions o;
  o.patience_ticks = c.patience_ticks;
  o.join_late = c.join_late;
  o.liveliness_lease =
      livelinessLease(c.scenario.step_ms, static_cast<int>(c.scenario.robots.size()) + 8,
                      std::max(c.loss, c.link_loss));
  o.coordinated = c.coordinated;
  o.coordinator_wait = std::chrono::milliseconds(c.coordinator_wait_ms);
  o.max_ticks = c.max_ticks;
  if (c.epoch_ms) o.epoch = fromUnixMs(*c.epoch_ms);
  if (c.scenario.explore.enabled) {
    // The process's simulated sensor is all it reads of the true map.
    o.sensor = explore::simulatedSensor(c.scenario.grid,
                                        explore::SensorModel{c.scenario.explore.sensor_range});
  }
  return o;
}

}  // namespace

dds::ParticipantConfig participantConfigOf(const AgentConfig& c) {
  dds::ParticipantConfig pc;
  pc.domain = c.domain;
  pc.name = "mrp_robot_" + std::to_string(c.robot);
  pc.step_ms = c.scenario.step_ms;
  pc.max_robots = static_cast<int>(c.scenario.robots.size()) + 8;
  pc.network = c.network;
  // Fixed, distinct ports per robot: index in the fleet + 1 (0 is the runner's).
  if (const int index = c.scenario.indexOf(c.robot); index + 1 <= 110)
    pc.participant_id = index + 1;
  return pc;
}

std::ofstream openTrajectoryLog(const AgentConfig& c, const std::string& columns) {
  const Scenario& s = c.scenario;
  const RobotSpec& r = s.robots[static_cast<std::size_t>(s.indexOf(c.robot))];
  const std::string id = std::to_string(c.robot);
  std::filesystem::create_directories(c.log_dir);
  std::ofstream log(c.log_dir / ("robot-" + id + ".log"));
  if (!log) throw InputError(c.log_dir.string() + ": cannot write the trajectory log");
  log << "# robot " << id << " start " << s.grid.cellOf(r.start) << " goal "
      << s.grid.cellOf(r.goal) << " width " << s.grid.width() << "\n# " << columns << "\n"
      << std::flush;
  return log;
}

void writeSummaryFile(const AgentConfig& c, const nlohmann::json& summary) {
  std::ofstream(c.log_dir / ("robot-" + std::to_string(c.robot) + ".summary.json"))
      << summary.dump(2) << "\n";
}

RobotAgent::RobotAgent(AgentConfig config) : config_(std::move(config)) {
  const Scenario& scenario = config_.scenario;
  core_ = std::make_unique<AgentCore>(scenario, config_.robot, optionsOf(config_), wallClock());
  if (config_.epoch_ms) shared_epoch_ms_ = *config_.epoch_ms;
  openLogs();

  dds::ParticipantConfig pc = participantConfigOf(config_);
  pc.max_tasks = std::max(1, static_cast<int>(scenario.tasks.size()));
  pc.max_observations = 2 * scenario.grid.size();
  pc.loss = config_.loss;
  pc.link_loss = std::max(config_.loss, config_.link_loss);
  pc.loss_seed = config_.loss_seed;
  if (!scenario.faults.partitions.empty()) {
    for (const RobotSpec& r : scenario.robots)
      robot_by_participant_.push_back(r.id);  // participant id = index + 1
    pc.link_down = [this](int participant_id) {
      const int index = participant_id - 1;
      if (index < 0 || index >= static_cast<int>(robot_by_participant_.size())) return false;
      const int tick = tickNow();
      return tick >= 0 && partitioned(config_.scenario.faults.partitions, config_.robot,
                                      robot_by_participant_[static_cast<std::size_t>(index)], tick);
    };
  }
  participant_ = std::make_unique<dds::Participant>(pc);
  reservation_writer_ = participant_->createWriter<mrp::msg::Reservation>();
  state_writer_ = participant_->createWriter<mrp::msg::RobotState>();
  dead_report_writer_ = participant_->createWriter<mrp::msg::DeadReport>();
  repair_writer_ = participant_->createWriter<mrp::msg::Repair>();
  // Every writer before the first reader: a sample may arrive (and the core answer it) as soon
  // as a reader exists.
  if (config_.coordinated)
    plan_request_writer_ = participant_->createWriter<mrp::msg::PlanRequest>();
  if (!scenario.tasks.empty())
    market_writer_ = participant_->createWriter<mrp::msg::MarketMessage>();
  if (scenario.explore.enabled)
    observation_writer_ = participant_->createWriter<mrp::msg::Observation>();
  own_writers_ = {reservation_writer_.handle()};  // the four share our writer of mrp/fleet
  if (plan_request_writer_) own_writers_.insert(plan_request_writer_.handle());
  if (market_writer_) own_writers_.insert(market_writer_.handle());
  if (observation_writer_) own_writers_.insert(observation_writer_.handle());
  subscribe();
  control_sub_ = std::make_unique<dds::Subscription<mrp::msg::Control>>(
      *participant_, [this](const auto& c, const auto& w) { onSample(c, w); });
}

RobotAgent::~RobotAgent() {
  // Readers (and their listeners) before the participant that owns them.
  perception_sub_.reset();
  market_sub_.reset();
  coordinated_sub_.reset();
  control_sub_.reset();
  fleet_sub_.reset();
  retired_.clear();
  participant_.reset();
}

void RobotAgent::subscribe() {
  // The new readers first: samples that reach both are taken twice, which the core ignores.
  const Scenario& scenario = config_.scenario;
  const auto on = [this](const auto& m, const auto& w) { onSample(m, w); };
  auto fleet = std::make_unique<dds::FleetSubscription>(
      *participant_,
      dds::FleetCallbacks{on, on, on, on,
                          [this](const auto& w, dds::WriterLoss why) { onWriterLost(w, why); }});
  std::unique_ptr<dds::Subscription<mrp::msg::CoordinatedPlan>> coordinated;
  if (config_.coordinated) {
    coordinated = std::make_unique<dds::Subscription<mrp::msg::CoordinatedPlan>>(
        *participant_, [this](const auto& p, const auto& w) { onSample(p, w); });
  }
  std::unique_ptr<dds::Subscription<mrp::msg::MarketMessage>> market;
  if (!scenario.tasks.empty()) {
    // Bids and declines reach us only when addressed to us (mrp/dds/market_inbox_filter.hpp).
    market = std::make_unique<dds::Subscription<mrp::msg::MarketMessage>>(
        *participant_, [this](const auto& m, const auto& w) { onSample(m, w); },
        dds::Subscription<mrp::msg::MarketMessage>::LostCallback{}, config_.robot);
  }
  std::unique_ptr<dds::Subscription<mrp::msg::Observation>> observations;
  if (scenario.explore.enabled) {
    observations = std::make_unique<dds::Subscription<mrp::msg::Observation>>(
        *participant_, [this](const auto& o, const auto& w) { onSample(o, w); });
  }
  std::unique_ptr<dds::Subscription<mrp::msg::Perception>> views;
  if (!scenario.teams.empty()) {
    views = std::make_unique<dds::Subscription<mrp::msg::Perception>>(
        *participant_, [this](const auto& v, const auto& w) { onSample(v, w); });
  }
  ++subscriptions_made_;
  if (fleet_sub_) fleet_mismatched_before_ += fleet_sub_->mismatched();
  // The old readers are muted, not deleted: Fast DDS 2.9's liveliness thread crashed in
  // WLP::sub_liveliness_changed on a reader deleted under it (3 of 100 agents at N = 100).
  const auto replace = [this](auto& sub, auto fresh) {
    if (sub) {
      sub->mute();
      retired_.push_back(std::shared_ptr<void>(std::move(sub)));
    }
    sub = std::move(fresh);
  };
  replace(fleet_sub_, std::move(fleet));
  replace(coordinated_sub_, std::move(coordinated));
  replace(market_sub_, std::move(market));
  replace(observation_sub_, std::move(observations));
  replace(perception_sub_, std::move(views));
}

int RobotAgent::tickNow() const {
  const std::uint64_t epoch = shared_epoch_ms_.load();
  if (epoch == 0) return -1;
  const TickClock clock(fromUnixMs(epoch), std::chrono::milliseconds(config_.scenario.step_ms));
  return clock.tickAt(wallClock());
}

bool RobotAgent::stuck(RobotId from, bool plans) const {
  if (subscriptions_made_.load() > 1) return false;  // renewed: the link is fresh
  const int tick = tickNow();
  if (tick < 0) return false;
  return std::any_of(config_.stuck_links.begin(), config_.stuck_links.end(), [&](const auto& l) {
    return l.from == from && tick >= l.tick && (plans || l.everything);
  });
}

void RobotAgent::openLogs() {
  const Scenario& s = config_.scenario;
  const std::string id = std::to_string(config_.robot);
  trajectory_ = openTrajectoryLog(config_, "tick cell plan_version step");
  if (s.tasks.empty()) return;
  tasks_.open(config_.log_dir / ("robot-" + id + ".tasks.log"));
  if (!tasks_) throw InputError(config_.log_dir.string() + ": cannot write the task log");
  tasks_ << "# robot " << id << " tasks: pickup|done TASK TICK\n" << std::flush;
}

Sender RobotAgent::senderOf(const dds::Handle& writer) {
  const auto [it, added] = writer_ids_.try_emplace(writer, writer_ids_.size() + 1);
  return {it->second, own_writers_.count(writer) > 0};
}

template <class Wire>
void RobotAgent::onSample(const Wire& w, const dds::Handle& writer) {
  if (!config_.stuck_links.empty()) {
    if constexpr (std::is_same_v<Wire, mrp::msg::Reservation>) {
      if (stuck(w.robot_id(), true)) return;
    } else if constexpr (std::is_same_v<Wire, mrp::msg::RobotState>) {
      if (stuck(w.robot_id(), false)) return;
    } else if constexpr (std::is_same_v<Wire, mrp::msg::DeadReport>) {
      if (stuck(w.reporter(), false)) return;
    }
  }
  std::lock_guard lock(mutex_);
  if constexpr (std::is_same_v<Wire, mrp::msg::Perception>)
    core_->see(dds::fromWire(w));
  else
    core_->receive(dds::fromWire(w), senderOf(writer), wallClock());
  if (const auto clock = core_->clock()) shared_epoch_ms_ = unixMs(clock->epoch());
  carryOut(core_->takeOutput());
  if (core_->hasNews() || core_->finished()) wake_.notify_all();
}

void RobotAgent::onWriterLost(const dds::Handle& writer, dds::WriterLoss why) {
  std::lock_guard lock(mutex_);
  core_->writerLost(
      senderOf(writer).writer,
      why == dds::WriterLoss::Unmatched ? WriterLoss::Unmatched : WriterLoss::LivelinessLost,
      wallClock());
  carryOut(core_->takeOutput());
  if (core_->hasNews()) wake_.notify_all();
}

void RobotAgent::publish(const Message& m) {
  std::visit(
      [&](const auto& msg) {
        using T = std::decay_t<decltype(msg)>;
        // The core sends only what this robot's mode has a writer for.
        const auto send = [&](const auto& writer) {
          if (!writer) throw std::logic_error("no writer for a message the core sent");
          writer.write(dds::toWire(msg));
        };
        if constexpr (std::is_same_v<T, ReservationMsg>) send(reservation_writer_);  // mrp/fleet
        if constexpr (std::is_same_v<T, StateMsg>) send(state_writer_);
        if constexpr (std::is_same_v<T, DeadReportMsg>) send(dead_report_writer_);
        if constexpr (std::is_same_v<T, PlanRequestMsg>) send(plan_request_writer_);
        if constexpr (std::is_same_v<T, MarketMessage>) send(market_writer_);
        if constexpr (std::is_same_v<T, RepairMsg>) send(repair_writer_);
        if constexpr (std::is_same_v<T, ObservationMsg>) send(observation_writer_);
      },
      m);
}

void RobotAgent::carryOut(std::vector<Output> outputs) {
  for (const Output& o : outputs) {
    if (const auto* m = std::get_if<Message>(&o)) {
      publish(*m);
    } else if (const auto* t = std::get_if<ExecutedTick>(&o)) {
      trajectory_ << t->tick << ' ' << t->cell << ' ' << t->plan_version << ' ' << t->step << '\n'
                  << std::flush;
    } else if (const auto* e = std::get_if<TaskEvent>(&o)) {
      tasks_ << (e->kind == TaskEvent::Kind::Pickup ? "pickup " : "done ") << e->task << ' '
             << e->tick << '\n'
             << std::flush;
    } else if (std::holds_alternative<RenewSubscriptions>(o)) {
      renew_due_ = true;  // by the run loop, without our lock: DDS calls listeners under its own
    } else if (const auto* n = std::get_if<LogNote>(&o)) {
      if (n->log == LogNote::Log::Event) {
        spdlog::log(n->detail ? spdlog::level::debug : spdlog::level::info, n->text);
        continue;
      }
      std::ofstream& log = n->log == LogNote::Log::Tasks ? tasks_ : trajectory_;
      log << "# " << n->text << '\n' << std::flush;
    }
  }
}

void RobotAgent::writeSummary() {
  nlohmann::json out = core_->summary();
  out["loss_probability"] = config_.loss;
  out["rtps_messages_out"] = participant_->lossCounters().sent.load();
  out["rtps_messages_dropped"] = participant_->lossCounters().dropped.load();
  out["participants_dropped"] = participant_->participantsDropped();
  out["foreign_participants"] = participant_->foreignParticipants();
  // Samples of mrp/fleet whose key and content disagreed (never from a well-formed writer).
  out["fleet_mismatched_samples"] = fleet_mismatched_before_ + fleet_sub_->mismatched();
  out["rtps_messages_partitioned"] = participant_->lossCounters().partitioned.load();
  writeSummaryFile(config_, out);
}

int RobotAgent::run() {
  std::unique_lock lock(mutex_);
  while (!stop_requested_) {
    const Time wake_at = core_->step(wallClock());
    carryOut(core_->takeOutput());
    if (core_->finished()) break;
    if (std::exchange(renew_due_, false)) {
      lock.unlock();
      subscribe();
      lock.lock();
      continue;
    }
    wake_.wait_until(lock, std::chrono::system_clock::time_point(wake_at.time_since_epoch()), [&] {
      return core_->hasNews() || core_->finished() || stop_requested_.load();
    });
  }
  writeSummary();
  return 0;
}

}  // namespace mrp::agent
