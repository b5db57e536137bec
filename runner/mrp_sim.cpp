// mrp-sim: runs a scenario's fleet in one process: the agent cores the robot_agent processes
// run, over a simulated network (delay, loss, partitions, kills) on a virtual clock, checked by
// the validator. The fleet's protocol at sizes one host cannot run as processes.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>

#include "mrp/guarded_main.hpp"
#include "mrp/input_error.hpp"
#include "mrp/partition.hpp"
#include "mrp/scenario.hpp"
#include "mrp/sim/fleet_sim.hpp"
#include "mrp/svg_writer.hpp"

namespace {

struct Options {
  std::string scenario_file;
  std::size_t agents = 0;
  std::uint64_t seed = 1;
  double loss = 0.0;
  std::vector<std::string> kills;
  std::string kill_random;
  std::vector<std::string> partitions;
  double min_delay_ms = 0.2;
  double max_delay_ms = 3.0;
  int max_ticks = 0;
  int step_ms = 0;
  std::string report_file;
  std::string svg_file;
  bool quiet = false;
};

std::map<mrp::RobotId, int> killSchedule(const mrp::Scenario& scenario, const Options& opt) {
  std::map<mrp::RobotId, int> kills;
  for (const auto& k : scenario.faults.kills)
    kills[k.robot] = k.tick;
  std::vector<mrp::RandomKillFault> random = scenario.faults.random_kills;
  if (!opt.kill_random.empty()) {
    mrp::RandomKillFault f;
    if (std::sscanf(opt.kill_random.c_str(), "%d:%d:%d", &f.count, &f.from_tick, &f.to_tick) != 3 ||
        f.count < 0 || f.from_tick < 0 || f.to_tick < f.from_tick ||
        f.count > static_cast<int>(scenario.robots.size())) {
      throw mrp::InputError(
          "--kill-random: expected COUNT:FROM_TICK:TO_TICK with COUNT at most "
          "the number of robots, got '" +
          opt.kill_random + "'");
    }
    random.push_back(f);
  }
  for (const auto& text : opt.kills) {
    unsigned id = 0;
    int tick = 0;
    if (std::sscanf(text.c_str(), "%u:%d", &id, &tick) != 2 || tick < 0 || scenario.indexOf(id) < 0)
      throw mrp::InputError("--kill: expected ROBOT_ID:TICK with a robot of the scenario, got '" +
                            text + "'");
    kills[id] = tick;
  }
  std::mt19937_64 rng(opt.seed);
  for (const auto& f : random) {
    std::vector<mrp::RobotId> candidates;
    for (const auto& r : scenario.robots)
      if (!kills.count(r.id)) candidates.push_back(r.id);
    std::shuffle(candidates.begin(), candidates.end(), rng);
    std::uniform_int_distribution<int> tick(f.from_tick, f.to_tick);
    for (int i = 0; i < f.count && i < static_cast<int>(candidates.size()); ++i)
      kills[candidates[static_cast<std::size_t>(i)]] = tick(rng);
  }
  return kills;
}

int run(const Options& opt) {
  mrp::Scenario scenario = mrp::loadScenario(opt.scenario_file);
  scenario.keepFirstRobots(opt.agents);
  if (opt.step_ms > 0) scenario.step_ms = opt.step_ms;
  mrp::sim::SimOptions o;
  o.network.seed = opt.seed;
  o.network.loss = opt.loss;
  for (const auto& f : scenario.faults.losses) {
    if (f.robots.empty()) o.network.loss = std::max(o.network.loss, f.probability);
    for (const mrp::RobotId id : f.robots)
      o.robot_loss[id] = f.probability;
  }
  o.network.min_delay =
      std::chrono::microseconds(static_cast<std::int64_t>(opt.min_delay_ms * 1000));
  o.network.max_delay =
      std::chrono::microseconds(static_cast<std::int64_t>(opt.max_delay_ms * 1000));
  if (o.network.max_delay < o.network.min_delay)
    throw mrp::InputError("--delay-ms: the largest delay is smaller than the smallest");
  o.network.repair = std::chrono::milliseconds(std::max(50, scenario.step_ms));
  o.kills = killSchedule(scenario, opt);
  for (const std::string& text : opt.partitions)
    o.partitions.push_back(mrp::parsePartition(text, scenario));
  o.max_ticks = opt.max_ticks;
  if (!opt.quiet)
    std::cerr << "simulating " << scenario.robots.size() << " robots of " << scenario.name
              << " (seed " << opt.seed << ")\n";
  const mrp::sim::SimResult r = mrp::sim::simulateFleet(scenario, o);
  const nlohmann::json report = r.toJson(scenario);
  if (!opt.report_file.empty()) {
    std::ofstream out(opt.report_file);
    if (!out) throw mrp::InputError(opt.report_file + ": cannot write");
    out << report.dump(2) << "\n";
  }
  if (!opt.svg_file.empty()) {
    mrp::SvgOptions svg;
    svg.title = scenario.name + " (simulated): " + std::to_string(scenario.robots.size()) +
                " robots, collisions " + std::to_string(r.conflicts.size());
    const mrp::Instance instance = scenario.instance();
    std::vector<mrp::Path> drawn = r.executed;
    for (std::size_t i = 0; i < drawn.size(); ++i)
      for (auto& c : drawn[i])
        if (c == mrp::kNoCell) c = instance.agents[i].start;
    std::ofstream out(opt.svg_file);
    if (!out) throw mrp::InputError(opt.svg_file + ": cannot write");
    out << mrp::renderSvg(instance, drawn, svg);
  }
  std::cout << "scenario " << scenario.name << ": " << scenario.robots.size()
            << " simulated robots, seed " << opt.seed << "\n"
            << "start    acknowledged plans after " << r.planned_s << " s (virtual)\n"
            << "result   " << r.arrived << "/" << scenario.robots.size() << " arrived, killed "
            << r.killed << ", collisions " << r.conflicts.size() << ", sum of costs "
            << r.sum_of_costs << " (planned " << r.planned_sum_of_costs << "), makespan "
            << r.makespan << "\n"
            << "network  " << r.network.sent << " samples, " << r.network.deliveries
            << " deliveries, " << r.network.lost << " transmissions lost, " << r.network.cut
            << " cut\n"
            << "cost     planning " << r.planning_time_s << " s, wall " << r.wall_s << " s\n";
  if (!scenario.tasks.empty())
    std::cout << "tasks    " << r.tasks_done << "/" << scenario.tasks.size() << " done, done twice "
              << r.tasks_doubled << "\n";
  if (!r.failure.empty()) std::cout << "failure  " << r.failure << "\n";
  return r.success ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Simulate a scenario's fleet in one process (the agents' cores over a simulated network)"};
  Options opt;
  app.add_option("scenario", opt.scenario_file, "Scenario YAML file")->required();
  app.add_option("--agents", opt.agents, "Use only the first N robots")->check(CLI::PositiveNumber);
  app.add_option("--seed", opt.seed, "Seed of delays, loss and random kills")
      ->capture_default_str();
  app.add_option("--loss", opt.loss, "Each transmission of a sample is lost with this probability")
      ->check(CLI::Range(0.0, 0.9));
  app.add_option("--kill", opt.kills, "Kill robot ID when tick TICK starts (ID:TICK, repeatable)");
  app.add_option("--kill-random", opt.kill_random,
                 "Kill COUNT random robots at ticks in [FROM, TO]");
  app.add_option("--partition", opt.partitions,
                 "Robots in different groups cannot hear each other from tick FROM to TO "
                 "(GROUP/GROUP[/...]:FROM:TO, GROUP = id,id,...; repeatable)");
  app.add_option("--min-delay-ms", opt.min_delay_ms, "Smallest one-way delay")
      ->check(CLI::Range(0.0, 10000.0))
      ->capture_default_str();
  app.add_option("--max-delay-ms", opt.max_delay_ms, "Largest one-way delay")
      ->check(CLI::Range(0.0, 10000.0))
      ->capture_default_str();
  app.add_option("--step-ms", opt.step_ms, "Tick length (default: the scenario's)")
      ->check(CLI::Range(10, 60000));
  app.add_option("--max-ticks", opt.max_ticks, "Tick limit (default: derived from the plans)")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--report", opt.report_file, "Write the JSON report here");
  app.add_option("--svg", opt.svg_file, "Write an animated SVG of the executed paths here");
  app.add_flag("--quiet", opt.quiet, "No progress output");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return mrp::guardedMain([&] { return run(opt); });
}
