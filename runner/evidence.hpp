// What a run left behind, read from its log folder (trajectory logs, summaries, task logs) and
// the runner's last view of the fleet: the evidence mrp::judgeRun decides on.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "mrp/explore/exploration_verdict.hpp"
#include "mrp/run_verdict.hpp"
#include "mrp/start_gate.hpp"
#include "watch.hpp"

namespace mrp::runner {

/// The executed paths, per robot of the scenario, from tick 0 to the last tick any log holds
/// (at least `final_tick`). The logs are the ground truth.
std::vector<Path> readExecutedPaths(const Scenario& scenario, const std::filesystem::path& log_dir,
                                    int final_tick);

/// Each agent's summary, written when it leaves (null for a robot killed before that).
using Summaries = std::map<RobotId, nlohmann::json>;
Summaries readSummaries(const Scenario& scenario, const std::filesystem::path& log_dir);

RunEvidence gatherEvidence(const std::filesystem::path& log_dir, std::vector<Path> executed,
                           const FleetPeers& peers, const Summaries& summaries,
                           const StartOutcome& start, const ExecutionOutcome& execution);

/// An exploration run's evidence: each survivor's belief and the ticks it first knew each cell
/// (its summary), where it ended, where any survivor believes the dead may be. A survivor whose
/// summary holds no readable belief counts as knowing nothing.
explore::ExplorationEvidence gatherExplorationEvidence(const Scenario& scenario,
                                                       const Summaries& summaries,
                                                       const std::vector<Path>& executed,
                                                       const ExecutionOutcome& execution);

}  // namespace mrp::runner
