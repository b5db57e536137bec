#include "mrp/team/perception_server.hpp"

#include <algorithm>

#include "mrp/team/team_setup.hpp"

namespace mrp::team {

namespace {

std::map<RobotId, Cell> startsOf(const Scenario& s) {
  std::map<RobotId, Cell> out;
  for (const RobotSpec& r : s.robots)
    out[r.id] = s.grid.cellOf(r.start);
  return out;
}

std::set<RobotId> planningRobotsOf(const Scenario& s) {
  const std::vector<RobotId> ids = s.planningRobotIds();
  return {ids.begin(), ids.end()};
}

constexpr double kDeadline = 0.2;  // of the tick after: views later than that are of little use

}  // namespace

PerceptionServer::PerceptionServer(const Scenario& scenario)
    : scenario_(scenario), world_(scenario.grid, startsOf(scenario), planningRobotsOf(scenario)) {
  // A planning robot beside the teams sees the team robots around it with the widest sensor
  // of a team (mrp/agent/team_robots.hpp).
  int widest = 2;
  for (const TeamSpec& t : scenario.teams)
    widest = std::max(widest, t.sensor_range);
  for (const RobotSpec& r : scenario.robots) {
    const TeamSpec* team = scenario.teamOf(r.id);
    range_[r.id] = team != nullptr ? team->sensor_range : widest;
    last_report_[r.id] = 0;
  }
}

void PerceptionServer::go(Time epoch) {
  if (!clock_) clock_ = TickClock(epoch, std::chrono::milliseconds(scenario_.step_ms));
}

void PerceptionServer::report(RobotId id, int tick, Cell cell) {
  const auto it = last_report_.find(id);
  if (tick < 0 || it == last_report_.end()) return;
  world_.report(id, tick, cell);
  it->second = std::max(it->second, tick);
}

void PerceptionServer::died(RobotId id, Cell cell) {
  world_.died(id, cell);
  last_report_.erase(id);
}

bool PerceptionServer::allReported(int tick) const {
  for (const auto& [id, last] : last_report_)
    if (last < tick) return false;
  return true;
}

std::optional<Time> PerceptionServer::nextDeadline() const {
  if (!clock_) return std::nullopt;
  return clock_->within(next_ + 1, kDeadline);
}

std::vector<PerceptionSample> PerceptionServer::due(Time now) {
  std::vector<PerceptionSample> out;
  if (!clock_) return out;
  // A tick whose views are overdue by more than a tick is skipped: its robots decided already.
  const int current = clock_->tickAt(now);
  if (current - 1 > next_) next_ = current - 1;
  for (;;) {
    const bool complete = allReported(next_);
    if (!complete && now < *nextDeadline()) break;
    ++(complete ? on_time_ : at_deadline_);
    for (const auto& [id, last] : last_report_) {
      if (auto seen = world_.perceptionOf(id, next_, range_.at(id)))
        out.push_back({id, std::move(*seen)});
    }
    ++next_;
    if (next_ > current) break;  // not before the robots can have moved
  }
  return out;
}

}  // namespace mrp::team
