// mrp-sim: runs a scenario's fleet in one process: the agent cores the robot_agent processes
// run, over a simulated network (delay, loss, partitions, kills) on a virtual clock, checked by
// the validator. The fleet's protocol at sizes one host cannot run as processes.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "mrp/explore/exploration_verdict.hpp"
#include "mrp/guarded_main.hpp"
#include "mrp/input_error.hpp"
#include "mrp/log_level_option.hpp"
#include "mrp/parse_command_line.hpp"
#include "mrp/scenario.hpp"
#include "mrp/sim/fleet_sim.hpp"
#include "mrp/svg_writer.hpp"
#include "run_options.hpp"

namespace {

struct Options {
  /// The run, resolved as mrp-run resolves it (the same flags mean the same).
  mrp::runner::RunOptions run;
  double min_delay_ms = 0.2;
  double max_delay_ms = 3.0;
  double discovery_ms = 1000.0;
};

/// The simulator's settings of a run as mrp-run resolves it.
mrp::sim::SimOptions simOptions(const mrp::runner::ResolvedRun& run, const Options& opt) {
  mrp::sim::SimOptions o;
  o.network.seed = run.settings.seed;
  for (const mrp::RobotSettings& r : run.settings.robots)
    if (r.loss > 0.0) o.robot_loss[r.id] = r.loss;
  o.network.min_delay =
      std::chrono::microseconds(static_cast<std::int64_t>(opt.min_delay_ms * 1000));
  o.network.max_delay =
      std::chrono::microseconds(static_cast<std::int64_t>(opt.max_delay_ms * 1000));
  if (o.network.max_delay < o.network.min_delay)
    throw mrp::InputError("--max-delay-ms: smaller than --min-delay-ms");
  o.network.discovery =
      std::chrono::microseconds(static_cast<std::int64_t>(opt.discovery_ms * 1000));
  // The agents' heartbeat period (mrp/dds/participant.hpp).
  o.network.repair = std::chrono::milliseconds(std::max(50, run.settings.step_ms));
  o.kills = run.kills;
  o.patience_ticks = run.settings.patience_ticks;
  o.max_ticks = run.settings.max_ticks;
  return o;  // partitions: in the scenario already (applyRunSettings)
}

int run(const Options& opt) {
  const mrp::runner::ResolvedRun resolved =
      mrp::runner::resolveRun(opt.run, 0, std::filesystem::temp_directory_path());
  const mrp::Scenario& scenario = resolved.scenario;
  if (!scenario.teams.empty())
    throw mrp::InputError(scenario.file.string() +
                          ": mrp-sim simulates planning robots; teams run in one process with "
                          "mrp-bench teams, as processes with mrp-run");
  mrp::sim::SimOptions o = simOptions(resolved, opt);
  if (!opt.run.quiet) {
    o.progress = [](const mrp::sim::SimProgress& p) {
      std::cerr << std::fixed << std::setprecision(1) << "  " << p.wall_s << " s: virtual "
                << p.virtual_s << " s, "
                << (p.tick < 0 ? std::string("planning") : "tick " + std::to_string(p.tick))
                << ", arrived " << p.arrived << "/" << p.robots << ", deliveries " << p.deliveries
                << "\n";
    };
    std::cerr << "simulating " << scenario.robots.size() << " robots of " << scenario.name
              << " (seed " << o.network.seed << ")\n";
  }
  const mrp::sim::SimResult r = mrp::sim::simulateFleet(scenario, o);
  const nlohmann::json report = r.toJson(scenario);
  if (!opt.run.report_file.empty()) {
    std::ofstream out(opt.run.report_file);
    if (!out) throw mrp::InputError(opt.run.report_file + ": cannot write");
    out << report.dump(2) << "\n";
  }
  if (!opt.run.svg_file.empty()) {
    mrp::SvgOptions svg;
    svg.title = scenario.name + " (simulated): " + std::to_string(scenario.robots.size()) +
                " robots, collisions " + std::to_string(r.verdict.conflicts.size());
    const mrp::Instance instance = scenario.instance();
    if (scenario.explore.enabled) {
      std::vector<nlohmann::json> summaries;
      for (const auto& robot : r.robots)
        summaries.push_back(robot.summary);
      svg.revealed_at =
          mrp::explore::revealedAt(summaries, scenario.grid.width(), scenario.grid.height());
    }
    std::vector<mrp::Path> drawn = r.executed;
    for (std::size_t i = 0; i < drawn.size(); ++i)
      for (auto& c : drawn[i])
        if (c == mrp::kNoCell) c = instance.agents[i].start;
    std::ofstream out(opt.run.svg_file);
    if (!out) throw mrp::InputError(opt.run.svg_file + ": cannot write");
    out << mrp::renderSvg(instance, drawn, svg);
  }
  std::cout << "scenario " << scenario.name << ": " << scenario.robots.size()
            << " simulated robots, seed " << o.network.seed << "\n"
            << "start    acknowledged plans after " << r.planned_s << " s (virtual)\n"
            << "result   " << r.verdict.arrived << "/" << scenario.robots.size()
            << " arrived, killed " << r.verdict.killed << ", goal unreachable "
            << r.verdict.goal_unreachable << ", collisions " << r.verdict.conflicts.size()
            << ", sum of costs " << r.verdict.sum_of_costs << " (planned " << r.planned_sum_of_costs
            << "), makespan " << r.verdict.makespan << "\n"
            << "network  " << r.network.sent << " samples, " << r.network.deliveries
            << " deliveries, " << r.network.lost << " transmissions lost, " << r.network.cut
            << " cut\n"
            << "cost     planning " << r.planning_time_s << " s, wall " << r.wall_s << " s\n";
  if (!scenario.tasks.empty())
    std::cout << "tasks    " << r.verdict.tasks_done << "/" << scenario.tasks.size()
              << " done, lost " << r.verdict.tasks_lost << ", done twice "
              << r.verdict.tasks_doubled << ", made impossible by dead robots "
              << r.verdict.tasks_impossible.size() << "\n";
  if (!r.exploration.is_null())
    std::cout << mrp::explore::explorationConsoleLines(r.exploration, r.exploration_ok);
  if (!r.verdict.failure.empty()) std::cout << "failure  " << r.verdict.failure << "\n";
  return r.success() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Simulate a scenario's fleet in one process: the agents' cores over a simulated "
      "network, on a virtual clock"};
  Options opt;
  mrp::runner::RunOptions& r = opt.run;
  app.add_option("scenario", r.scenario_file, "Scenario YAML file")->required();
  app.add_option("--agents", r.agents, "Use only the first N robots")->check(CLI::Range(1, 100000));
  app.add_option("--step-ms", r.step_ms, "Tick length (default: the scenario's)")
      ->check(CLI::Range(10, 60000));
  app.add_option("--seed", r.seed,
                 "Seed of delays, loss and random kills (default: the scenario's)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--loss", r.loss, "Each transmission of a sample is lost with this probability")
      ->check(CLI::Range(0.0, 0.9));
  app.add_option("--kill", r.kills, "Kill robot ID when tick TICK starts (ID:TICK, repeatable)");
  app.add_option("--kill-random", r.kill_random,
                 "Kill COUNT random robots (seeded) at ticks in [FROM, TO] (COUNT:FROM:TO)");
  app.add_option("--partition", r.partitions,
                 "Robots in different groups cannot hear each other from tick FROM to TO "
                 "(GROUP/GROUP[/...]:FROM:TO, GROUP = id,id,...; repeatable)");
  app.add_option("--max-ticks", r.max_ticks, "Tick limit (default: derived from the plans)")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--min-delay-ms", opt.min_delay_ms, "Smallest one-way delay of a sample")
      ->check(CLI::Range(0.0, 10000.0))
      ->capture_default_str();
  app.add_option("--max-delay-ms", opt.max_delay_ms, "Largest one-way delay of a sample")
      ->check(CLI::Range(0.0, 10000.0))
      ->capture_default_str();
  app.add_option("--discovery-ms", opt.discovery_ms,
                 "Each pair of processes hears nothing of each other until a time drawn in "
                 "[0, this] after the later one started (DDS discovery)")
      ->check(CLI::Range(0.0, 60000.0))
      ->capture_default_str();
  app.add_option("--report", r.report_file, "Write the JSON report here");
  app.add_option("--svg", r.svg_file, "Write an animated SVG of the executed paths here");
  app.add_flag("--quiet", r.quiet, "No progress output");
  mrp::addLogLevelOption(app, "mrp-sim");
  if (const auto code = mrp::parseCommandLine(app, argc, argv)) return *code;
  return mrp::guardedMain([&] { return run(opt); });
}
