#include "mrp/team/team_node.hpp"

#include "mrp/team/leader_route.hpp"
#include "mrp/team/team_setup.hpp"

namespace mrp::team {

TeamNode::TeamNode(const Scenario& scenario, RobotId self, bool communication)
    : scenario_(scenario), self_(self), fleet_(scenario.robotIds()) {
  const std::vector<TeamSpec>& teams = scenario.teams;
  const RobotSpec& r = scenario.robots.at(static_cast<std::size_t>(scenario.indexOf(self)));
  MemberSetup setup = memberSetupOf(scenario, teamOf(teams, self), self);
  if (communication && setup.line.size() > 1)
    election_ = std::make_unique<LeaderElection>(setup.line, self);
  member_ =
      std::make_unique<TeamMember>(scenario.grid, std::move(setup), scenario.grid.cellOf(r.start));
  const TeamSpec* team = scenario.teamOf(self);
  plans_ = communication && team != nullptr && team->leader == self;
  for (const TeamSpec& t : scenario.teams)
    if (plans_ && t.leader < self) leaders_before_.push_back(t.leader);
}

void TeamNode::receive(const agent::ReservationMsg& r) {
  if (std::find(leaders_before_.begin(), leaders_before_.end(), r.robot) == leaders_before_.end())
    return;
  if (r.first_tick != 0 || r.cells.empty() ||
      std::any_of(r.cells.begin(), r.cells.end(),
                  [&](Cell c) { return !scenario_.grid.passable(c); })) {
    ++rejected_["bad leader plan"];
    return;
  }
  above_[r.robot] = r.cells;
}

void TeamNode::planIfDue(Time now, int tick) {
  if (!plans_ || planned_) return;
  if (!first_step_) first_step_ = now;
  if (tick < 0 && above_.size() < leaders_before_.size() &&
      now - *first_step_ < std::chrono::seconds(3))
    return;
  planned_ = true;
  std::vector<Path> above;
  agent::ReservationMsg r;
  for (const auto& [id, path] : above_) {
    above.push_back(path);
    r.basis.push_back({id, 1});
  }
  const LeaderPlan plan =
      planLeaderRoute(scenario_.grid, member_->cell(), member_->setup().route, above);
  if (plan.route.empty()) return;  // no path: the scenario's route around what it sees
  member_->followRoute(plan.route);
  planned_arrival_ = static_cast<int>(plan.path.size()) - 1;
  planned_turns_ = plan.route.size();
  r.robot = self_;
  r.priority = self_;
  r.plan_version = 1;
  r.cells = plan.path;
  outbox_.publish(std::move(r));
}

void TeamNode::receive(const TeamVote& v) {
  if (!election_) return;
  if (fleet_.indexOf(v.voter) < 0 || fleet_.indexOf(v.candidate) < 0) {
    ++rejected_["vote naming a robot not of the fleet"];
    return;
  }
  election_->receive(v);
}

void TeamNode::peerLost(RobotId id) {
  // After STOP the others leave, which is no death.
  if (election_ && !finished_) election_->believeDead(id);
}

std::optional<TeamVote> TeamNode::takeVote() {
  if (!election_ || !vote_due_) return std::nullopt;
  vote_due_ = false;
  vote_sent_ = election_->vote();
  return vote_sent_;
}

void TeamNode::go(Time epoch) {
  if (!clock_) clock_ = TickClock(epoch, std::chrono::milliseconds(scenario_.step_ms));
}

void TeamNode::receive(const agent::ControlMsg& c, Time now) {
  if (c.command == agent::ControlCommand::Stop) return stop();
  if (!plausibleEpoch(c.epoch_ms, now)) {
    ++rejected_["implausible epoch"];
    return;
  }
  go(fromUnixMs(c.epoch_ms));
}

void TeamNode::receive(const PerceptionSample& p) {
  if (p.observer != self_) return;  // another robot's view
  if (auto why = checkPerception(p, scenario_.grid, fleet_)) {
    ++rejected_[*why];
    return;
  }
  if (!view_ || p.seen.tick > view_->tick) view_ = p.seen;
}

Time TeamNode::step(Time now) {
  const Duration step = std::chrono::milliseconds(scenario_.step_ms);
  if (finished_) return now + step;
  const int tick = clock_ ? clock_->tickAt(now) : -1;
  planIfDue(now, tick);
  if (tick < 0) {
    // Before GO: a report now and then says we are here and ready.
    if (now - last_state_ >= step) {
      publishState(-1);
      last_state_ = now;
    }
    return clock_ ? std::min(now + step, clock_->startOf(0)) : now + step;
  }
  if (tick > last_tick_done_) {
    const bool have_view = view_ && view_->tick == tick - 1;
    const Time deadline = clock_->within(tick, 0.6);
    if (tick > 0 && !have_view && now < deadline) return deadline;  // the view may come
    decide(tick);
  }
  return clock_->startOf(last_tick_done_ + 1);
}

void TeamNode::decide(int tick) {
  // Tick 0 is where the robot starts. A view of another tick than the one before is stale, and
  // the member stays on it.
  if (tick > 0) {
    const Perception none{-2, {}};
    const Perception& seen = view_ ? *view_ : none;
    if (seen.tick != tick - 1) ++late_views_;
    if (election_) {
      elected_ = election_->elected();
      member_->elect(elected_);
    }
    member_->step(tick, seen);
    if (election_) {
      for (const RobotId id : member_->setup().line)
        if (member_->seenDead(id)) election_->believeDead(id);
    }
  }
  outbox_.executed({tick, member_->cell(), 0, 0});
  if (election_ && (election_->vote() != vote_sent_ || tick - vote_sent_at_ >= 10)) {
    vote_due_ = true;
    vote_sent_at_ = tick;
  }
  publishState(tick);
  last_tick_done_ = tick;
}

void TeamNode::publishState(int tick) {
  agent::StateMsg s;
  s.robot = self_;
  s.tick = tick;
  s.cell = member_->cell();
  s.plan_version = s.latest_plan_version = planned_arrival_ >= 0 ? 1 : 0;
  // A leader that may still plan says so: the runner's start gate waits for it.
  const PeerStatus before_go = plans_ && !planned_ ? PeerStatus::Planning : PeerStatus::Starting;
  s.status = tick < 0 ? before_go : done() ? PeerStatus::Arrived : PeerStatus::Moving;
  s.target = member_->setup().goal;
  s.seen = std::make_shared<SeenList>();
  outbox_.publish(std::move(s));
}

nlohmann::json TeamNode::summary() const {
  nlohmann::json against = nlohmann::json::array();
  for (const auto& [id, path] : above_)
    against.push_back(id);
  return {{"robot", self_},
          {"arrived", done()},
          {"settled_beside_goal", member_->settled()},
          {"following", member_->following()},
          {"leading", member_->leading()},
          {"paced_ticks", member_->pacedTicks()},
          {"gave_way", member_->gaveWay()},
          {"late_views", late_views_},
          {"last_tick", last_tick_done_},
          {"rejected_by_reason", rejected_},
          {"elected", elected_ ? nlohmann::json(*elected_) : nlohmann::json(nullptr)},
          {"planned_arrival_tick", planned_arrival_},
          {"planned_turns", planned_turns_},
          {"planned_against", against},
          {"believed_dead",
           election_ ? nlohmann::json(election_->believedDead()) : nlohmann::json::array()}};
}

}  // namespace mrp::team
