#include "mrp/agent/market_behaviour.hpp"

#include <algorithm>
#include <sstream>

#include "mrp/agent/route_legs.hpp"
#include "mrp/single_agent_planner.hpp"

namespace mrp::agent {

namespace {

/// How long a death seen before the start must last before the market acts on it (plus 100 ms
/// per robot: larger fleets starve their processes longer while they discover each other).
constexpr std::int64_t kDeathGraceBeforeStartMs = 10000;

std::int64_t millis(Time t) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count();
}

MarketOptions optionsFor(const Scenario& scenario) {
  MarketOptions options;
  // Long enough for discovery and, under loss, for a repair or two of every bid.
  options.bid_timeout_ms = std::max<std::int64_t>(1000, 5 * scenario.step_ms);
  // DDS delivers reliably (and TRANSIENT_LOCAL to late joiners): a resend is for a peer that
  // restarted, not for lost samples, and every resent offer draws every bid again.
  options.resend_ms = 5 * options.bid_timeout_ms;
  options.silent_losing_bids = true;
  options.orphan_grace_ms = options.bid_timeout_ms;
  return options;
}

}  // namespace

MarketBehaviour::MarketBehaviour(const Scenario& scenario, RobotId self, Cell start, Time now)
    : scenario_(scenario),
      grid_(scenario.grid),
      market_grid_(scenario.grid),
      start_(start),
      cell_(start) {
  distances_ = std::make_unique<DistanceCache>(grid_);
  market_distances_ = std::make_unique<DistanceCache>(market_grid_);
  model_ = std::make_unique<TaskCostModel>(*market_distances_);
  // The planning robots: team robots do no tasks.
  node_ = std::make_unique<MarketNode>(self, scenario.planningRobotIds(), scenarioTasks(scenario),
                                       *model_, start, optionsFor(scenario));
  started_ms_ = millis(now);
}

MarketBehaviour::~MarketBehaviour() = default;

void MarketBehaviour::publish(std::vector<MarketMessage> out, Outbox& box) const {
  for (MarketMessage& m : out)
    box.publish(std::move(m));
}

bool MarketBehaviour::receive(const Message& msg, const Sender& from, Time now, Outbox& out) {
  const auto* market = std::get_if<MarketMessage>(&msg);
  if (market == nullptr || from.ours) return false;
  MarketMessage m = *market;
  // Our id from a foreign writer: count it as MarketNode counts its rejections.
  if (m.sender == node_->self()) m.sender = static_cast<RobotId>(-1);
  publish(node_->handle(m, millis(now)), out);
  noteRecordChanges(out);
  if (routeVersion() == notified_version_) return false;
  notified_version_ = routeVersion();
  return true;
}

void MarketBehaviour::noteRecordChanges(Outbox& out) {
  // Every ownership change we saw, for post-mortems. Called after every message and poll:
  // look only when some record changed.
  if (node_->recordVersion() == noted_record_version_) return;
  noted_record_version_ = node_->recordVersion();
  const std::vector<Task>& tasks = node_->tasks();
  noted_records_.resize(tasks.size());
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const OwnershipRecord& r = *node_->record(tasks[k].id);
    if (r == noted_records_[k]) continue;
    noted_records_[k] = r;
    std::ostringstream line;
    line << "record " << tick_ << ' ' << tasks[k].id << ' ' << r.epoch << ' '
         << static_cast<int>(r.kind) << ' ' << r.owner;
    out.note(LogNote::Log::Tasks, line.str());
  }
}

void MarketBehaviour::poll(int tick, Time now, Outbox& out) {
  const std::int64_t now_ms = millis(now);
  tick_ = tick;
  const std::int64_t grace_ms =
      kDeathGraceBeforeStartMs + 100 * static_cast<std::int64_t>(scenario_.robots.size());
  for (auto it = deaths_before_start_.begin(); it != deaths_before_start_.end();) {
    if (tick >= 0 || now_ms - it->second.first >= grace_ms) {
      applyDeath(it->first, it->second.second, out);
      it = deaths_before_start_.erase(it);
    } else {
      ++it;
    }
  }
  publish(node_->poll(now_ms, tick), out);
  noteRecordChanges(out);
  if (node_->quiet()) {
    if (quiet_since_ms_ < 0) quiet_since_ms_ = now_ms;
    if (first_quiet_ms_ < 0) first_quiet_ms_ = now_ms - started_ms_;
  } else {
    quiet_since_ms_ = -1;
  }
  // The core looks at waypoints() itself after a poll.
  notified_version_ = routeVersion();
  if (node_->routeVersion() != noted_route_version_) {
    // What we own, for tests and post-mortems.
    noted_route_version_ = node_->routeVersion();
    std::ostringstream line;
    line << "route " << tick;
    for (const Task& t : node_->route())
      line << ' ' << t.id;
    out.note(LogNote::Log::Tasks, line.str());
  }
}

void MarketBehaviour::peerDead(RobotId id, const std::vector<Cell>& blocked, Time now,
                               Outbox& out) {
  if (tick_ < 0) {
    // Before the start nobody moves, so a dead robot's tasks can wait, while reclaiming those
    // of a robot that was only starved (50 processes on 2 cores: hundreds of such false deaths
    // in discovery) piles them on one survivor and makes everyone replan: poll() hands the
    // death on once it has lasted a while, or at the start.
    deaths_before_start_[id] = {millis(now), blocked};
    return;
  }
  applyDeath(id, blocked, out);
}

void MarketBehaviour::applyDeath(RobotId id, const std::vector<Cell>& blocked, Outbox& out) {
  // Not our own cell, nor our start (the origin of the route costs, long left behind).
  std::vector<Cell> closed = blocked;
  std::erase(closed, cell_);
  std::erase(closed, start_);
  market_grid_ = grid_.withBlocked(closed);
  market_distances_->reset(market_grid_);
  node_->costsChanged();
  publish(node_->peerDead(id), out);
  noteRecordChanges(out);
}

void MarketBehaviour::peerAlive(RobotId id) {
  deaths_before_start_.erase(id);
  node_->peerAlive(id);
}

void MarketBehaviour::onCell(Cell c, int tick, Outbox& out) {
  cell_ = c;
  const std::vector<Task> route = node_->route();
  for (const Task& t : route) {
    int& reached = progress_[t.id];
    const bool at_pickup = t.hasPickup() && reached == 0;
    if (c != (at_pickup ? t.pickup : t.delivery)) continue;
    if (!node_->mayComplete(t.id)) {
      // Being awarded away: the robot comes back for it if the award is declined.
      out.note(LogNote::Log::Tasks,
               "passed " + std::to_string(t.id) + ' ' + std::to_string(tick) + " (award open)");
      continue;
    }
    if (at_pickup) {
      reached = 1;
      node_->lock(t.id);  // under way: no longer for sale
      ++version_;
      out.task({TaskEvent::Kind::Pickup, t.id, tick});
    } else {
      publish(node_->markDone(t.id), out);
      noteRecordChanges(out);
      ++done_count_;
      out.task({TaskEvent::Kind::Done, t.id, tick});
    }
  }
}

std::vector<Cell> MarketBehaviour::waypoints() const {
  std::vector<Cell> cells;
  Cell from = cell_;
  for (const Task& t : node_->route()) {
    const auto it = progress_.find(t.id);
    const bool pickup_due = t.hasPickup() && (it == progress_.end() || it->second == 0);
    // A task dead robots made impossible stays ours (nobody else can do it) but is skipped.
    const TaskCost to_pickup = pickup_due ? model_->legCost(from, t.pickup) : 0;
    const TaskCost to_delivery = model_->legCost(pickup_due ? t.pickup : from, t.delivery);
    if (to_pickup >= kInfeasibleTaskCost || to_delivery >= kInfeasibleTaskCost) continue;
    if (pickup_due) cells.push_back(t.pickup);
    cells.push_back(t.delivery);
    from = t.delivery;
  }
  return cells;
}

bool MarketBehaviour::replanDue(const PlanView& plans) const {
  // Replan when the cells to visit are no longer what is left of the planned ones.
  const std::vector<Cell> now = waypoints();
  const std::vector<Cell>& planned = *plans.planned_waypoints;
  if (now.size() > planned.size()) return true;
  if (!std::equal(now.begin(), now.end(), planned.end() - static_cast<long>(now.size())))
    return true;
  // And the plan must still pass them: a robot that crossed a task cell while it was auctioning
  // that task (it may not complete it then) keeps the task if the award is declined, and has to
  // go back for it. A joint repair's plan goes to the first of them only.
  const std::span<const Cell> due = std::span(now).first(
      plans.first_leg_only ? std::min<std::size_t>(now.size(), 1) : now.size());
  if (plans.pending) return !visitsInOrder(plans.pending->path.cells, 0, due);
  if (plans.executing)
    return !visitsInOrder(plans.executing->path.cells,
                          static_cast<std::size_t>(plans.executed_step), due);
  return false;
}

bool MarketBehaviour::readyToPlan(Time now) const {
  const std::int64_t now_ms = millis(now);
  // The cap is a safety net only: planning while the market still trades makes every trade
  // ripple through the plans of all robots below, and the acknowledgements that follow starve
  // a small machine until live robots look dead (25 robots on 2 cores: hundreds of false
  // deaths a minute). So it grows with the fleet.
  const std::int64_t cap_ms = 20000 + 2000 * static_cast<std::int64_t>(scenario_.robots.size());
  return (quiet_since_ms_ >= 0 && now_ms - quiet_since_ms_ >= 1000) ||
         now_ms - started_ms_ >= cap_ms;
}

nlohmann::json MarketBehaviour::summary() const {
  const MarketStats& s = node_->stats();
  std::vector<TaskId> route;
  for (const Task& t : node_->route())
    route.push_back(t.id);
  return {{"passes", s.passes},
          {"auctions", s.auctions},
          {"sold", s.sold},
          {"bought", s.bought},
          {"declined", s.declined},
          {"reclaimed", s.reclaimed},
          {"sent", s.sent},
          {"sent_total", s.sent_total},
          {"bids_withheld", s.bids_withheld},
          {"received", s.received},
          {"rejected", s.rejected},
          {"rejected_total", s.rejected_total},
          {"first_quiet_ms", first_quiet_ms_},
          {"route_cost", node_->cost()},
          {"route_left", route},
          {"tasks_done", done_count_}};
}

SingleAgentResult MarketBehaviour::planRoute(const ReservationTable& table, Cell anchor,
                                             int anchor_tick, const std::vector<Cell>& waypoints,
                                             Cell target, const Deadline& deadline) {
  std::vector<Cell> legs = waypoints;
  legs.push_back(target);
  return planLegs(table, anchor, anchor_tick, legs, *distances_, deadline);
}

}  // namespace mrp::agent
