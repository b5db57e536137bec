#include "team_agent.hpp"

#include <nlohmann/json.hpp>
#include <random>

#include "mrp/dds/wire.hpp"
#include "mrp/input_error.hpp"

namespace mrp::agent {

namespace {

dds::ParticipantConfig participantConfig(const AgentConfig& c) {
  dds::ParticipantConfig pc;
  pc.domain = c.domain;
  pc.name = "mrp_robot_" + std::to_string(c.robot);
  pc.step_ms = c.scenario.step_ms;
  pc.max_robots = static_cast<int>(c.scenario.robots.size()) + 8;
  if (const int index = c.scenario.indexOf(c.robot); index + 1 <= 110)
    pc.participant_id = index + 1;
  // Communication faults touch the links between robots only, never what the world model
  // hears of us (our sensor's side). --comm-off cuts them all, loss drops a share.
  if (c.comm_off || c.loss > 0.0) {
    auto rng = std::make_shared<std::pair<std::mutex, std::mt19937_64>>();
    rng->second.seed(c.loss_seed);
    pc.link_down = [rng, off = c.comm_off, p = c.loss](int participant_id) {
      if (participant_id == 0) return false;  // the runner
      if (off) return true;
      std::lock_guard lock(rng->first);
      return std::uniform_real_distribution<double>(0.0, 1.0)(rng->second) < p;
    };
  }
  return pc;
}

}  // namespace

TeamAgent::TeamAgent(AgentConfig config)
    : config_(std::move(config)), node_(config_.scenario, config_.robot, !config_.comm_off) {
  if (config_.epoch_ms) node_.go(fromUnixMs(*config_.epoch_ms));
  const std::string id = std::to_string(config_.robot);
  const Scenario& s = config_.scenario;
  const RobotSpec& r = s.robots[static_cast<std::size_t>(s.indexOf(config_.robot))];
  std::filesystem::create_directories(config_.log_dir);
  trajectory_.open(config_.log_dir / ("robot-" + id + ".log"));
  if (!trajectory_)
    throw InputError(config_.log_dir.string() + ": cannot write the trajectory log");
  trajectory_ << "# robot " << id << " start " << s.grid.cellOf(r.start) << " goal "
              << s.grid.cellOf(r.goal) << " width " << s.grid.width()
              << "\n# tick cell plan_version step (a team robot: no plans)\n"
              << std::flush;
  participant_ = std::make_unique<dds::Participant>(participantConfig(config_));
  state_writer_ = participant_->createWriter<mrp::msg::RobotState>();
  perception_sub_ = std::make_unique<dds::Subscription<mrp::msg::Perception>>(
      *participant_, [this](const auto& p, const auto&) {
        std::lock_guard lock(mutex_);
        node_.receive(dds::fromWire(p));
        news_ = true;
        wake_.notify_all();
      });
  if (!config_.comm_off) listenToTheTeam();
  control_sub_ = std::make_unique<dds::Subscription<mrp::msg::Control>>(
      *participant_, [this](const auto& c, const auto&) {
        std::lock_guard lock(mutex_);
        node_.receive(dds::fromWire(c), wallClock());
        news_ = true;
        wake_.notify_all();
      });
}

void TeamAgent::listenToTheTeam() {
  vote_writer_ = participant_->createWriter<mrp::msg::TeamVote>();
  plan_writer_ = participant_->createWriter<mrp::msg::Reservation>();
  plan_sub_ = std::make_unique<dds::Subscription<mrp::msg::Reservation>>(
      *participant_, [this](const auto& r, const auto&) {
        std::lock_guard lock(mutex_);
        node_.receive(dds::fromWire(r));
        news_ = true;
        wake_.notify_all();
      });
  const auto wake = [this] {
    news_ = true;
    wake_.notify_all();
  };
  vote_sub_ = std::make_unique<dds::Subscription<mrp::msg::TeamVote>>(
      *participant_, [this, wake](const auto& v, const auto&) {
        std::lock_guard lock(mutex_);
        node_.receive(dds::fromWire(v));
        wake();
      });
  state_sub_ = std::make_unique<dds::Subscription<mrp::msg::RobotState>>(
      *participant_,
      [this](const auto& s, const auto& writer) {
        std::lock_guard lock(mutex_);
        if (config_.scenario.indexOf(s.robot_id()) >= 0 && s.robot_id() != config_.robot)
          robot_of_writer_.try_emplace(writer, s.robot_id());
      },
      [this, wake](const auto& writer, dds::WriterLoss) {
        std::lock_guard lock(mutex_);
        if (const auto it = robot_of_writer_.find(writer); it != robot_of_writer_.end()) {
          node_.peerLost(it->second);
          wake();
        }
      });
}

TeamAgent::~TeamAgent() {
  state_sub_.reset();
  plan_sub_.reset();
  vote_sub_.reset();
  control_sub_.reset();
  perception_sub_.reset();
  participant_.reset();
}

void TeamAgent::carryOut() {
  for (const Output& o : node_.takeOutput()) {
    if (const auto* m = std::get_if<Message>(&o)) {
      if (const auto* s = std::get_if<StateMsg>(m)) state_writer_.write(dds::toWire(*s));
      if (const auto* r = std::get_if<ReservationMsg>(m); r && plan_writer_)
        plan_writer_.write(dds::toWire(*r));
    } else if (const auto* t = std::get_if<ExecutedTick>(&o)) {
      trajectory_ << t->tick << ' ' << t->cell << " 0 0\n" << std::flush;
      if (config_.max_ticks > 0 && t->tick >= config_.max_ticks) node_.stop();
    }
  }
  if (const auto vote = node_.takeVote()) vote_writer_.write(dds::toWire(*vote));
}

void TeamAgent::writeSummary() {
  nlohmann::json out = node_.summary();
  out["comm_off"] = config_.comm_off;
  out["rtps_messages_out"] = participant_->lossCounters().sent.load();
  out["rtps_messages_dropped"] = participant_->lossCounters().dropped.load();
  out["rtps_messages_cut"] = participant_->lossCounters().partitioned.load();
  std::ofstream(config_.log_dir / ("robot-" + std::to_string(config_.robot) + ".summary.json"))
      << out.dump(2) << "\n";
}

int TeamAgent::run() {
  std::unique_lock lock(mutex_);
  while (!stop_requested_ && !node_.finished()) {
    news_ = false;
    const Time wake_at = node_.step(wallClock());
    carryOut();
    if (node_.finished()) break;
    wake_.wait_until(lock, std::chrono::system_clock::time_point(wake_at.time_since_epoch()),
                     [&] { return news_ || stop_requested_.load(); });
  }
  writeSummary();
  return 0;
}

}  // namespace mrp::agent
