#include "evidence.hpp"

#include <fstream>

#include "mrp/run_failure.hpp"
#include "mrp/trajectory_log.hpp"
#include "task_report.hpp"

namespace mrp::runner {

namespace fs = std::filesystem;

std::vector<Path> readExecutedPaths(const Scenario& scenario, const fs::path& log_dir,
                                    int final_tick) {
  int horizon = std::max(final_tick, 0);
  std::vector<TrajectoryLog> logs;
  for (const auto& r : scenario.robots) {
    const fs::path file = log_dir / ("robot-" + std::to_string(r.id) + ".log");
    if (!fs::exists(file)) {
      logs.push_back({r.id, scenario.grid.cellOf(r.start), scenario.grid.cellOf(r.goal), {}});
      continue;
    }
    logs.push_back(readTrajectoryLog(file));
    if (!logs.back().entries.empty()) horizon = std::max(horizon, logs.back().entries.back().tick);
  }
  std::vector<Path> executed;
  for (const auto& log : logs)
    executed.push_back(executedPath(log, horizon));
  return executed;
}

Summaries readSummaries(const Scenario& scenario, const fs::path& log_dir) {
  Summaries out;
  for (const auto& r : scenario.robots) {
    std::ifstream file(log_dir / ("robot-" + std::to_string(r.id) + ".summary.json"));
    auto summary = file ? nlohmann::json::parse(file, nullptr, false) : nlohmann::json{};
    out[r.id] = summary.is_discarded() ? nlohmann::json{} : std::move(summary);
  }
  return out;
}

RunEvidence gatherEvidence(const fs::path& log_dir, std::vector<Path> executed,
                           const FleetPeers& peers, const Summaries& summaries,
                           const StartOutcome& start, const ExecutionOutcome& execution) {
  RunEvidence e;
  e.executed = std::move(executed);
  for (const auto& [id, tick] : execution.killed) {
    KilledRobot& k = e.killed[id];
    k.tick = tick;
    k.dead_cells = peers.at(id).deadCells();
    for (const auto& [version, plan] : peers.at(id).plans)
      k.planned_cells.insert(k.planned_cells.end(), plan.cells.begin(), plan.cells.end());
  }
  for (const auto& [id, summary] : summaries) {
    if (!summary.is_object()) continue;
    e.waits[id] = robotWaits(summary);
    for (const auto& c : summary.value("dead_cells", nlohmann::json::array())) {
      if (c.is_number_integer()) e.believed_dead[id].push_back(c.get<Cell>());
    }
  }
  e.task_completions = taskCompletions(log_dir);
  e.failure = start.failure.empty() ? execution.failure : start.failure;
  e.tick_limit_reached = execution.tick_limit_reached;
  return e;
}

explore::ExplorationEvidence gatherExplorationEvidence(const Scenario& scenario,
                                                       const Summaries& summaries,
                                                       const std::vector<Path>& executed,
                                                       const ExecutionOutcome& execution) {
  explore::ExplorationEvidence e;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const RobotId id = scenario.robots[i].id;
    // Team robots beside the explorers map nothing (docs/teams.md).
    if (execution.killed.count(id) || scenario.teamOf(id) != nullptr) continue;
    if (!executed[i].empty() && executed[i].back() != kNoCell)
      e.survivor_cells.push_back(executed[i].back());
    const nlohmann::json& summary = summaries.at(id);
    const nlohmann::json explore = summary.is_object()
                                       ? summary.value("explore", nlohmann::json::object())
                                       : nlohmann::json::object();
    explore::BeliefMap belief(scenario.grid.width(), scenario.grid.height());
    try {
      belief = explore::beliefFromRows(explore.value("belief", std::vector<std::string>{}),
                                       scenario.grid.width(), scenario.grid.height());
    } catch (const std::exception&) {
      // Unreadable: it knows nothing, and the verdict says so.
    }
    e.beliefs.emplace(id, belief);
    for (const auto& c : summary.is_object() ? summary.value("dead_cells", nlohmann::json::array())
                                             : nlohmann::json::array())
      if (c.is_number_integer()) e.believed_dead.push_back(c.get<Cell>());
  }
  for (const auto& [id, summary] : summaries)
    explore::addSummary(e, summary, scenario.grid.width(), scenario.grid.height());
  e.known_since.resize(static_cast<std::size_t>(scenario.grid.size()), -1);
  e.final_tick = execution.final_tick;
  std::vector<RobotId> ids;
  std::vector<Path> paths;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    if (scenario.teamOf(scenario.robots[i].id) != nullptr) continue;
    ids.push_back(scenario.robots[i].id);
    paths.push_back(executed[i]);
  }
  explore::addDistances(e, ids, paths);
  return e;
}

}  // namespace mrp::runner
