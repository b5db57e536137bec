#include "mrp/tick_limit.hpp"

#include <algorithm>
#include <cmath>

#include "mrp/agent/leases.hpp"
#include "mrp/distance_table.hpp"

namespace mrp {

namespace {

/// The ticks of work the plans at GO do not show: late robots, tasks, exploration.
int unplannedWork(const Scenario& s) {
  int work = 0;
  // One greedy robot walks each free cell a few times at most (docs/benchmarks.md,
  // "Exploration": 0.5 of the free cells on room-32-32-4); the team may lose all but one.
  if (s.explore.enabled) work = 2 * s.grid.passableCount();
  for (const RobotSpec& r : s.robots) {
    if (r.launch_tick == 0) continue;
    const DistanceTable to_goal(s.grid, s.grid.cellOf(r.goal));
    work = std::max(work, r.launch_tick + to_goal.at(s.grid.cellOf(r.start)));
  }
  if (s.tasks.empty()) return work;
  int last_release = 0;
  int longest = 0;
  long long all = 0;
  for (const TaskSpec& t : s.tasks) {
    last_release = std::max(last_release, t.release_tick);
    const Point first = t.pickup.value_or(t.goal);
    const DistanceTable from_first(s.grid, s.grid.cellOf(first));
    int farthest = 0;  // wherever its robot is, it is no farther than this from the first cell
    for (Cell c = 0; c < s.grid.size(); ++c)
      if (from_first.reachable(c)) farthest = std::max(farthest, from_first.at(c));
    const int route = farthest + from_first.at(s.grid.cellOf(t.goal));
    longest = std::max(longest, route);
    all += route;
  }
  const auto share = static_cast<int>(all / static_cast<long long>(s.robots.size()));
  return std::max(work, last_release + longest + share);
}

int lastPartitionTick(const std::vector<PartitionFault>& partitions) {
  int last = 0;
  for (const PartitionFault& p : partitions)
    last = std::max(last, p.to_tick);
  return last;
}

}  // namespace

TickLimit deriveTickLimit(const Scenario& s, const TickLimitInputs& in, int fixed_max_ticks) {
  const double delivered = (1.0 - in.link_loss) * (1.0 - in.link_loss);
  const auto n = static_cast<int>(s.robots.size());
  TickLimit limit;
  if (fixed_max_ticks > 0) {
    limit.max_ticks = fixed_max_ticks;
  } else {
    const int work = std::max(in.planned_makespan, unplannedWork(s));
    limit.max_ticks =
        static_cast<int>((2 * work + 40 + n) / delivered) + lastPartitionTick(in.partitions);
  }
  const auto lease_ms = agent::livelinessLease(s.step_ms, n + 8, in.link_loss).count();
  const auto lease_ticks = static_cast<int>((lease_ms + s.step_ms - 1) / s.step_ms);
  limit.idle_ticks = static_cast<int>((40 + 4 * in.patience_ticks + 2 * lease_ticks) / delivered);
  return limit;
}

ProgressWatch::ProgressWatch(const Scenario& s, const TickLimitInputs& in, TickLimit limit)
    : limit_(limit) {
  for (const RobotSpec& r : s.robots)
    if (r.launch_tick > 0) events_.push_back(r.launch_tick);
  for (const TaskSpec& t : s.tasks)
    if (t.release_tick > 0) events_.push_back(t.release_tick);
  for (const auto& [id, tick] : in.kills)
    events_.push_back(tick);
  for (const PartitionFault& p : in.partitions) {
    events_.push_back(p.to_tick);
    partitions_.emplace_back(p.from_tick, p.to_tick);
  }
  std::sort(events_.begin(), events_.end());
}

void ProgressWatch::observe(int tick, const std::vector<Cell>& cells, int tasks_done) {
  if (tick < 0) return;  // before GO's tick 0 nobody is meant to move
  bool progressed = cells != cells_ || tasks_done != tasks_done_;
  progressed = progressed || std::any_of(partitions_.begin(), partitions_.end(), [&](auto p) {
                 return p.first <= tick && tick <= p.second;
               });
  // An event of the schedule that happened since the last look.
  const auto passed = std::upper_bound(events_.begin(), events_.end(), tick);
  if (passed != events_.begin()) last_progress_ = std::max(last_progress_, *std::prev(passed));
  if (progressed) last_progress_ = tick;
  cells_ = cells;
  tasks_done_ = tasks_done;
}

StopCause ProgressWatch::stopCause(int tick) const {
  if (tick > limit_.max_ticks) return StopCause::TickLimit;
  const bool events_ahead = !events_.empty() && events_.back() > tick;
  if (limit_.idle_ticks > 0 && !events_ahead && tick - last_progress_ > limit_.idle_ticks)
    return StopCause::NoProgress;
  return StopCause::None;
}

std::string ProgressWatch::describe(StopCause cause, int tick) const {
  switch (cause) {
    case StopCause::TickLimit:
      return "tick limit " + std::to_string(limit_.max_ticks) + " reached";
    case StopCause::NoProgress:
      return "no robot moved and no task was done for " + std::to_string(tick - last_progress_) +
             " ticks (since tick " + std::to_string(last_progress_) + ")";
    case StopCause::None:
      break;
  }
  return "";
}

}  // namespace mrp
