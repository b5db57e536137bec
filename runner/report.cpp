#include "report.hpp"

#include <fstream>
#include <numeric>

#include "mrp/input_error.hpp"
#include "mrp/plan_report.hpp"
#include "mrp/svg_writer.hpp"
#include "mrp/team/team_picture.hpp"
#include "task_report.hpp"

namespace mrp::runner {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw InputError(path.string() + ": cannot write");
  out << text;
}

constexpr const char* kAgentCounters[] = {
    "rtps_messages_out", "rtps_messages_dropped", "rtps_messages_partitioned", "replans",
    "waiting_ticks",     "messages_sent",         "messages_received",         "rejected_samples"};

/// The agents' counters summed over their summaries, and their planning time.
json agentTotals(const RunRecord& rec) {
  json totals{{"planning_time_s", 0.0}};
  for (const char* key : kAgentCounters)
    totals[key] = 0;
  for (const auto& r : rec.run.scenario.robots) {
    const json& summary = rec.summaries.at(r.id);
    if (!summary.is_object()) continue;
    for (const char* key : kAgentCounters)
      totals[key] = totals[key].get<std::int64_t>() + summary.value(key, 0);
    totals["planning_time_s"] =
        totals["planning_time_s"].get<double>() + summary.value("planning_time_s", 0.0);
  }
  return totals;
}

json robotJson(const RunRecord& rec, std::size_t i, const Instance& instance) {
  const RobotId id = rec.run.scenario.robots[i].id;
  const Agent& a = instance.agents[i];
  const RobotVerdict& v = rec.verdict.robots[i];
  json robot{{"id", id},
             {"start", pointJson(instance.grid, a.start)},
             {"goal", pointJson(instance.grid, a.goal)},
             {"status", toString(v.outcome)},
             {"arrival_tick", v.arrival_tick}};
  if (const TimedPath* plan = rec.peers.at(id).latestPlan()) {
    robot["plan_version"] = rec.peers.at(id).latestVersion();
    robot["planned_arrival_tick"] = plan->arrivalTick();
  }
  if (const json& summary = rec.summaries.at(id); summary.is_object()) {
    for (const char* key : kAgentCounters)
      robot[key] = summary.value(key, 0);
    robot["planning_time_s"] = summary.value("planning_time_s", 0.0);
    if (rec.run.settings.coordinator.enabled)
      robot["coordinated_plan"] = summary.value("coordinated_plan", false);
  }
  if (v.outcome == RobotOutcome::Killed) robot["kill_tick"] = rec.execution.killed.at(id);
  return robot;
}

std::int64_t plannedSumOfCosts(const RunRecord& rec) {
  std::int64_t soc = 0;
  for (const auto& [id, p] : rec.peers) {
    if (const TimedPath* plan = p.latestPlan()) soc += plan->arrivalTick();
  }
  return soc;
}

/// Detection latency of each kill, as seen by every survivor that noticed it.
json detectionLatency(const RunRecord& rec) {
  std::vector<int> latencies;
  for (const auto& [id, summary] : rec.summaries) {
    if (!summary.is_object()) continue;
    for (const auto& d : summary.value("dead_peers_detected", json::array())) {
      const auto it = rec.execution.killed.find(d.value("robot", 0u));
      if (it != rec.execution.killed.end()) latencies.push_back(d.value("tick", 0) - it->second);
    }
  }
  json detection{{"detections", latencies.size()}};
  if (!latencies.empty()) {
    detection["mean_ticks"] = std::accumulate(latencies.begin(), latencies.end(), 0.0) /
                              static_cast<double>(latencies.size());
    detection["max_ticks"] = *std::max_element(latencies.begin(), latencies.end());
  }
  return detection;
}

/// What the coordinator did: robots that started on its plan, its plan's cost, what it said.
json coordinatorJson(const RunRecord& rec) {
  int adopted = 0;
  std::int64_t soc = -1;
  for (const auto& r : rec.run.scenario.robots) {
    const json& summary = rec.summaries.at(r.id);
    if (!summary.is_object()) continue;
    adopted += summary.value("coordinated_plan", false);
    if (summary.value("coordinator_solution_soc", -1) >= 0)
      soc = summary.value("coordinator_solution_soc", -1);
  }
  std::ifstream out(rec.coordinator_output);
  std::vector<std::string> said;
  for (std::string line; std::getline(out, line);)
    said.push_back(line);
  return {{"killed", rec.coordinator_killed},
          {"robots_on_its_plan", adopted},
          {"solution_sum_of_costs", soc},
          {"output", said}};
}

}  // namespace

json reportJson(const RunRecord& rec) {
  const Scenario& scenario = rec.run.scenario;
  const RunVerdict& v = rec.verdict;
  const Instance instance = scenario.instance();
  json robots = json::array();
  for (std::size_t i = 0; i < scenario.robots.size(); ++i)
    robots.push_back(robotJson(rec, i, instance));
  json conflict_lines = json::array();
  for (const auto& c : v.conflicts) {
    if (conflict_lines.size() < 50) conflict_lines.push_back(describe(c, instance));
  }
  json report{{"scenario", scenario.name},
              {"map", scenario.map_source},
              {"robots_count", scenario.robots.size()},
              {"domain", rec.run.settings.domain},
              {"network", toJson(rec.run.settings.network)},
              {"foreign_participants", rec.foreign_participants},
              {"test_hosts", rec.test_hosts},
              {"step_ms", scenario.step_ms},
              {"log_dir", rec.run.settings.log_dir.string()},
              {"success", v.success},
              {"failure", v.failure},
              {"discovery_s", rec.start.discovery_s},
              {"planned_s", rec.start.planned_s},
              {"final_tick", rec.execution.final_tick},
              {"arrived", v.arrived},
              {"killed", v.killed},
              {"goal_unreachable", v.goal_unreachable},
              {"dead_detection_latency", detectionLatency(rec)},
              {"collisions", v.conflicts.size()},
              {"tasks", scenario.tasks.size()},
              {"tasks_done", v.tasks_done},
              {"tasks_lost", v.tasks_lost},
              {"tasks_impossible", v.tasks_impossible},
              {"tasks_doubled", v.tasks_doubled},
              {"conflicts", conflict_lines},
              {"sum_of_costs", v.sum_of_costs},
              {"makespan", v.makespan},
              {"planned_sum_of_costs", plannedSumOfCosts(rec)},
              {"runner_rejected_samples", rec.runner_rejected_samples},
              {"agent_memory", rec.agent_memory},
              {"robots", robots}};
  report.update(agentTotals(rec));
  if (!scenario.tasks.empty()) report["market"] = marketFigures(scenario, rec.run.settings.log_dir);
  if (rec.run.settings.coordinator.enabled) report["coordinator"] = coordinatorJson(rec);
  if (rec.exploration) report["exploration"] = rec.exploration->toJson();
  if (!rec.run.scenario.teams.empty()) {
    json teams = json::array();
    for (std::size_t t = 0; t < rec.teams.size(); ++t)
      teams.push_back(team::toJson(rec.run.scenario, t, rec.teams[t]));
    report["teams"] = std::move(teams);
    report["perception"] = rec.perception;
    report["comm_off"] = rec.run.settings.comm_off;
  }
  return report;
}

void writeSvg(const RunRecord& rec, const fs::path& file) {
  const Instance instance = rec.run.scenario.instance();
  SvgOptions svg;
  svg.title = rec.run.scenario.name + ": " + std::to_string(instance.agents.size()) +
              " agents, executed, collisions " + std::to_string(rec.verdict.conflicts.size()) +
              ", sum of costs " + std::to_string(rec.verdict.sum_of_costs);
  svg.tick_ms = std::min(400, rec.run.scenario.step_ms);
  if (rec.run.scenario.explore.enabled) {
    std::vector<nlohmann::json> summaries;
    for (const auto& [id, summary] : rec.summaries)
      summaries.push_back(summary);
    svg.revealed_at = explore::revealedAt(summaries, rec.run.scenario.grid.width(),
                                          rec.run.scenario.grid.height());
  }
  if (!rec.run.scenario.teams.empty()) {
    svg.title = rec.run.scenario.name + ": teams (leaders ringed), executed, collisions " +
                std::to_string(rec.verdict.conflicts.size());
    team::styleTeams(rec.run.scenario, rec.run.scenario.robotIds(), svg, rec.team_traces);
  }
  std::vector<Path> drawn;
  for (const auto& p : rec.executed) {
    Path d = p;
    // Off-map ticks of late robots are drawn at their start.
    for (auto& c : d)
      if (c == kNoCell) c = instance.agents[drawn.size()].start;
    trimTrailingWaits(d);
    drawn.push_back(std::move(d));
  }
  writeFile(file, renderSvg(instance, drawn, svg));
}

void printSummary(std::ostream& out, const RunRecord& rec, const json& report,
                  const RunOptions& options) {
  const RunVerdict& v = rec.verdict;
  const std::size_t n = rec.run.scenario.robots.size();
  out << "scenario " << rec.run.scenario.name << ": " << n << " agent processes, domain "
      << rec.run.settings.domain << "\n"
      << "network  " << rec.run.settings.network.describe() << "\n";
  if (rec.foreign_participants > 0)
    out << "network  " << rec.foreign_participants << " participants of other fleets on domain "
        << rec.run.settings.domain << ", kept apart by the fleet's partition\n";
  out << "start    discovery " << rec.start.discovery_s << " s, acknowledged plans "
      << rec.start.planned_s << " s after launch\n"
      << "result   " << v.arrived << "/" << n << " arrived, collisions " << v.conflicts.size()
      << ", sum of costs " << v.sum_of_costs << " (planned " << report["planned_sum_of_costs"]
      << "), makespan " << v.makespan << ", replans " << report["replans"] << "\n";
  if (report.contains("coordinator")) {
    const json& c = report["coordinator"];
    const std::int64_t soc = c["solution_sum_of_costs"];
    out << "coord    " << c["robots_on_its_plan"] << "/" << n
        << " robots started on the coordinator's plan"
        << (soc >= 0 ? ", its sum of costs " + std::to_string(soc) : "")
        << (rec.coordinator_killed ? " (coordinator killed)" : "") << "\n";
  }
  if (!rec.run.kills.empty()) {
    const json& d = report["dead_detection_latency"];
    out << "faults   killed " << v.killed << ", survivors whose goal became unreachable "
        << v.goal_unreachable << ", dead-peer detections " << d["detections"];
    if (d.contains("mean_ticks"))
      out << " (mean latency " << d["mean_ticks"].get<double>() << " ticks)";
    out << "\n";
  }
  if (!rec.run.scenario.tasks.empty()) {
    out << "tasks    " << v.tasks_done << "/" << rec.run.scenario.tasks.size() << " done, lost "
        << v.tasks_lost << ", done twice " << v.tasks_doubled << ", made impossible by dead robots "
        << v.tasks_impossible.size() << "\n";
    const auto& m = report["market"];
    out << "market   allocation cost " << m["executed_cost"] << " (initial " << m["initial_cost"]
        << ", in-process market " << m["in_process_cost"];
    if (m.contains("optimum")) out << ", one-task-per-robot optimum " << m["optimum"];
    out << "), trades " << m["trades"] << ", market messages " << m["messages"]
        << ", slowest robot quiet after " << m["slowest_quiet_s"] << " s\n";
  }
  if (rec.exploration)
    out << explore::explorationConsoleLines(rec.exploration->toJson(), rec.exploration->ok);
  for (const json& t : report.value("teams", json::array())) {
    out << "team " << t["team"] << "   leader " << t["leader"] << ", " << t["arrived"] << "/"
        << t["alive"] << " live robots where they end (" << t["settled"]
        << " beside their slot), arrival tick " << t["arrival_tick"] << ", slot error mean "
        << t["slot_error_mean"].get<double>() << " max " << t["slot_error_max"].get<double>()
        << ", lost sight " << t["lost_sight"] << ", final leader " << t["final_leader"] << "\n";
  }
  if (!v.failure.empty()) out << "failure  " << v.failure << "\n";
  for (const auto& line : report["conflicts"])
    out << "  " << line.get<std::string>() << "\n";
  if (!options.report_file.empty()) out << "report   " << options.report_file << "\n";
  if (!options.svg_file.empty()) out << "picture  " << options.svg_file << "\n";
  out << "logs     " << rec.run.settings.log_dir.string() << "\n";
}

}  // namespace mrp::runner
