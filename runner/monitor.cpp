#include "monitor.hpp"

#include <algorithm>

#include "mrp/dds/fleet_updates.hpp"
#include "mrp/dds/wire.hpp"

namespace mrp::runner {

namespace {

dds::ParticipantConfig participantConfig(const ResolvedRun& run) {
  dds::ParticipantConfig pc;
  pc.domain = run.settings.domain;
  pc.name = "mrp_runner";
  pc.participant_id = 0;
  pc.step_ms = run.settings.step_ms;
  pc.max_robots = static_cast<int>(run.scenario.robots.size()) + 8;
  pc.link_loss = run.settings.link_loss;
  pc.network = run.settings.network;
  return pc;
}

}  // namespace

Monitor::Monitor(const ResolvedRun& run)
    : grid_(run.scenario.grid),
      limits_{&grid_, &fleet_, std::max(10000, 4 * run.scenario.grid.size()), 1000},
      participant_(participantConfig(run)) {
  std::vector<RobotId> ids;
  for (const auto& r : run.scenario.robots) {
    ids.push_back(r.id);
    peers_[r.id].id = r.id;
  }
  fleet_ = agent::FleetIds(std::move(ids));
  control_ = participant_.createWriter<msg::Control>();
  if (!run.scenario.teams.empty()) {
    rng_.seed(run.settings.seed);
    perception_loss_ = run.perception_loss;
    world_ = std::make_unique<team::PerceptionServer>(run.scenario);
    perception_ = participant_.createWriter<msg::Perception>();
  }
  dds::FleetCallbacks on;
  on.reservation = [this](const auto& r, const auto&) {
    std::lock_guard lock(mutex_);
    if (dds::checkReservation(r, limits_, -1)) return void(++rejected_);
    dds::recordReservation(peers_.at(r.robot_id()), r);
  };
  on.state = [this](const auto& s, const auto&) {
    std::lock_guard lock(mutex_);
    if (dds::checkState(s, limits_, -1)) return void(++rejected_);
    dds::recordState(peers_.at(s.robot_id()), s);
    if (!world_) return;
    world_->report(s.robot_id(), s.tick(), s.cell());
    publishDueViews();
  };
  fleet_sub_ = std::make_unique<dds::FleetSubscription>(participant_, std::move(on));
}

FleetPeers Monitor::peers() const {
  std::lock_guard lock(mutex_);
  return peers_;
}

std::int64_t Monitor::rejected() const {
  std::lock_guard lock(mutex_);
  return rejected_ + fleet_sub_->mismatched();
}

void Monitor::publishDueViews() {
  for (const team::PerceptionSample& p : world_->due(wallClock())) {
    if (perception_loss_ > 0.0 && std::bernoulli_distribution(perception_loss_)(rng_)) {
      ++views_lost_;
      continue;
    }
    perception_.write(dds::toWire(p));
    ++views_sent_;
  }
}

void Monitor::died(RobotId id, Cell cell) {
  std::lock_guard lock(mutex_);
  if (!world_) return;
  world_->died(id, cell);
  publishDueViews();
}

void Monitor::servePerceptions() {
  std::lock_guard lock(mutex_);
  if (world_) publishDueViews();
}

nlohmann::json Monitor::perceptionCounts() const {
  std::lock_guard lock(mutex_);
  if (!world_) return nullptr;
  return {{"views_sent", views_sent_},
          {"views_lost", views_lost_},
          {"ticks_with_every_report", world_->viewsOnTime()},
          {"ticks_at_the_deadline", world_->viewsAtDeadline()}};
}

void Monitor::go(Time epoch) {
  if (world_) {
    std::lock_guard lock(mutex_);
    world_->go(epoch);
    publishDueViews();
  }
  msg::Control go;
  go.command(msg::GO);
  go.epoch_ms(unixMs(epoch));
  control_.write(go);
}

void Monitor::stop() {
  msg::Control stop;
  stop.command(msg::STOP);
  control_.write(stop);
}

}  // namespace mrp::runner
