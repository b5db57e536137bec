// Reporting a run: the JSON report (its keys are read by the tests and tests/soak.py), the SVG
// of the executed paths, and the summary on the console.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

#include "evidence.hpp"
#include "mrp/run_verdict.hpp"
#include "mrp/team/team_figures.hpp"
#include "run_options.hpp"
#include "watch.hpp"

namespace mrp::runner {

/// Everything the report says of a run.
struct RunRecord {
  const ResolvedRun& run;
  StartOutcome start;
  ExecutionOutcome execution;
  nlohmann::json agent_memory;
  FleetPeers peers;  // the runner's last view of the fleet
  Summaries summaries;
  std::vector<Path> executed;
  RunVerdict verdict;
  std::int64_t runner_rejected_samples = 0;
  bool coordinator_killed = false;
  std::filesystem::path coordinator_output;
  /// Exploration runs: the survivors' beliefs against the true map.
  std::optional<explore::ExplorationVerdict> exploration;
  /// Team runs: the figures per team (the scenario's order), the world model's counts.
  std::vector<team::TeamFigures> teams;
  nlohmann::json perception;
  std::vector<team::TeamTrace> team_traces;  // in the scenario's order
  /// Test hosts: the kernel faults applied and each host's UDP counters (null otherwise).
  nlohmann::json test_hosts;
  /// Participants of other fleets the runner saw on the run's domain.
  int foreign_participants = 0;
};

nlohmann::json reportJson(const RunRecord& record);
void writeSvg(const RunRecord& record, const std::filesystem::path& file);
/// The lines a user reads after a run, from its report.
void printSummary(std::ostream& out, const RunRecord& record, const nlohmann::json& report,
                  const RunOptions& options);

}  // namespace mrp::runner
