#include "mrp/run_verdict.hpp"

#include <algorithm>

#include "mrp/distance_table.hpp"
#include "mrp/run_failure.hpp"

namespace mrp {

bool cutOffByDead(const Grid& grid, std::vector<Cell> dead, Cell goal, Cell from) {
  std::erase(dead, from);
  return !DistanceTable(grid.withBlocked(dead), goal).reachable(from);
}

std::set<std::uint32_t> impossibleTasks(const Scenario& scenario,
                                        const std::map<std::uint32_t, int>& done,
                                        const std::vector<Cell>& dead_cells,
                                        const std::vector<SurvivorView>& survivors) {
  std::set<std::uint32_t> out;
  if (dead_cells.empty() &&
      std::none_of(survivors.begin(), survivors.end(),
                   [](const SurvivorView& s) { return !s.believed_dead.empty(); }))
    return out;
  // What each survivor can reach around the cells where it must believe a dead robot may be.
  std::vector<DistanceTable> reach;
  for (const SurvivorView& s : survivors) {
    std::vector<Cell> blocked = dead_cells;
    blocked.insert(blocked.end(), s.believed_dead.begin(), s.believed_dead.end());
    for (const SurvivorView& other : survivors)
      std::erase(blocked, other.cell);  // a survivor stands there, so no dead robot does
    reach.emplace_back(scenario.grid.withBlocked(blocked), s.cell);
  }
  for (const TaskSpec& t : scenario.tasks) {
    if (done.count(t.id)) continue;
    const Cell delivery = scenario.grid.cellOf(t.goal);
    const Cell first = t.pickup ? scenario.grid.cellOf(*t.pickup) : delivery;
    // The map is undirected: reaching both cells from the survivor connects them too.
    const bool possible = std::any_of(reach.begin(), reach.end(), [&](const DistanceTable& d) {
      return d.reachable(first) && d.reachable(delivery);
    });
    if (!possible) out.insert(t.id);
  }
  return out;
}

const char* toString(RobotOutcome outcome) {
  switch (outcome) {
    case RobotOutcome::Arrived:
      return "arrived";
    case RobotOutcome::Killed:
      return "killed";
    case RobotOutcome::GoalUnreachable:
      return "goal_unreachable";
    case RobotOutcome::NotArrived:
      break;
  }
  return "not_arrived";
}

namespace {

/// Where dead robots are for everyone: the runner's view of each, and its last logged cell.
std::vector<Cell> deadCells(const Scenario& scenario, const RunEvidence& e) {
  std::vector<Cell> cells;
  for (const auto& [id, k] : e.killed) {
    cells.insert(cells.end(), k.dead_cells.begin(), k.dead_cells.end());
    cells.push_back(e.executed[static_cast<std::size_t>(scenario.indexOf(id))].back());
  }
  return cells;
}

/// Survivors heard the dead over lossy links and may believe them in other cells than the
/// runner does (one further along its plan, say). A survivor's belief is taken where a cell
/// lies on a plan the dead robot published or on its executed path.
std::map<RobotId, std::vector<Cell>> plausibleBeliefs(const Scenario& scenario,
                                                      const RunEvidence& e) {
  std::set<Cell> could_be;
  for (const auto& [id, k] : e.killed) {
    const Path& walked = e.executed[static_cast<std::size_t>(scenario.indexOf(id))];
    could_be.insert(walked.begin(), walked.end());
    could_be.insert(k.planned_cells.begin(), k.planned_cells.end());
  }
  std::map<RobotId, std::vector<Cell>> out;
  for (const auto& [id, cells] : e.believed_dead) {
    for (const Cell c : cells)
      if (could_be.count(c)) out[id].push_back(c);
  }
  return out;
}

RobotVerdict judgeRobot(const Grid& grid, const RobotSpec& r, const Path& path, bool killed,
                        std::vector<Cell> blocked) {
  const Cell goal = grid.cellOf(r.goal);
  const bool at_goal = !path.empty() && path.back() == goal;
  if (killed) return {r.id, RobotOutcome::Killed, -1};
  if (at_goal) return {r.id, RobotOutcome::Arrived, pathCost(path)};
  // Excused: a survivor whose goal a dead robot holds for ever, or cut off by dead robots; one
  // not on the map yet whose start a dead robot may hold (it can never enter), or cut off there.
  const bool entered = !path.empty() && path.back() != kNoCell;
  const Cell from = entered ? path.back() : grid.cellOf(r.start);
  const bool start_held =
      !entered && std::find(blocked.begin(), blocked.end(), from) != blocked.end();
  if (start_held || cutOffByDead(grid, std::move(blocked), goal, from))
    return {r.id, RobotOutcome::GoalUnreachable, -1};
  return {r.id, RobotOutcome::NotArrived, -1};
}

void judgeTasks(const Scenario& scenario, const RunEvidence& e, const std::vector<Cell>& dead,
                const std::map<RobotId, std::vector<Cell>>& beliefs, RunVerdict& v) {
  std::vector<SurvivorView> survivors;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const RobotId id = scenario.robots[i].id;
    const Path& path = e.executed[i];
    if (e.killed.count(id) || path.empty() || path.back() == kNoCell) continue;
    if (scenario.teamOf(id) != nullptr) continue;  // team robots do no tasks
    const auto belief = beliefs.find(id);
    survivors.push_back(
        {path.back(), belief == beliefs.end() ? std::vector<Cell>{} : belief->second});
  }
  const std::set<std::uint32_t> impossible =
      impossibleTasks(scenario, e.task_completions, dead, survivors);
  for (const TaskSpec& t : scenario.tasks) {
    const auto it = e.task_completions.find(t.id);
    const int times = it == e.task_completions.end() ? 0 : it->second;
    v.tasks_done += times >= 1;
    v.tasks_lost += times == 0 && !impossible.count(t.id);
    v.tasks_doubled += times > 1;
    if (impossible.count(t.id)) v.tasks_impossible.push_back(t.id);
  }
}

}  // namespace

RunVerdict judgeRun(const Scenario& scenario, const RunEvidence& e) {
  RunVerdict v;
  v.conflicts = findConflicts(e.executed, scenario.grid.size());
  const std::vector<Cell> dead = deadCells(scenario, e);
  const std::map<RobotId, std::vector<Cell>> beliefs = plausibleBeliefs(scenario, e);
  int planning = 0;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const RobotSpec& r = scenario.robots[i];
    std::vector<Cell> blocked = dead;
    if (const auto b = beliefs.find(r.id); b != beliefs.end())
      blocked.insert(blocked.end(), b->second.begin(), b->second.end());
    const RobotVerdict robot =
        judgeRobot(scenario.grid, r, e.executed[i], e.killed.count(r.id) > 0, std::move(blocked));
    if (scenario.teamOf(r.id) != nullptr) {
      v.robots.push_back(robot);  // a team robot: its team's figures judge it (team_figures.hpp)
      continue;
    }
    ++planning;
    v.arrived += robot.outcome == RobotOutcome::Arrived;
    v.killed += robot.outcome == RobotOutcome::Killed;
    v.goal_unreachable += robot.outcome == RobotOutcome::GoalUnreachable;
    if (robot.outcome == RobotOutcome::Arrived) {
      v.sum_of_costs += robot.arrival_tick;
      v.makespan = std::max(v.makespan, robot.arrival_tick);
    }
    v.robots.push_back(robot);
  }
  judgeTasks(scenario, e, dead, beliefs, v);
  v.success = (e.failure.empty() || e.tick_limit_reached) &&
              v.arrived + v.killed + v.goal_unreachable == planning && v.conflicts.empty() &&
              v.tasks_lost == 0 && v.tasks_doubled == 0;
  v.failure = v.success ? "" : describeFailure(scenario, e, v);
  return v;
}

}  // namespace mrp
