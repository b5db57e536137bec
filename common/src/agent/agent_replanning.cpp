// The agent core's planning triggers and plan making (mrp/agent/agent_core.hpp): when a robot
// replans (a conflict with news of the robots above it, the dead in its way, a blocked move past
// its patience, a peer waiting for its cell, its behaviour's reasons), and how.
#include <algorithm>
#include <set>

#include "mrp/agent/agent_core.hpp"
#include "mrp/agent/reservation_builder.hpp"

namespace mrp::agent {

Deadline AgentCore::planDeadline(double seconds) const {
  if (options_.plan_time_limit_s <= 0.0) return Deadline::never();
  return Deadline::inSeconds(seconds * options_.plan_time_limit_s);
}

bool AgentCore::followCoordinator(int now, Time t) {
  switch (coordinator_.decide(now, t)) {
    case CoordinatorClient::Decision::PlanOurselves:
      return false;
    case CoordinatorClient::Decision::Wait:
      return true;
    case CoordinatorClient::Decision::Adopt:
      break;
  }
  // Its plan becomes our reservation, executed like any other (precedence, acknowledgements).
  plans_.setBasis(peers_.higherPriorityVersions());
  const OwnPlan& p =
      plans_.propose(OwnPlan{self_.id, priority_, 0, TimedPath{0, coordinator_.path()}});
  coordinator_.adopted(p.version);
  publishReservation(p);
  news_ = true;
  return true;
}

bool AgentCore::conflictsWithNewsOfOthers(const OwnPlan& ref, int from) {
  // Only what changed since the last look needs checking (a plan found conflict-free stays so
  // for later ticks); a new plan of ours is checked against everyone.
  const bool all = ref.version != checked_version_ || conflict_unresolved_;
  // Before its first tick a plan stands where it starts, and no new plan can start earlier:
  // a robot above planned into our cell then waits for us by precedence. Counted as a
  // conflict, it made the robot replan the same plan on every sample of the tick (548 plans in
  // one tick of berlin-1000 with 300 robots and 15 kills).
  from = std::max(from, ref.path.first_tick);
  const bool executing = plans_.executing() && &ref == &*plans_.executing();
  const bool held = jointHeld();
  const auto conflicts = [&](const PeerView& p) {
    if (p.alive && repairStale(p)) return false;  // replaced by the repair's joint plan
    // While we hold a repair's path, another joint plan is that repair's (conflict-free with
    // ours by the validator) or an entry planned around its paths, which waits off the map
    // until its start is free: neither is a reason to leave the repair (its first cell before
    // its first tick is where a robot off the map is not).
    if (held && p.alive && p.latest_joint) return false;
    if (p.alive && p.priority < priority_) {
      // A plan made through parked robots conflicts with them on purpose: they will yield.
      if (ref.through_parked && parkedForGood(p)) return false;
      const TimedPath* theirs = p.latestPlan();
      return theirs && firstConflict(ref.path, *theirs, from).has_value();
    }
    if (p.alive) return false;
    // A dead robot is an obstacle for ever: replan if it stands on what is left of our way.
    const std::size_t first_step = executing ? static_cast<std::size_t>(progress_.step) : 0;
    for (const Cell dead : p.deadCells()) {
      if (progress_.standsOn(dead)) continue;
      if (std::find(ref.path.cells.begin() + static_cast<long>(first_step), ref.path.cells.end(),
                    dead) != ref.path.cells.end())
        return true;
    }
    return false;
  };
  bool need = false;
  if (all) {
    for (const PeerView& p : peers_.all()) {
      if ((need = conflicts(p))) break;
    }
  } else {
    for (const RobotId id : peers_.changed()) {
      const PeerView* p = peers_.find(id);
      if (p && (need = conflicts(*p))) break;
    }
  }
  checked_version_ = ref.version;
  peers_.clearChanged();
  return need;
}

bool AgentCore::replanDue(int now) {
  bool need = !plans_.hasPlan() || behaviour_->replanDue(planView()) || replan_after_repair_;
  replan_after_repair_ = false;
  const OwnPlan* ref = plans_.newest();
  // A repair's joint path is kept until it is walked, unless a robot outside it (or one that
  // left it since) now crosses it.
  if (jointHeld()) return need || (ref && conflictsWithNewsOfOthers(*ref, std::max(now, 0)));
  // A plan that stops short of our goal was made while dead robots cut us off from it; a robot
  // we took for dead (only cut off from us, or starved) that reports again may reopen the way.
  // The plan may also have been made with a view of the dead that changed since: look again
  // every patience ticks whether the way is open.
  if (ref && ref->path.cells.back() != self_.goal && now >= 0) {
    if (revived_since_plan_ || now - last_cut_off_check_tick_ >= options_.patience_ticks) {
      last_cut_off_check_tick_ = now;
      const Grid without_dead = drivableWithoutDead();
      if (!cutOffFromGoal(without_dead, progress_.entered ? progress_.cell : self_.start))
        need = true;
    }
  }
  revived_since_plan_ = false;
  // The robot in the cell we wait to enter made a new plan: it steps aside for us (it yields
  // only once we wait for it). Our plan, late by our wait, may now be timed to meet it on its
  // way out, and precedence would then hold us both for good: plan again against its new one.
  if (progress_.occupied_by && now >= 0) {
    const PeerView* p = peers_.find(progress_.occupied_by->first);
    if (p != nullptr && p->alive && p->latestVersion() != progress_.occupied_by->second) {
      progress_.occupied_by->second = p->latestVersion();
      need = true;
    }
  }
  if (ref && conflictsWithNewsOfOthers(*ref, std::max(now, 0))) need = true;
  // Before the start, replan on any change above us, not only on a conflict: the fleet then
  // converges to exactly the in-process prioritized plan, whatever order messages came in. To
  // keep that from rippling (a robot would replan on every change of every robot above it),
  // wait until everyone above has settled. The coordinator's joint plan is kept unless it
  // conflicts (a robot above fell back).
  if (now < 0 && !need && !coordinator_.holdsItsPlan(plans_) && !basisIsCurrent() &&
      peers_.higherPrioritySettled()) {
    need = true;
  }
  return need;
}

void AgentCore::replanIfNeeded(int now, Time t) {
  if (repairStep(now, t)) return;  // held still for a joint repair
  // A late robot plans only once it knows the clock (its plan must start in the present) and
  // the fleet: the others did not wait for it, and a quorum heard says nothing of the rest.
  if (options_.join_late && (!clock_ || (!progress_.entered && !knowsTheFleet()))) return;
  if (startHeldByDead()) return;  // no plan and no repair gets us in
  if (followCoordinator(now, t)) return;
  behaviour_->poll(now, t, outbox_);
  if (!plans_.hasPlan() && !behaviour_->readyToPlan(t)) return;  // e.g. the market first
  const bool need = replanDue(now);
  // A repair's joint path is not left on a wait: its order of visits is the plan's.
  const bool joint = jointHeld();
  const bool escape = !joint && progress_.blocked_ticks >= options_.patience_ticks;
  const std::optional<RobotId> yield_to = joint ? std::nullopt : peerWaitingForOurCell(now);
  conflict_unresolved_ = false;
  // After a failure, try again in the next tick; before the start (the tick stays -1) once the
  // plans above us or the cells to visit changed: a robot that failed once never planned again
  // and held the start (an explorer that chose another target, too).
  const bool may_retry = now != last_plan_failure_tick_ || (now < 0 && !failureViewCurrent());
  if (yield_to && !plans_.pending() && may_retry) {
    yielding_to_ = *yield_to;
    plan(now, false);
    yielding_to_.reset();
    waiting_for_us_.clear();
  } else if ((need || escape) && may_retry) {
    // No way past the robots parked for good above us: plan through their cells anyway. We
    // then wait at such a cell and its robot steps aside (peerWaitingForOurCell).
    const bool planned = plan(now, escape) || (now >= 0 && plan(now, escape, true));
    if (!planned && need) conflict_unresolved_ = true;  // try again next tick
  } else if (need) {
    conflict_unresolved_ = true;
  }
}

bool AgentCore::knowsTheFleet() const {
  // Every robot launched no later than us (by the scenario's launch ticks), and every robot we
  // heard. One launched later enters only once every robot it hears, which includes us, has
  // confirmed its plan: we then hold its state, so we know it before it is on the map.
  const int own_launch =
      scenario_.robots[static_cast<std::size_t>(scenario_.indexOf(self_.id))].launch_tick;
  for (const RobotSpec& r : scenario_.robots) {
    const PeerView* p = peers_.find(r.id);
    if (p == nullptr || !p->alive) continue;  // a dead robot's cells are reserved
    if (!p->has_state) {
      if (r.launch_tick > own_launch) continue;
      return false;
    }
    if (p->executesUnknownPlan()) return false;
  }
  return true;
}

bool AgentCore::startHeldByDead() const {
  // Asked every step before we enter: look the cell up instead of building every dead cell.
  if (progress_.entered) return false;
  const auto& all = peers_.all();
  return std::any_of(all.begin(), all.end(),
                     [&](const PeerView& p) { return !p.alive && p.mayBeDeadAt(self_.start); });
}

bool AgentCore::failureViewCurrent() const {
  return failure_view_stamp_ == peers_.higherVersionsStamp() &&
         behaviour_->waypoints() == failure_waypoints_;
}

Grid AgentCore::drivableWithoutDead() const {
  // An explorer drives on the cells it knows free: on the scenario's outline (unknown cells
  // free) its goal never looks cut off, and it found no plan at all behind a dead robot.
  const Grid& map = behaviour_->knownMap() != nullptr ? *behaviour_->knownMap() : grid_;
  return map.withBlocked(peers_.deadCells(progress_.heldCell()));
}

bool AgentCore::cutOffFromGoal(const Grid& without_dead, Cell from) const {
  return without_dead.passable(from) && !DistanceTable(without_dead, self_.goal).reachable(from);
}

SingleAgentResult AgentCore::planTowardsCutOffGoal(const ReservationTable& table, Cell anchor,
                                                   int anchor_tick,
                                                   const std::vector<Cell>& waypoints) {
  // When dead robots cut us off from our goal for ever, staying where we are may block the
  // way of others: go as close to the goal as we still can, where we are out of the way. A
  // market robot first does its tasks (the market left out those the dead cut off): one that
  // kept its old plan waited for ever in front of a dead cell, and in the way of the robots
  // with tasks behind it.
  const Grid without_dead = drivableWithoutDead();
  if (!cutOffFromGoal(without_dead, anchor)) return {};  // only busy: keep trying as usual
  const DistanceTable from_here(without_dead, anchor);
  // Not where a live robot ends: parked there, we would keep it from its goal for good.
  std::vector<std::uint8_t> taken(static_cast<std::size_t>(without_dead.size()), 0);
  for (const RobotSpec& r : scenario_.robots) {
    const PeerView* p = peers_.find(r.id);
    if (r.id != self_.id && p != nullptr && p->alive && without_dead.inBounds(r.goal))
      taken[static_cast<std::size_t>(without_dead.cellOf(r.goal))] = 1;
  }
  std::vector<Cell> candidates;
  for (Cell c = 0; c < without_dead.size(); ++c) {
    if (from_here.reachable(c) && distances_.reachable(c) && !taken[static_cast<std::size_t>(c)])
      candidates.push_back(c);
  }
  std::sort(candidates.begin(), candidates.end(), [&](Cell a, Cell b) {
    return std::pair(distances_.at(a), from_here.at(a)) <
           std::pair(distances_.at(b), from_here.at(b));
  });
  for (std::size_t k = 0; k < std::min<std::size_t>(candidates.size(), 5); ++k) {
    SingleAgentResult r = behaviour_->planRoute(table, anchor, anchor_tick, waypoints,
                                                candidates[k], planDeadline(0.2));
    if (r.solved()) return r;
  }
  return {};
}

std::optional<RobotId> AgentCore::peerWaitingForOurCell(int now) {
  // A robot parked on its goal (or done with its plan) never leaves it by itself; one that
  // waits to enter that cell would wait for ever. We step aside after half the waiter's
  // patience: at full patience the waiter, which hears of its own wait a tick before we do,
  // always gave up first and replanned through our cell again, and the two of them (and every
  // robot below the waiter) stood still for good.
  const auto& executing = plans_.executing();
  if (now < 0 || !executing || plans_.pending() ||
      progress_.step + 1 < static_cast<int>(executing->path.cells.size()))
    return std::nullopt;
  // Only the robots whose next step enters our cell can wait for it; the others' counts are 0
  // (absent). Visiting the counted ones too, in id order, keeps the counts as a visit of every
  // peer would.
  const std::vector<RobotId> entering = peers_.enteringNext(progress_.cell);
  std::set<RobotId> visit(entering.begin(), entering.end());
  for (const auto& [id, ticks] : waiting_for_us_)
    visit.insert(id);
  for (const RobotId id : visit) {
    const PeerView& p = *peers_.find(id);
    const TimedPath* plan = p.executingPlan();
    const bool waits_for_us =
        p.alive && p.status == PeerStatus::Waiting && plan &&
        p.step_index + 1 < static_cast<int>(plan->cells.size()) &&
        plan->cells[static_cast<std::size_t>(p.step_index + 1)] == progress_.cell;
    if (!waits_for_us) {
      waiting_for_us_.erase(id);
      continue;
    }
    int& ticks = waiting_for_us_[id];
    if (now != last_yield_check_tick_ && ++ticks >= std::max(1, options_.patience_ticks / 2)) {
      last_yield_check_tick_ = now;
      return id;
    }
  }
  last_yield_check_tick_ = now;
  return std::nullopt;
}

bool AgentCore::plan(int now, bool escape, bool through_parked) {
  const Stopwatch watch;
  plans_.setBasis(peers_.higherPriorityVersions());
  const bool fresh = !plans_.executing() || !progress_.entered;
  const Cell anchor = fresh ? self_.start : progress_.cell;
  // The new plan starts where we stand, now: its first move is the next tick's if every live
  // peer has acknowledged it by then, later if not (the old plan waits; waiting is safe).
  const int anchor_tick = std::max(now, 0);
  ReservationRequest request;
  request.self = priority_;
  request.now = now;
  request.anchor_tick = anchor_tick;
  request.patience_ticks = options_.patience_ticks;
  request.held_cell = progress_.heldCell();
  request.escape = escape;
  request.through_parked = through_parked;
  request.yielding_to = yielding_to_;
  request.avoid_lower_priority_starts = scenario_.planner.avoid_lower_priority_starts;
  request.team_robots = teamsBeside();
  request.goal = self_.goal;
  const ReservationTable& table = buildReservations(grid_, peers_, request);
  std::vector<Cell> waypoints = behaviour_->waypoints();
  SingleAgentResult result =
      behaviour_->planRoute(table, anchor, anchor_tick, waypoints, self_.goal, planDeadline(1.0));
  if (!result.solved() && now >= 0)
    result = planTowardsCutOffGoal(table, anchor, anchor_tick, waypoints);
  stats_.planning_time_s += watch.seconds();
  progress_.blocked_ticks = 0;
  if (!result.solved()) {
    outbox_.event("no plan at tick " + std::to_string(now) + (escape ? " (escape)" : ""), true);
    ++stats_.plan_failures;
    last_plan_failure_tick_ = now;
    failure_view_stamp_ = peers_.higherVersionsStamp();
    failure_waypoints_ = waypoints;
    last_plan_failed_ = true;
    return false;
  }
  last_plan_failed_ = false;
  planned_waypoints_ = std::move(waypoints);
  repair_stale_.clear();  // planned against what we hold now
  OwnPlan p{self_.id, priority_, 0, TimedPath{anchor_tick, result.path}};
  p.through_parked = through_parked;
  const OwnPlan& proposed = plans_.propose(std::move(p));
  if (proposed.version > 1) ++stats_.replans;
  publishReservation(proposed);
  news_ = true;
  return true;
}

}  // namespace mrp::agent
