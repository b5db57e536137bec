// The agent core's deadlock handling (mrp/agent/agent_core.hpp, docs/design.md section 10): what
// it waits for, seeing a deadlock it is in, leading a joint repair, and adopting a repair's path.
#include <algorithm>
#include <cstdlib>
#include <limits>

#include "mrp/agent/agent_core.hpp"
#include "mrp/agent/wait_for.hpp"

namespace mrp::agent {

namespace {

constexpr int kRepairLeadTicks = 3;  // a repair's paths start this many ticks ahead
constexpr std::int64_t kMaxRepairBudget = 16 * 20000;

}  // namespace

JointRepair::Timeouts AgentCore::repairTimeouts() const {
  const Duration lease = options_.liveliness_lease;
  const Duration gather = 2 * lease + 10 * std::chrono::milliseconds(scenario_.step_ms);
  return {gather, 2 * gather};
}

WaitBounds AgentCore::waitBounds() const {
  // A cycle is repaired (the whole fleet stops) only once its robots' escapes, after patience
  // ticks, had time to end it (docs/design.md section 10).
  return {2 * options_.patience_ticks, 3 * options_.patience_ticks};
}

Cell AgentCore::legTarget() const {
  const std::vector<Cell> waypoints = behaviour_->waypoints();
  return waypoints.empty() ? self_.goal : waypoints.front();
}

bool AgentCore::jointHeld() const {
  if (joint_version_ == 0 || plans_.latestVersion() != joint_version_) return false;
  const auto& executing = plans_.executing();
  if (!executing || executing->version != joint_version_) return true;  // not switched yet
  return progress_.step + 1 < static_cast<int>(executing->path.cells.size());
}

bool AgentCore::repairStale(const PeerView& p) const {
  const auto it = repair_stale_.find(p.id);
  return it != repair_stale_.end() && p.latestVersion() <= it->second;
}

void AgentCore::onRepair(const RepairMsg& m, const Sender& from, Time now) {
  ++stats_.messages_received;
  if (carriesOurId(m.id.resolver, from)) return;
  if (auto why = checkRepair(m, limits_, tickAt(now))) return reject(*why);
  JointRepair::Order order = repair_.receive(m, now);
  if (!order.changed) return;
  if (order.plan) repair_order_ = std::move(order);
  news_ = true;
}

void AgentCore::noteWait(int tick, const std::optional<MoveBlock>& block, bool moved) {
  const auto& executing = plans_.executing();
  const auto nextCell = [&]() -> Cell {
    if (!executing) return kNoCell;
    const auto k = static_cast<std::size_t>(progress_.entered ? progress_.step + 1 : 0);
    return k < executing->path.cells.size() ? executing->path.cells[k] : kNoCell;
  };
  if (repair_.frozen()) {
    waiting_ = {repair_.frozenFor().resolver, kNoCell, WaitReason::Frozen, 0};
    return;
  }
  WaitInfo w;
  if (block) {
    w = {block->peer, nextCell(), block->kind, 0};
  } else if (plans_.pending()) {
    w.reason = WaitReason::Acknowledging;
    w.robot = plans_.firstUnacknowledging(peers_, self_.id);
  } else if (!plans_.hasPlan() && tick >= 0) {
    w.reason = WaitReason::NoPlan;
  }
  // Stuck: no step closer to the target than ever before. A robot that steps aside and back
  // (escapes, yields) moves but is stuck; one that waits in place as planned is not.
  const Cell target = legTarget();
  if (target != stuck_target_) {
    stuck_target_ = target;
    best_distance_ = std::numeric_limits<int>::max();
  }
  const int distance = progress_.entered ? distanceTo(target, progress_.cell) : best_distance_;
  const bool closer = distance < best_distance_;
  best_distance_ = std::min(best_distance_, distance);
  if (closer || arrived()) {
    stuck_ticks_ = 0;
  } else if (w.reason != WaitReason::None || moved) {
    ++stuck_ticks_;
  }
  w.ticks = stuck_ticks_;
  waiting_ = w;
}

int AgentCore::distanceTo(Cell target, Cell from) const {
  if (target == self_.goal) return distances_.reachable(from) ? distances_.at(from) : grid_.size();
  const Point a = grid_.pointOf(target);
  const Point b = grid_.pointOf(from);
  return std::abs(a.x - b.x) + std::abs(a.y - b.y);
}

bool AgentCore::preStartStuck(Time t) const {
  // Prioritized planning failed against final plans above us: nothing above will change, and
  // trying again gives the same answer (the planner is deterministic). The repair plans
  // everyone we hear: wait until that is the whole fleet, or until a robot not heard by now
  // cannot be but one launched late (after the start).
  if (!last_plan_failed_ || !peers_.higherPrioritySettled() || !failureViewCurrent()) return false;
  const bool all_heard = std::all_of(peers_.all().begin(), peers_.all().end(),
                                     [](const PeerView& p) { return p.has_state; });
  return all_heard || t - created_at_ >= 2 * detector_.silenceLease(false);
}

bool AgentCore::repairStep(int now, Time t) {
  const RepairId held = repair_.frozenFor();
  if (repair_.expire(peers_, t)) {
    outbox_.event("let go of the joint repair led by robot " + std::to_string(held.resolver) +
                  ": no plan came");
    news_ = true;
  }
  if (repair_order_) {
    adoptRepair(*repair_order_, now);
    repair_order_.reset();
  }
  if (repair_.leading()) {
    leadRepair(now, t);
  } else if (!repair_.frozen() && t >= repair_backoff_until_) {
    startRepairIfDeadlocked(now, t);
  }
  return repair_.frozen();
}

void AgentCore::startRepairIfDeadlocked(int now, Time t) {
  if (startHeldByDead()) return;  // the dead are obstacles to a repair too
  WaitInfo own = waiting_;
  if (now < 0) {
    if (!preStartStuck(t)) return;
    own = {0, kNoCell, WaitReason::NoPlan, waitBounds().wait_ticks};
  }
  const std::optional<Deadlock> d = detectDeadlock(self_.id, own, peers_, waitBounds());
  if (!d || !leadsRepair(self_.id, *d)) return;
  std::vector<RobotId> members{self_.id};
  for (const PeerView& p : peers_.all())
    if (p.alive && (p.has_state || !p.plans.empty())) members.push_back(p.id);
  std::sort(members.begin(), members.end());
  std::string chain;
  for (const RobotId id : d->chain)
    chain += " " + std::to_string(id);
  outbox_.event(std::string(d->cycle ? "wait-for cycle:" : "stuck behind:") + chain +
                "; leading a joint repair of " + std::to_string(members.size()) + " robots");
  outbox_.publish(repair_.start(std::move(members), t));
  ++stats_.messages_sent;
  ++stats_.repairs_led;
  news_ = true;
}

void AgentCore::enterAfterRepair(const JointRepair::Order& order, int now) {
  // Not on the map yet: our old plan's visits, timed before the repair, would hold every
  // member behind them (precedence) while we wait for our start cell. We plan our entry
  // around every member's repaired path instead, whatever their priority: the repair's paths
  // keep our start free at their ends.
  ReservationTable table(grid_);
  for (const Cell dead : peers_.deadCells(kNoCell))
    table.reserveForever(dead, 0);
  for (const RepairPath& p : order.all) {
    table.reserveVertexRange(p.cells.front(), std::max(now, 0), order.first_tick);
    table.reservePath(p.cells, order.first_tick);
  }
  // We enter once our start is free: the first tick from which a plan exists.
  std::size_t longest = 1;
  for (const RepairPath& p : order.all)
    longest = std::max(longest, p.cells.size());
  const int earliest = std::max(now + kRepairLeadTicks, order.first_tick);
  int anchor = earliest;
  SingleAgentResult r;
  for (; anchor <= order.first_tick + static_cast<int>(longest) + 1 && !r.solved(); ++anchor) {
    r = behaviour_->planRoute(table, self_.start, anchor, behaviour_->waypoints(), self_.goal,
                              planDeadline(1.0));
  }
  --anchor;
  if (!r.solved()) {
    replan_after_repair_ = true;  // by the usual rules, next time
    return;
  }
  const std::uint32_t version = proposeJoint(TimedPath{anchor, r.path});
  outbox_.event("planned our entry around joint repair paths: plan " + std::to_string(version));
}

std::uint32_t AgentCore::proposeJoint(TimedPath path) {
  // The other members' plans we hold are the ones the repair replaces: no reason to replan
  // until their repaired ones arrive.
  repair_stale_.clear();
  for (const PeerView& p : peers_.all())
    if (p.alive) repair_stale_[p.id] = p.latestVersion();
  plans_.setBasis(peers_.higherPriorityVersions());
  // Made for the behaviour's current cells (it goes to the first; the rest is planned once the
  // path is walked, by the check of a plan that ends short of the goal).
  planned_waypoints_ = behaviour_->waypoints();
  const OwnPlan& p = plans_.propose(OwnPlan{self_.id, priority_, 0, std::move(path)});
  joint_version_ = p.version;
  progress_.blocked_ticks = 0;
  ++stats_.repairs_adopted;
  publishReservation(p);
  news_ = true;
  return p.version;
}

std::vector<RepairAgent> AgentCore::repairAgents() const {
  std::vector<RepairAgent> agents;
  for (const RobotId id : repair_.liveMembers(peers_)) {
    if (id == self_.id) {
      agents.push_back(progress_.entered ? RepairAgent{id, progress_.cell, legTarget()}
                                         : RepairAgent{id, kNoCell, self_.start, legTarget()});
      continue;
    }
    const PeerView& p = *peers_.find(id);
    if (p.cell != kNoCell) {
      agents.push_back({id, p.cell, p.target});
    } else if (const TimedPath* plan = p.latestPlan()) {
      // Enters there, bound for its leg's end (its plan's end before it reports one).
      const Cell then = p.has_state && p.target != kNoCell ? p.target : plan->cells.back();
      agents.push_back({id, kNoCell, plan->cells.front(), then});
    }
  }
  return agents;
}

void AgentCore::leadRepair(int now, Time t) {
  switch (repair_.gather(peers_, t)) {
    case JointRepair::Gather::Waiting:
      return;
    case JointRepair::Gather::Abort:
      outbox_.event("joint repair given up: not every robot held still for it");
      endRepairWithoutPlan(t);
      return;
    case JointRepair::Gather::Ready:
      break;
  }
  const std::vector<RepairAgent> agents = repairAgents();
  // The dead are obstacles, except where a live robot stands.
  std::vector<Cell> dead = peers_.deadCells(progress_.heldCell());
  std::erase_if(dead, [&](Cell c) {
    return std::any_of(agents.begin(), agents.end(), [&](const auto& a) { return a.from == c; });
  });
  std::string listed;
  for (const RepairAgent& a : agents)
    listed +=
        " " + std::to_string(a.id) + ":" + std::to_string(a.from) + "->" + std::to_string(a.target);
  outbox_.event("joint repair of robot:from->target" + listed, true);
  const Stopwatch watch;
  // An explorer's repair keeps to the cells it knows free.
  const Grid& map = behaviour_->knownMap() != nullptr ? *behaviour_->knownMap() : grid_;
  auto paths = solveRepair(map.withBlocked(dead), agents, repair_budget_, planDeadline(5.0));
  stats_.planning_time_s += watch.seconds();
  if (!paths) {
    outbox_.event("joint repair found no plan (budget " + std::to_string(repair_budget_) +
                  " LaCAM iterations)");
    repair_budget_ = std::min(2 * repair_budget_, kMaxRepairBudget);
    endRepairWithoutPlan(t);
    return;
  }
  JointRepair::Order own;
  own.plan = true;
  own.first_tick = now < 0 ? 0 : now + kRepairLeadTicks;
  for (const RepairPath& p : *paths)
    if (p.robot == self_.id) own.path = p;
  own.all = *paths;
  outbox_.publish(repair_.plan(own.first_tick, std::move(*paths)));
  ++stats_.messages_sent;
  adoptRepair(own, now);
  news_ = true;
}

void AgentCore::endRepairWithoutPlan(Time t) {
  outbox_.publish(repair_.release());
  ++stats_.messages_sent;
  repair_backoff_until_ = t + repairTimeouts().gather;
  news_ = true;
}

void AgentCore::adoptRepair(const JointRepair::Order& order, int now) {
  // The waits that led to this repair are over; new ones count from now.
  stuck_ticks_ = 0;
  waiting_ = {};
  best_distance_ = std::numeric_limits<int>::max();
  if (!order.path) {
    if (!progress_.entered) enterAfterRepair(order, now);
    return;
  }
  const std::vector<Cell>& cells = order.path->cells;
  if (cells.empty() || cells.front() != progress_.heldCell()) {
    outbox_.event("joint repair path does not start where we stand: not adopted");
    return;
  }
  const std::uint32_t version = proposeJoint(TimedPath{order.first_tick, cells});
  outbox_.event("adopted joint repair plan " + std::to_string(version) + " at tick " +
                std::to_string(now));
}

}  // namespace mrp::agent
