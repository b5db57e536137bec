#include "monitor.hpp"

#include <algorithm>

#include "mrp/dds/fleet_updates.hpp"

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
  reservations_ = std::make_unique<dds::Subscription<msg::Reservation>>(
      participant_, [this](const auto& r, const auto&) {
        std::lock_guard lock(mutex_);
        if (dds::checkReservation(r, limits_, -1)) return void(++rejected_);
        dds::recordReservation(peers_.at(r.robot_id()), r);
      });
  states_ = std::make_unique<dds::Subscription<msg::RobotState>>(
      participant_, [this](const auto& s, const auto&) {
        std::lock_guard lock(mutex_);
        if (dds::checkState(s, limits_, -1)) return void(++rejected_);
        dds::recordState(peers_.at(s.robot_id()), s);
      });
}

FleetPeers Monitor::peers() const {
  std::lock_guard lock(mutex_);
  return peers_;
}

std::int64_t Monitor::rejected() const {
  std::lock_guard lock(mutex_);
  return rejected_;
}

void Monitor::go(Time epoch) {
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
