// robot_agent: one process per robot. Plans its own path against the reservations of
// higher-priority robots received over DDS, and executes it precedence-safe on the tick clock.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdlib>
#include <iostream>

#include "agent.hpp"
#include "mrp/guarded_main.hpp"
#include "mrp/input_error.hpp"
#include "mrp/partition.hpp"

namespace {

mrp::agent::RobotAgent* g_agent = nullptr;

void onSignal(int) {
  if (g_agent != nullptr) g_agent->stop();
}

int run(int argc, char** argv) {
  CLI::App app{"mrp robot agent: plans and executes one robot's path, coordinating over DDS"};
  std::string scenario_file;
  mrp::agent::AgentConfig config;
  std::uint64_t epoch_ms = 0;
  std::string log_dir = ".";
  app.add_option("--scenario", scenario_file, "Scenario YAML file")->required();
  app.add_option("--robot", config.robot, "This robot's id in the scenario")->required();
  app.add_option("--domain", config.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--epoch", epoch_ms,
                 "Start of tick 0 in ms since the Unix epoch (default: wait for the runner's GO)");
  app.add_option("--log-dir", log_dir, "Where the trajectory log and summary go")
      ->capture_default_str();
  app.add_option("--max-ticks", config.max_ticks, "Exit after this tick (0: on STOP only)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--patience", config.patience_ticks,
                 "Ticks blocked before replanning around the robots in the way")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  std::size_t fleet = 0;
  int step_ms = 0;
  app.add_option("--fleet", fleet, "Only the first N robots of the scenario take part")
      ->check(CLI::PositiveNumber);
  app.add_option("--step-ms", step_ms, "Tick length (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  app.add_option("--loss", config.loss, "Drop each outgoing RTPS message with this probability")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--link-loss", config.link_loss,
                 "Worst message loss of any robot in the run (lengthens the leases)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--loss-seed", config.loss_seed, "Seed of the message loss")
      ->capture_default_str();
  std::vector<std::string> partitions;
  app.add_option("--partition", partitions,
                 "Robots in different groups cannot hear each other from FROM to TO "
                 "(GROUP/GROUP[/...]:FROM:TO, GROUP = id,id,...; repeatable)");
  app.add_flag("--coordinated", config.coordinated,
               "Ask the coordinator for a plan first (also: the scenario's coordinator.enabled)");
  app.add_option("--coordinator-wait-ms", config.coordinator_wait_ms,
                 "How long to wait for the coordinator's plan before planning by ourselves")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_flag("--join-late", config.join_late,
               "Started after the others: enter the start cell only when it is safe");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  config.scenario = mrp::loadScenario(scenario_file);
  config.scenario.keepFirstRobots(fleet);
  if (step_ms > 0) config.scenario.step_ms = step_ms;
  if (config.scenario.coordinator.enabled) config.coordinated = true;
  if (config.scenario.indexOf(config.robot) < 0) {
    throw mrp::InputError(scenario_file + ": no robot with id " + std::to_string(config.robot));
  }
  for (const std::string& text : partitions)
    config.scenario.faults.partitions.push_back(mrp::parsePartition(text, config.scenario));
  if (epoch_ms > 0) config.epoch_ms = epoch_ms;
  config.log_dir = log_dir;
  mrp::agent::RobotAgent agent(std::move(config));
  g_agent = &agent;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  const int code = agent.run();
  g_agent = nullptr;
  // Leave without tearing DDS down: Fast DDS 2.9 trips its own assertions when many
  // participants are deleted at once (PDP.cpp:1140, check_remote_participant_liveliness: 9 to
  // 14 of 100 agents aborted when mrp-run stopped them together). The trajectory log, the task
  // log and the summary are written and flushed by now, and the sockets close with the process.
  std::cout.flush();
  std::cerr.flush();
  std::_Exit(code);
}

}  // namespace

int main(int argc, char** argv) {
  return mrp::guardedMain([&] { return run(argc, argv); });
}
