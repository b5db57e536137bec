#include "teams_command.hpp"

#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "mrp/input_error.hpp"
#include "mrp/run_settings.hpp"
#include "mrp/scenario.hpp"
#include "mrp/svg_writer.hpp"
#include "mrp/team/team_picture.hpp"
#include "mrp/team/team_sim.hpp"

namespace mrp::bench {

CLI::App* addTeamsCommand(CLI::App& app, TeamsArgs& a) {
  auto* cmd = app.add_subcommand(
      "teams", "Teams following their leaders without communication, in one process");
  cmd->add_option("--scenario", a.scenario, "Scenario with a teams section")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--kill", a.kills, "Robot ID dies when tick TICK starts (ID:TICK, repeatable)");
  cmd->add_flag("--kill-leaders-halfway", a.kill_leaders_halfway,
                "Every team's leader dies halfway through the team's fault-free arrival time");
  cmd->add_option("--perception-loss", a.perception_loss,
                  "Each perception sample is lost with this probability (the robot stays)")
      ->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--seed", a.seed, "Seed of the perception loss")->capture_default_str();
  cmd->add_option("--svg", a.svg, "Write an animated SVG of the executed paths here");
  cmd->add_option("--paths", a.paths, "Write the executed paths here (JSON: robot id -> cells)");
  return cmd;
}

namespace {

void writePictures(const Scenario& s, const team::TeamSimResult& r, const TeamsArgs& a) {
  if (!a.paths.empty()) {
    nlohmann::json paths = nlohmann::json::object();
    for (std::size_t i = 0; i < r.robots.size(); ++i)
      paths[std::to_string(r.robots[i])] = r.paths[i];
    std::ofstream(a.paths) << paths.dump() << "\n";
  }
  if (a.svg.empty()) return;
  Instance instance{s.grid, {}};
  for (std::size_t i = 0; i < r.robots.size(); ++i) {
    const RobotSpec& robot = s.robots[static_cast<std::size_t>(s.indexOf(r.robots[i]))];
    instance.agents.push_back({robot.id, s.grid.cellOf(robot.start), s.grid.cellOf(robot.goal)});
  }
  SvgOptions options;
  options.title =
      s.name + ": teams without communication (leaders ringed, squares: where each ends)";
  team::styleTeams(s, r.robots, options, r.traces);
  std::ofstream(a.svg) << renderSvg(instance, r.paths, options);
}

}  // namespace

int runTeams(const TeamsArgs& a) {
  const Scenario s = loadScenario(a.scenario);
  if (s.teams.empty()) throw InputError(a.scenario + ": no teams section");
  if (const auto planners = s.planningRobotIds(); !planners.empty())
    throw InputError(a.scenario + ": robot " + std::to_string(planners.front()) +
                     " is in no team; planning robots run as processes only (mrp-run)");
  team::TeamSimOptions options;
  options.perception_loss = a.perception_loss;
  options.seed = a.seed;
  for (const std::string& text : a.kills) {
    const KillFault k = parseKill(text, s);
    options.kills[k.robot] = k.tick;
  }
  // Each leader alone: the reference for the team's arrival.
  std::vector<int> alone;
  for (const TeamSpec& t : s.teams) {
    team::TeamSimOptions solo;
    solo.only = {t.leader};
    alone.push_back(team::simulateTeams(s, solo).teams[alone.size()].arrival_tick);
  }
  if (a.kill_leaders_halfway) {
    // Halfway through the team's own way there with the other faults (all of it if it does not
    // arrive).
    const team::TeamSimResult whole = team::simulateTeams(s, options);
    for (std::size_t t = 0; t < s.teams.size(); ++t) {
      const int arrival =
          whole.teams[t].arrival_tick >= 0 ? whole.teams[t].arrival_tick : whole.ticks;
      options.kills[s.teams[t].leader] = std::max(1, arrival / 2);
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  const team::TeamSimResult r = team::simulateTeams(s, options);
  const double runtime =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  bool ok = r.collisions == 0 && r.errors.empty();
  for (std::size_t t = 0; t < s.teams.size(); ++t) {
    const team::TeamFigures& f = r.teams[t];
    ok = ok && f.arrived + f.cut_off == f.alive;
    const auto killed = options.kills.find(f.leader);
    nlohmann::json line = team::toJson(s, t, f);
    line["scenario"] = s.name;
    line["leader_alone_tick"] = alone[t];
    line["arrival_ratio"] = alone[t] > 0 && f.arrival_tick >= 0
                                ? nlohmann::json(static_cast<double>(f.arrival_tick) / alone[t])
                                : nlohmann::json(nullptr);
    line["leader_killed_at"] =
        killed == options.kills.end() ? nlohmann::json(nullptr) : nlohmann::json(killed->second);
    line["perception_loss"] = a.perception_loss;
    line["collisions"] = r.collisions;
    line["ticks"] = r.ticks;
    line["runtime_s"] = runtime;
    std::cout << line.dump() << std::endl;
  }
  if (!a.svg.empty() || !a.paths.empty()) writePictures(s, r, a);
  for (const std::string& e : r.errors)
    std::cerr << "mrp-bench teams: " << e << "\n";
  return ok ? 0 : 1;
}

}  // namespace mrp::bench
