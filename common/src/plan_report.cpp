#include "mrp/plan_report.hpp"

namespace mrp {

nlohmann::json pointJson(const Grid& grid, Cell c) {
  const Point p = grid.pointOf(c);
  return nlohmann::json::array({p.x, p.y});
}

nlohmann::json pathsJson(const Instance& instance, const std::vector<Path>& paths) {
  auto robots = nlohmann::json::array();
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    const Agent& a = instance.agents[i];
    nlohmann::json robot{{"id", a.id},
                         {"start", pointJson(instance.grid, a.start)},
                         {"goal", pointJson(instance.grid, a.goal)}};
    if (i < paths.size()) {
      auto cells = nlohmann::json::array();
      for (const Cell c : paths[i])
        cells.push_back(pointJson(instance.grid, c));
      robot["cost"] = pathCost(paths[i]);
      robot["path"] = std::move(cells);
    }
    robots.push_back(std::move(robot));
  }
  return robots;
}

nlohmann::json resultJson(const MultiAgentResult& result, const ValidationReport& validation) {
  nlohmann::json j{{"status", toString(result.status)},   {"solved", result.solved()},
                   {"runtime_s", result.stats.runtime_s}, {"sum_of_costs", result.sum_of_costs},
                   {"makespan", result.makespan},         {"expansions", result.stats.expansions},
                   {"generated", result.stats.generated}, {"restarts", result.restarts}};
  if (!result.failure.empty()) j["failure"] = result.failure;
  if (!result.warnings.empty()) j["warnings"] = result.warnings;
  if (result.solved()) {
    j["valid"] = validation.valid();
    j["conflicts"] = validation.conflicts.size();
    j["errors"] = validation.errors;
  }
  return j;
}

}  // namespace mrp
