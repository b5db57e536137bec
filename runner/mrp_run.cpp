// mrp-run: launches one robot_agent process per robot of a scenario, lets them coordinate over
// DDS, watches them, and checks the executed trajectories with the independent validator. The
// run is a pipeline: settings resolved once (run_options), processes launched (launcher),
// watched (watch, monitor), judged (mrp::judgeRun on the evidence) and reported (report).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "evidence.hpp"
#include "launcher.hpp"
#include "monitor.hpp"
#include "mrp/guarded_main.hpp"
#include "mrp/log_level_option.hpp"
#include "mrp/parse_command_line.hpp"
#include "mrp/run_verdict.hpp"
#include "report.hpp"
#include "run_options.hpp"
#include "team_watch.hpp"
#include "watch.hpp"

namespace {

namespace fs = std::filesystem;
using namespace mrp::runner;

int run(const RunOptions& opt) {
  const DomainLock domain(opt.domain);
  const fs::path log_dir =
      opt.log_dir.empty() ? fs::temp_directory_path() / ("mrp-run-" + std::to_string(::getpid()))
                          : fs::path(opt.log_dir);
  const ResolvedRun run = resolveRun(opt, domain.domain(), log_dir);
  // Test hosts outlive every process of the run: they go last.
  std::optional<TestHosts> hosts;
  if (run.settings.network.hosts == mrp::Hosts::Netns)
    hosts.emplace(HostPlan{domain.domain(), run.scenario.robotIds()});
  Launcher launcher(run, opt.agent_exe, opt.watch_only);
  if (hosts) {
    launcher.useHosts(*hosts);
    // Before the monitor's participant makes its sockets and threads.
    TestHosts::enter(hosts->plan().namespaceOf(HostRole::Runner));
  }
  if (opt.start_discovery_server) launcher.launchDiscoveryServer();
  Monitor monitor(run);
  catchInterrupts();
  const Progress progress(opt.quiet);
  progress.show("network: " + run.settings.network.describe(), true);
  awaitDiscoveryServers(run, monitor);

  const StartOutcome start = awaitStart(run, opt, monitor, launcher, progress);
  // Memory of every agent at the moment the fleet is planned (discovery done, plans held).
  const nlohmann::json memory =
      start.failure.empty() ? launcher.agentMemory() : nlohmann::json::object();
  const bool teams = !run.scenario.teams.empty();
  // Planning robots beside the teams: the fleet's watch, which also serves the teams' views.
  const bool only_teams = teams && run.scenario.planningRobotIds().empty();
  ExecutionOutcome execution;
  if (start.failure.empty())
    execution = only_teams ? executeTeams(run, monitor, launcher, progress)
                           : execute(run, monitor, launcher, progress);
  const std::string& stopped_by = start.failure.empty() ? execution.failure : start.failure;
  progress.show(stopped_by.empty()
                    ? "all robots arrived at tick " + std::to_string(execution.final_tick)
                    : "stopping: " + stopped_by,
                true);
  const int foreign_participants = monitor.foreignParticipants();
  monitor.stop();
  launcher.stopAll(interrupted() ? 1.0 : 5.0);

  RunRecord record{run,
                   start,
                   execution,
                   memory,
                   monitor.peers(),
                   readSummaries(run.scenario, run.settings.log_dir),
                   readExecutedPaths(run.scenario, run.settings.log_dir, execution.final_tick),
                   {},
                   monitor.rejected(),
                   launcher.coordinatorKilled(),
                   launcher.coordinatorOutput(),
                   std::nullopt,
                   {},
                   monitor.perceptionCounts(),
                   {},
                   launcher.networkFaults(),
                   foreign_participants};
  record.verdict =
      mrp::judgeRun(run.scenario, gatherEvidence(run.settings.log_dir, record.executed,
                                                 record.peers, record.summaries, start, execution));
  if (teams) {
    record.team_traces = teamTracesOf(run, record.executed, execution, record.summaries);
    record.teams = mrp::team::teamFigures(run.scenario, record.team_traces);
    judgeTeams(record.teams, record.team_traces, start, execution, record.verdict);
  }
  if (run.scenario.explore.enabled) {
    record.exploration = mrp::explore::judgeExploration(
        run.scenario.grid,
        gatherExplorationEvidence(run.scenario, record.summaries, record.executed, execution));
    if (!record.exploration->ok) {
      record.verdict.success = false;
      if (record.verdict.failure.empty())
        record.verdict.failure = "a survivor's map is wrong or incomplete";
    }
  }
  const nlohmann::json report = reportJson(record);
  if (!opt.report_file.empty()) {
    std::ofstream out(opt.report_file);
    if (!(out << report.dump(2) << "\n")) throw mrp::InputError(opt.report_file + ": cannot write");
  }
  if (!opt.svg_file.empty()) writeSvg(record, opt.svg_file);
  printSummary(std::cout, record, report, opt);
  if (interrupted()) return 130;
  return record.verdict.success ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run a scenario with one robot_agent process per robot and check what they did"};
  mrp::addLogLevelOption(app, "mrp-run");
  RunOptions opt;
  addRunOptions(app, opt);
  if (const auto code = mrp::parseCommandLine(app, argc, argv)) return *code;
  return mrp::guardedMain([&] { return run(opt); });
}
