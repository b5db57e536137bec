// robot_agent: one process per robot. Plans its own path against the reservations of
// higher-priority robots received over DDS, and executes it precedence-safe on the tick clock.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdlib>
#include <functional>
#include <iostream>

#include "agent.hpp"
#include "mrp/guarded_main.hpp"
#include "mrp/input_error.hpp"
#include "mrp/log_level_option.hpp"
#include "mrp/parse_command_line.hpp"
#include "mrp/run_source_option.hpp"
#include "team_agent.hpp"

namespace {

std::function<void()> g_stop;

void onSignal(int) {
  if (g_stop) g_stop();
}

/// Runs the agent and leaves the process while it is still alive, without tearing DDS down:
/// Fast DDS 2.9 trips its own assertions when many participants are deleted at once
/// (PDP.cpp:1140, check_remote_participant_liveliness: 9 to 14 of 100 agents aborted when
/// mrp-run stopped them together), and peers still running would see ours vanish at once and
/// take us for dead. The trajectory log, the task log and the summary are written and flushed
/// by now, and the sockets close with the process.
template <class Agent>
[[noreturn]] void runAndLeave(Agent& agent) {
  g_stop = [&agent] { agent.stop(); };
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  const int code = agent.run();
  std::cout.flush();
  std::cerr.flush();
  std::_Exit(code);
}

/// The agent's configuration from the run's settings, as every process of the run sees them.
mrp::agent::AgentConfig configFor(const mrp::Run& run, mrp::RobotId robot) {
  const mrp::RunSettings& s = run.settings;
  const mrp::RobotSettings& own = s.robot(robot);
  mrp::agent::AgentConfig config;
  config.scenario = run.scenario;
  config.robot = robot;
  config.domain = s.domain;
  config.log_dir = s.log_dir;
  config.patience_ticks = s.patience_ticks;
  config.join_late = own.join_late;
  config.loss = own.loss;
  config.loss_seed = own.loss_seed;
  config.link_loss = s.link_loss;
  config.coordinated = s.coordinator.enabled;
  config.coordinator_wait_ms = s.coordinator.wait_ms;
  config.stuck_links = own.stuck_links;
  config.comm_off = s.comm_off;
  config.network = s.network;
  return config;
}

int run(int argc, char** argv) {
  CLI::App app{"mrp robot agent: plans and executes one robot's path, coordinating over DDS"};
  mrp::RunSource source;
  source.by_hand.log_dir = ".";
  mrp::RobotId robot = 0;
  std::uint64_t epoch_ms = 0;
  int max_ticks = 0;
  auto* run_option = mrp::addRunSourceOptions(app, source);
  app.add_option("--robot", robot, "This robot's id in the scenario")->required();
  mrp::addLogLevelOption(app, "robot");
  app.add_option("--log-dir", source.by_hand.log_dir,
                 "Where the trajectory log and summary go (with --scenario)")
      ->capture_default_str()
      ->excludes(run_option);
  app.add_option("--epoch", epoch_ms,
                 "Start of tick 0 in ms since the Unix epoch (default: wait for the runner's GO)");
  app.add_option("--max-ticks", max_ticks, "Exit after this tick (0: on STOP only)")
      ->check(CLI::NonNegativeNumber);
  if (const auto code = mrp::parseCommandLine(app, argc, argv)) return *code;
  mrp::initLogging("robot-" + std::to_string(robot), spdlog::get_level());
  mrp::agent::AgentConfig config = configFor(source.load(), robot);
  if (epoch_ms > 0) config.epoch_ms = epoch_ms;
  config.max_ticks = max_ticks;
  if (config.scenario.teamOf(robot) == nullptr) {
    mrp::agent::RobotAgent agent(std::move(config));  // plans, also beside teams
    runAndLeave(agent);
  }
  mrp::agent::TeamAgent agent(std::move(config));  // moves by what it sees (docs/teams.md)
  runAndLeave(agent);
}

}  // namespace

int main(int argc, char** argv) {
  return mrp::guardedMain([&] { return run(argc, argv); });
}
