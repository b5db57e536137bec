#include "team_agent.hpp"

#include <nlohmann/json.hpp>
#include <random>

#include "mrp/dds/wire.hpp"

namespace mrp::agent {

namespace {

dds::ParticipantConfig participantConfig(const AgentConfig& c) {
  dds::ParticipantConfig pc = participantConfigOf(c);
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
  trajectory_ = openTrajectoryLog(config_, "tick cell plan_version step (a team robot: no plans)");
  participant_ = std::make_unique<dds::Participant>(participantConfig(config_));
  state_writer_ = participant_->createWriter<mrp::msg::RobotState>();
  const auto deliver = [this](const auto& sample, const auto&) { onSample(sample); };
  perception_sub_ =
      std::make_unique<dds::Subscription<mrp::msg::Perception>>(*participant_, deliver);
  if (!config_.comm_off) listenToTheTeam();
  control_sub_ = std::make_unique<dds::Subscription<mrp::msg::Control>>(*participant_, deliver);
}

template <class Wire>
void TeamAgent::onSample(const Wire& w) {
  std::lock_guard lock(mutex_);
  if constexpr (std::is_same_v<Wire, mrp::msg::Control>)
    node_.receive(dds::fromWire(w), wallClock());
  else
    node_.receive(dds::fromWire(w));
  wake();
}

void TeamAgent::wake() {
  news_ = true;
  wake_.notify_all();
}

void TeamAgent::listenToTheTeam() {
  vote_writer_ = participant_->createWriter<mrp::msg::TeamVote>();
  plan_writer_ = participant_->createWriter<mrp::msg::Reservation>();
  const auto deliver = [this](const auto& sample, const auto&) { onSample(sample); };
  vote_sub_ = std::make_unique<dds::Subscription<mrp::msg::TeamVote>>(*participant_, deliver);
  dds::FleetCallbacks on;
  on.reservation = deliver;
  on.state = [this](const auto& s, const auto& writer) {
    std::lock_guard lock(mutex_);
    if (config_.scenario.indexOf(s.robot_id()) >= 0 && s.robot_id() != config_.robot)
      robot_of_writer_.try_emplace(writer, s.robot_id());
  };
  on.writer_lost = [this](const auto& writer, dds::WriterLoss) {
    std::lock_guard lock(mutex_);
    if (const auto it = robot_of_writer_.find(writer); it != robot_of_writer_.end()) {
      node_.peerLost(it->second);
      wake();
    }
  };
  fleet_sub_ = std::make_unique<dds::FleetSubscription>(*participant_, std::move(on));
}

TeamAgent::~TeamAgent() {
  fleet_sub_.reset();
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
  writeSummaryFile(config_, out);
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
