#include "market_agent.hpp"

#include <chrono>

#include "mrp/input_error.hpp"
#include "mrp/single_agent_planner.hpp"

namespace mrp::agent {

namespace {

/// How long a death seen before the start must last before the market acts on it (plus 100 ms
/// per robot: larger fleets starve their processes longer while they discover each other).
constexpr std::int64_t kDeathGraceBeforeStartMs = 10000;

MarketMessage fromWire(const mrp::msg::MarketMessage& w) {
  MarketMessage m;
  // Out-of-range kinds survive the cast and are rejected by MarketNode::check.
  m.kind = static_cast<MarketMsgKind>(w.kind());
  m.task = w.task_id();
  m.sender = w.sender();
  m.record = {w.epoch(), static_cast<RecordKind>(w.record_kind()), w.owner()};
  m.to = w.to();
  m.auction = w.auction();
  m.amount = w.amount();
  return m;
}

mrp::msg::MarketMessage toWire(const MarketMessage& m) {
  mrp::msg::MarketMessage w;
  w.kind(static_cast<std::uint32_t>(m.kind));
  w.task_id(m.task);
  w.sender(m.sender);
  w.epoch(m.record.epoch);
  w.record_kind(static_cast<std::uint32_t>(m.record.kind));
  w.owner(m.record.owner);
  w.to(m.to);
  w.auction(m.auction);
  w.amount(m.amount);
  return w;
}

}  // namespace

MarketAgent::MarketAgent(const Scenario& scenario, RobotId self, Cell start,
                         dds::Participant& participant, const std::filesystem::path& log_dir,
                         std::function<void()> on_change)
    : scenario_(scenario),
      grid_(scenario.grid),
      market_grid_(scenario.grid),
      start_(start),
      cell_(start),
      on_change_(std::move(on_change)) {
  distances_ = std::make_unique<DistanceCache>(grid_);
  market_distances_ = std::make_unique<DistanceCache>(market_grid_);
  model_ = std::make_unique<TaskCostModel>(*market_distances_);
  std::vector<RobotId> fleet;
  for (const RobotSpec& r : scenario.robots)
    fleet.push_back(r.id);
  MarketOptions options;
  // Long enough for discovery and, under loss, for a repair or two of every bid.
  options.bid_timeout_ms = std::max<std::int64_t>(1000, 5 * scenario.step_ms);
  // DDS delivers reliably (and TRANSIENT_LOCAL to late joiners): a resend is for a peer that
  // restarted, not for lost samples, and every resent offer draws every bid again.
  options.resend_ms = 5 * options.bid_timeout_ms;
  options.silent_losing_bids = true;
  options.orphan_grace_ms = options.bid_timeout_ms;
  node_ =
      std::make_unique<MarketNode>(self, fleet, scenarioTasks(scenario), *model_, start, options);
  started_ms_ = nowMs();
  log_.open(log_dir / ("robot-" + std::to_string(self) + ".tasks.log"));
  if (!log_) throw InputError(log_dir.string() + ": cannot write the task log");
  log_ << "# robot " << self << " tasks: pickup|done TASK TICK\n" << std::flush;
  writer_ = participant.createWriter(dds::kMarketTopic);
  own_writers_.insert(writer_->get_instance_handle());
  sub_ = std::make_unique<dds::Subscription<mrp::msg::MarketMessage>>(
      participant, dds::kMarketTopic, [this](const auto& m, const auto& w) { onSample(m, w); },
      dds::Subscription<mrp::msg::MarketMessage>::LostCallback{}, self);
}

MarketAgent::~MarketAgent() = default;

std::int64_t MarketAgent::nowMs() const {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void MarketAgent::publish(const std::vector<MarketMessage>& out) {
  for (const MarketMessage& m : out) {
    mrp::msg::MarketMessage w = toWire(m);
    writer_->write(&w);
  }
}

void MarketAgent::notifyIfChanged(std::unique_lock<std::mutex>& lock) {
  const std::uint64_t v = node_->routeVersion() + version_;
  if (v == notified_version_) return;
  notified_version_ = v;
  lock.unlock();  // the agent takes its own lock: never hold ours then
  if (on_change_) on_change_();
}

void MarketAgent::onSample(const mrp::msg::MarketMessage& w, const dds::Handle& writer) {
  std::unique_lock lock(mutex_);
  if (own_writers_.count(writer)) return;
  MarketMessage m = fromWire(w);
  if (m.sender == node_->self()) {
    // Our id from a foreign writer: count it as MarketNode counts its rejections.
    m.sender = static_cast<RobotId>(-1);
  }
  publish(node_->handle(m, nowMs()));
  logRecordChanges();
  notifyIfChanged(lock);
}

void MarketAgent::logRecordChanges() {
  // Every ownership change we saw, for post-mortems (comment lines: the runner skips them).
  // Called after every sample and poll: look only when some record changed.
  if (node_->recordVersion() == logged_record_version_) return;
  logged_record_version_ = node_->recordVersion();
  const std::vector<Task>& tasks = node_->tasks();
  logged_records_.resize(tasks.size());
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const OwnershipRecord& r = *node_->record(tasks[k].id);
    if (r == logged_records_[k]) continue;
    logged_records_[k] = r;
    log_ << "# record " << tick_ << ' ' << tasks[k].id << ' ' << r.epoch << ' '
         << static_cast<int>(r.kind) << ' ' << r.owner << '\n';
  }
  log_ << std::flush;
}

void MarketAgent::poll(int tick) {
  std::unique_lock lock(mutex_);
  const std::int64_t now = nowMs();
  tick_ = tick;
  const std::int64_t grace_ms =
      kDeathGraceBeforeStartMs + 100 * static_cast<std::int64_t>(scenario_.robots.size());
  for (auto it = deaths_before_start_.begin(); it != deaths_before_start_.end();) {
    if (tick >= 0 || now - it->second.first >= grace_ms) {
      applyDeath(it->first, it->second.second);
      it = deaths_before_start_.erase(it);
    } else {
      ++it;
    }
  }
  publish(node_->poll(now, tick));
  logRecordChanges();
  if (node_->quiet()) {
    if (quiet_since_ms_ < 0) quiet_since_ms_ = now;
    if (first_quiet_ms_ < 0) first_quiet_ms_ = now - started_ms_;
  } else {
    quiet_since_ms_ = -1;
  }
  // No callback here: the agent calls us with its lock held and looks at version() itself.
  notified_version_ = node_->routeVersion() + version_;
  if (node_->routeVersion() != logged_route_version_) {
    // What we own, for tests and post-mortems (a comment line: the runner skips it).
    logged_route_version_ = node_->routeVersion();
    log_ << "# route " << tick;
    for (const Task& t : node_->route())
      log_ << ' ' << t.id;
    log_ << '\n' << std::flush;
  }
}

void MarketAgent::peerDead(RobotId id, const std::vector<Cell>& blocked) {
  std::lock_guard lock(mutex_);
  if (tick_ < 0) {
    // Before the start nobody moves, so a dead robot's tasks can wait, while reclaiming those
    // of a robot that was only starved (50 processes on 2 cores: hundreds of such false deaths
    // in discovery) piles them on one survivor and makes everyone replan: poll() hands the
    // death on once it has lasted a while, or at the start.
    deaths_before_start_[id] = {nowMs(), blocked};
    return;
  }
  applyDeath(id, blocked);
}

void MarketAgent::applyDeath(RobotId id, const std::vector<Cell>& blocked) {
  // Not our own cell, nor our start (the origin of the route costs, long left behind).
  std::vector<Cell> closed = blocked;
  std::erase(closed, cell_);
  std::erase(closed, start_);
  market_grid_ = grid_.withBlocked(closed);
  market_distances_->reset(market_grid_);
  node_->costsChanged();
  publish(node_->peerDead(id));
  logRecordChanges();
  // The agent calls this with its own lock held and replans on version() anyway.
}

void MarketAgent::peerAlive(RobotId id) {
  std::lock_guard lock(mutex_);
  deaths_before_start_.erase(id);
  node_->peerAlive(id);
}

void MarketAgent::onCell(Cell c, int tick) {
  std::lock_guard lock(mutex_);
  cell_ = c;
  const std::vector<Task> route = node_->route();
  for (const Task& t : route) {
    int& reached = progress_[t.id];
    const bool at_pickup = t.hasPickup() && reached == 0;
    if (c != (at_pickup ? t.pickup : t.delivery)) continue;
    if (!node_->mayComplete(t.id)) {
      // Being awarded away: the agent comes back for it if the award is declined.
      log_ << "# passed " << t.id << ' ' << tick << " (award open)\n" << std::flush;
      continue;
    }
    if (at_pickup) {
      reached = 1;
      node_->lock(t.id);  // under way: no longer for sale
      ++version_;
      log_ << "pickup " << t.id << ' ' << tick << '\n' << std::flush;
    } else {
      publish(node_->markDone(t.id));
      logRecordChanges();
      ++done_count_;
      log_ << "done " << t.id << ' ' << tick << '\n' << std::flush;
    }
  }
}

std::vector<Cell> MarketAgent::waypoints() const {
  std::lock_guard lock(mutex_);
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

std::uint64_t MarketAgent::version() const {
  std::lock_guard lock(mutex_);
  return node_->routeVersion() + version_;
}

bool MarketAgent::ready() const {
  std::lock_guard lock(mutex_);
  const std::int64_t now = nowMs();
  // The cap is a safety net only: planning while the market still trades makes every trade
  // ripple through the plans of all robots below, and the acknowledgements that follow starve
  // a small machine until live robots look dead (25 robots on 2 cores: hundreds of false
  // deaths a minute). So it grows with the fleet.
  const std::int64_t cap_ms = 20000 + 2000 * static_cast<std::int64_t>(scenario_.robots.size());
  return (quiet_since_ms_ >= 0 && now - quiet_since_ms_ >= 1000) || now - started_ms_ >= cap_ms;
}

nlohmann::json MarketAgent::summary() const {
  std::lock_guard lock(mutex_);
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

SingleAgentResult MarketAgent::planThrough(const ReservationTable& table, Cell anchor,
                                           int anchor_tick, const std::vector<Cell>& waypoints,
                                           Cell goal, const Deadline& deadline) {
  // Each segment ends where the robot could stay for ever: stricter than needed for a
  // waypoint, so a plan may wait longer than it must, but every plan found is safe.
  SingleAgentResult out;
  out.start_tick = anchor_tick;
  Cell from = anchor;
  std::vector<Cell> targets = waypoints;
  targets.push_back(goal);
  for (const Cell target : targets) {
    const DistanceTable* h = nullptr;
    {
      std::lock_guard lock(mutex_);
      h = &distances_->get(target);
    }
    const int tick = anchor_tick + static_cast<int>(std::max<std::size_t>(out.path.size(), 1)) - 1;
    SingleAgentResult seg = planSipp(table, *h, {from, target, tick}, deadline);
    out.stats.expansions += seg.stats.expansions;
    if (!seg.solved()) {
      out.status = seg.status;
      return out;
    }
    if (!out.path.empty()) seg.path.erase(seg.path.begin());
    out.path.insert(out.path.end(), seg.path.begin(), seg.path.end());
    from = target;
  }
  out.status = PlanStatus::Solved;
  out.arrival_tick = anchor_tick + static_cast<int>(out.path.size()) - 1;
  return out;
}

}  // namespace mrp::agent
