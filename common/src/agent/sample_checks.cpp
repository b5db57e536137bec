#include "mrp/agent/sample_checks.hpp"

#include <algorithm>

namespace mrp::agent {

namespace {

/// A walk on the map: every cell passable, every step to a neighbour or a wait.
std::optional<std::string> checkWalk(const std::vector<Cell>& cells, const Grid& grid) {
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (!grid.passable(cells[k])) return "cell outside the map or blocked";
    if (k > 0 && cells[k] != cells[k - 1] && !grid.adjacent(cells[k - 1], cells[k]))
      return "plan jumps between non-adjacent cells";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> checkReservation(const ReservationMsg& r, const SampleLimits& limits,
                                            int now_tick) {
  if (!limits.robots->count(r.robot)) return "unknown robot id";
  if (r.cells.empty()) return "empty plan";
  if (static_cast<int>(r.cells.size()) > limits.max_plan_length) return "oversized plan";
  const int now = std::max(now_tick, 0);
  if (r.first_tick < 0 || r.first_tick > now + limits.tick_window) return "implausible first tick";
  if (r.plan_version == 0) return "plan version 0";
  if (r.basis.size() > limits.robots->size()) return "oversized basis";
  for (const auto& [robot, version] : r.basis) {
    if (!limits.robots->count(robot) || robot == r.robot) return "unknown robot id in basis";
  }
  return checkWalk(r.cells, *limits.grid);
}

std::optional<std::string> checkState(const StateMsg& s, const SampleLimits& limits, int now_tick) {
  if (!limits.robots->count(s.robot)) return "unknown robot id";
  if (s.tick < -1 || (now_tick >= 0 && (s.tick > now_tick + limits.tick_window ||
                                        s.tick < now_tick - limits.tick_window))) {
    return "implausible tick";
  }
  if (s.cell != kNoCell && !limits.grid->passable(s.cell)) return "cell outside the map or blocked";
  if (s.step_index < -1 || s.step_index >= limits.max_plan_length) return "implausible step";
  if (s.seen && s.seen->entries.size() > limits.robots->size()) return "oversized seen list";
  // A heard tick ahead of the state's own would make us take our links for stuck.
  if (s.seen) {
    for (const auto& [robot, seen] : s.seen->entries) {
      if (seen.heard_tick < -1 || seen.heard_tick > std::max(s.tick, 0) + limits.tick_window)
        return "implausible heard tick in seen list";
    }
  }
  if (static_cast<int>(s.status) > static_cast<int>(PeerStatus::Stopped)) return "unknown status";
  if (static_cast<int>(s.waiting.reason) > static_cast<int>(WaitReason::NoView))
    return "unknown wait reason";
  return std::nullopt;
}

std::optional<std::string> checkDeadReport(const DeadReportMsg& r, const SampleLimits& limits,
                                           int now_tick, std::size_t max_cells) {
  if (!limits.robots->count(r.reporter)) return "unknown robot id";
  if (r.dead.size() > limits.robots->size()) return "oversized dead list";
  for (const auto& d : r.dead) {
    if (!limits.robots->count(d.robot) || d.robot == r.reporter)
      return "unknown robot id in dead list";
    if (d.last_tick < -1 || d.last_tick > std::max(now_tick, 0) + limits.tick_window)
      return "implausible tick";
    if (d.knowledge.step_index < -1 || d.knowledge.step_index >= limits.max_plan_length)
      return "implausible step";
    if (d.cells.size() > max_cells) return "oversized dead cells";
    for (const Cell c : d.cells)
      if (!limits.grid->passable(c)) return "cell outside the map or blocked";
  }
  return std::nullopt;
}

std::optional<std::string> checkObservation(const ObservationMsg& o, const SampleLimits& limits) {
  if (!limits.robots->count(o.robot)) return "unknown robot id";
  if (o.seq == 0) return "observation sequence 0";
  const Grid& g = *limits.grid;
  if (!g.inBounds(o.from)) return "cell outside the map";
  if (o.free.size() + o.blocked.size() > static_cast<std::size_t>(g.size()))
    return "oversized observation";
  for (const auto* cells : {&o.free, &o.blocked})
    for (const Cell c : *cells)
      if (!g.inBounds(c)) return "cell outside the map";
  return std::nullopt;
}

std::optional<std::string> checkPlanRequest(const PlanRequestMsg& r, const SampleLimits& limits) {
  if (!limits.robots->count(r.robot)) return "unknown robot id";
  if (!limits.grid->passable(r.start) || !limits.grid->passable(r.goal))
    return "cell outside the map or blocked";
  return std::nullopt;
}

std::optional<std::string> checkCoordinatedPlan(const CoordinatedPlanMsg& p,
                                                const SampleLimits& limits, Cell start, Cell goal) {
  if (!limits.robots->count(p.robot)) return "unknown robot id";
  if (p.cells.empty()) return "empty plan";
  if (static_cast<int>(p.cells.size()) > limits.max_plan_length) return "oversized plan";
  if (auto why = checkWalk(p.cells, *limits.grid)) return why;
  if (p.cells.front() != start || p.cells.back() != goal)
    return "plan not from our start to our goal";
  return std::nullopt;
}

std::optional<std::string> checkRepair(const RepairMsg& m, const SampleLimits& limits,
                                       int now_tick) {
  if (!limits.robots->count(m.id.resolver)) return "unknown robot id";
  if (!m.id.valid()) return "repair sequence 0";
  if (static_cast<int>(m.kind) > static_cast<int>(RepairKind::Release)) return "unknown kind";
  if (m.members.size() > limits.robots->size() || m.paths.size() > limits.robots->size())
    return "oversized repair";
  for (std::size_t k = 0; k < m.members.size(); ++k) {
    if (!limits.robots->count(m.members[k])) return "unknown robot id in members";
    if (k > 0 && m.members[k] <= m.members[k - 1]) return "members not sorted";
  }
  if (m.kind != RepairKind::Plan) return std::nullopt;
  if (m.first_tick < 0 || m.first_tick > std::max(now_tick, 0) + limits.tick_window)
    return "implausible first tick";
  std::vector<RobotId> robots;
  for (const RepairPath& p : m.paths) {
    if (!limits.robots->count(p.robot)) return "unknown robot id in paths";
    if (p.cells.empty()) return "empty plan";
    if (static_cast<int>(p.cells.size()) > limits.max_plan_length) return "oversized plan";
    if (auto why = checkWalk(p.cells, *limits.grid)) return why;
    robots.push_back(p.robot);
  }
  std::sort(robots.begin(), robots.end());
  if (std::adjacent_find(robots.begin(), robots.end()) != robots.end())
    return "two paths for one robot";
  return std::nullopt;
}

}  // namespace mrp::agent
