#include "mrp/agent/explore_behaviour.hpp"

#include "mrp/agent/route_legs.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/explore/exploration_verdict.hpp"
#include "mrp/explore/greedy_mapping.hpp"
#include "mrp/single_agent_planner.hpp"

namespace mrp::agent {

ExploreBehaviour::ExploreBehaviour(int width, int height, RobotId self, Cell start,
                                   explore::SensorModel model, Sensor sensor,
                                   const PeerTable& peers, PriorityKey priority, bool distributed)
    : self_(self),
      start_(start),
      model_(model),
      sensor_(std::move(sensor)),
      peers_(peers),
      priority_(priority),
      distributed_(distributed),
      belief_(width, height),
      known_free_(belief_.knownFreeGrid()),
      known_distances_(known_free_),
      at_(start),
      known_since_(static_cast<std::size_t>(width * height), -1),
      sensed_(static_cast<std::size_t>(width * height), 0),
      visited_(static_cast<std::size_t>(width * height), 0),
      last_cell_(start) {
  if (belief_.inBounds(start)) visited_[static_cast<std::size_t>(start)] = 1;  // put down there
}

void ExploreBehaviour::poll(int tick, Time, Outbox& out) {
  if (!sensed_start_) {
    sense(start_, out);  // what the robot sees where it was put down
    sensed_start_ = true;
  }
  greetLateJoiners(tick, out);
  if (tick != tick_ || belief_changed_) {
    tick_ = tick;
    retarget(tick);
  }
}

void ExploreBehaviour::greetLateJoiners(int tick, Outbox& out) {
  if (heard_.size() == peers_.all().size()) return;  // every peer heard: nobody new (each poll)
  bool greet = false;
  for (const PeerView& p : peers_.all()) {
    if (!p.has_state || !heard_.insert(p.id).second) continue;
    greet = greet || tick >= 0;
  }
  if (!greet || belief_.knownCount() == 0) return;
  ObservationMsg m;
  m.robot = self_;
  m.from = at_;
  for (Cell c = 0; c < belief_.size(); ++c) {
    if (belief_.at(c) == explore::Belief::Free) m.free.push_back(c);
    if (belief_.at(c) == explore::Belief::Blocked) m.blocked.push_back(c);
  }
  publish(std::move(m), out);
}

void ExploreBehaviour::publish(ObservationMsg m, Outbox& out) {
  m.seq = ++seq_;
  ++deltas_sent_;
  delta_bytes_ += 20 + 4 * static_cast<std::int64_t>(m.free.size() + m.blocked.size());
  out.publish(std::move(m));
}

bool ExploreBehaviour::receive(const Message& m, const Sender&, Time, Outbox&) {
  const auto* o = std::get_if<ObservationMsg>(&m);
  if (o == nullptr || o->robot == self_) return false;
  if (!join(o->from, o->free, o->blocked)) return false;
  return retarget(tick_);
}

std::vector<Cell> ExploreBehaviour::waypoints() const {
  return target_ ? std::vector<Cell>{*target_} : std::vector<Cell>{};
}

bool ExploreBehaviour::replanDue(const PlanView& plans) const {
  return plans.planned_waypoints != nullptr && *plans.planned_waypoints != waypoints();
}

SingleAgentResult ExploreBehaviour::planRoute(const ReservationTable& table, Cell anchor,
                                              int anchor_tick, const std::vector<Cell>& waypoints,
                                              Cell target, const Deadline& deadline) {
  // Through known-free cells only: the distances are the known-free map's.
  std::vector<Cell> legs = waypoints;
  legs.push_back(target);
  std::size_t failed = legs.size();
  SingleAgentResult r =
      planLegs(table, anchor, anchor_tick, legs, known_distances_, deadline, &failed);
  // No way there, or none back from there in time (a robot whose only way out is the home of
  // a robot above it must be back before that one is): another target next time. Not when
  // the dead cut the way back off for good: the core then plans for the target and a cell
  // short of the goal.
  if (!r.solved() && failed < legs.size() && target_ &&
      (legs[failed] == *target_ || (failed + 1 == legs.size() && failed > 0 &&
                                    legs[failed - 1] == *target_ && wayOpen(*target_, target)))) {
    unreachable_.insert(*target_);
    belief_changed_ = true;  // choose again at the next poll
  }
  return r;
}

bool ExploreBehaviour::wayOpen(Cell from, Cell to) const {
  std::vector<Cell> dead;
  for (std::size_t c = 0; c < dead_cells_.size(); ++c)
    if (dead_cells_[c]) dead.push_back(static_cast<Cell>(c));
  return DistanceTable(known_free_.withBlocked(dead), to).reachable(from);
}

void ExploreBehaviour::peerDead(RobotId, const std::vector<Cell>& blocked, Time, Outbox&) {
  // The dead are obstacles: targets behind them are not ours to reach (another way may be).
  dead_cells_.assign(static_cast<std::size_t>(belief_.size()), 0);
  for (const Cell c : blocked)
    if (belief_.inBounds(c)) dead_cells_[static_cast<std::size_t>(c)] = 1;
  belief_changed_ = true;
}

void ExploreBehaviour::peerAlive(RobotId) {
  dead_cells_.clear();  // the next death brings the whole set again
  belief_changed_ = true;
}

void ExploreBehaviour::onCell(Cell c, int tick, Outbox& out) {
  at_ = c;
  if (belief_.inBounds(c) && c != last_cell_) {
    repeated_visits_ += visited_[static_cast<std::size_t>(c)] ? 1 : 0;
    visited_[static_cast<std::size_t>(c)] = 1;
    last_cell_ = c;
  }
  tick_ = tick;
  sense(c, out);
  if (target_ && c == *target_) belief_changed_ = true;  // there: the next one
  if (belief_changed_) retarget(tick);
}

void ExploreBehaviour::sense(Cell c, Outbox& out) {
  const explore::Observation o = sensor_(c);
  for (const auto* cells : {&o.free, &o.blocked})
    for (const Cell x : *cells)
      if (belief_.inBounds(x)) sensed_[static_cast<std::size_t>(x)] = 1;
  ObservationMsg m;
  m.robot = self_;
  m.from = c;
  for (const Cell f : o.free)
    if (!belief_.knownFree(f)) m.free.push_back(f);
  for (const Cell b : o.blocked)
    if (belief_.at(b) != explore::Belief::Blocked) m.blocked.push_back(b);
  if (m.free.empty() && m.blocked.empty() && belief_.viewpoint(c)) return;
  join(c, m.free, m.blocked);
  publish(std::move(m), out);
}

bool ExploreBehaviour::join(Cell from, const std::vector<Cell>& free,
                            const std::vector<Cell>& blocked) {
  bool changed = belief_.markViewpoint(from);
  bool cells = false;
  const auto learn = [&](Cell c, explore::Belief b) {
    const bool was_known = belief_.known(c);
    if (!belief_.observe(c, b)) return;
    cells = true;
    if (!was_known) known_since_[static_cast<std::size_t>(c)] = std::max(tick_, 0);
  };
  for (const Cell c : free)
    learn(c, explore::Belief::Free);
  for (const Cell c : blocked)
    learn(c, explore::Belief::Blocked);
  if (cells) {
    known_free_ = belief_.knownFreeGrid();
    known_distances_.reset(known_free_);
  }
  changed |= cells;
  if (changed) {
    belief_changed_ = true;
    unreachable_.clear();  // the map grew: ways may have opened
  }
  return changed;
}

std::vector<std::uint8_t> ExploreBehaviour::claims(int tick) const {
  std::vector<std::uint8_t> claimed(static_cast<std::size_t>(belief_.size()), 0);
  if (!distributed_) return claimed;
  for (const PeerView& p : peers_.all()) {
    if (!p.alive || !(p.priority < priority_)) continue;
    const TimedPath* plan = p.latestPlan();
    if (plan == nullptr) continue;
    std::vector<Cell> ahead;
    for (int t = std::max(tick, plan->first_tick); t <= plan->lastTick(); ++t)
      ahead.push_back(plan->at(t));
    explore::claimSightings(belief_, ahead, model_, claimed);
  }
  return claimed;
}

bool ExploreBehaviour::retarget(int tick) {
  belief_changed_ = false;
  const std::vector<std::uint8_t> claimed = claims(tick);
  std::vector<std::uint8_t> avoid(static_cast<std::size_t>(belief_.size()), 0);
  for (const Cell c : unreachable_)
    avoid[static_cast<std::size_t>(c)] = 1;
  if (target_ && !avoid[static_cast<std::size_t>(*target_)] && !belief_.viewpoint(*target_)) {
    int gain = 0;
    explore::forEachPredictedUnknown(belief_, *target_, model_, [&](Cell u) {
      gain += claimed[static_cast<std::size_t>(u)] ? 0 : 1;
    });
    if (gain > 0) return false;  // still worth going to
  }
  auto next = explore::closestInformativeCell(belief_, at_, model_, claimed, avoid, dead_cells_);
  // Everything left is claimed: help where the others go rather than stand idle.
  if (!next) next = explore::closestInformativeCell(belief_, at_, model_, {}, avoid, dead_cells_);
  const std::optional<Cell> before = target_;
  target_.reset();
  if (next) {
    target_ = next->cell;
    ++targets_chosen_;
  }
  done_ = !next && unreachable_.empty();
  return target_ != before;
}

nlohmann::json ExploreBehaviour::summary() const {
  return {{"cells_known", belief_.knownCount()},
          {"observations_sent", deltas_sent_},
          {"observation_bytes", delta_bytes_},
          {"targets_chosen", targets_chosen_},
          {"done_exploring", done_},
          {"repeated_visits", repeated_visits_},
          {"belief", explore::beliefRows(belief_)},
          {"known_since", known_since_},
          {"sensed", explore::markRows(sensed_, belief_.width())}};
}

}  // namespace mrp::agent
