// Watching a team run (docs/teams.md): the robots plan nothing, so the start gate opens once
// every robot's state was heard; during the run the runner is their world model (Monitor), and
// a robot it kills leaves its body where its log ends.
#pragma once

#include "evidence.hpp"
#include "launcher.hpp"
#include "monitor.hpp"
#include "mrp/team/team_figures.hpp"
#include "run_options.hpp"
#include "watch.hpp"

namespace mrp::runner {

/// Where killed robot `id` stays: the last cell of its log (its start before any).
Cell bodyOf(const ResolvedRun& run, RobotId id);

/// Every robot's state heard, each at least once.
bool everyRobotHeard(const FleetPeers& peers, const std::vector<RobotId>& robots);
/// A team run may start: every robot heard, and none still planning (with communication on,
/// each team's leader plans its route first: mrp/team/leader_route.hpp).
bool teamsReadyToStart(const FleetPeers& peers, const std::vector<RobotId>& robots);

/// Publishes GO and watches until every live robot arrived (or is cut off by the dead) for two
/// ticks, nothing moved for 80 ticks, the tick limit (mrp::team::teamTickLimit, or --max-ticks),
/// or an interrupt.
ExecutionOutcome executeTeams(const ResolvedRun& run, Monitor& monitor, Launcher& launcher,
                              const Progress& progress);

/// What each team robot of a run left, for its figures (mrp::team::teamFigures): the executed
/// paths (the logs), the kills and each robot's summary (where it ends, beside its slot, paced).
/// Planning robots have no trace.
std::vector<team::TeamTrace> teamTracesOf(const ResolvedRun& run, const std::vector<Path>& executed,
                                          const ExecutionOutcome& execution,
                                          const Summaries& summaries);

/// A run with teams succeeds when mrp::judgeRun says so of its planning robots (and of the
/// collisions of all), every live robot of every team is where it ends (beside its slot
/// counts) or cut off by the dead, and watching did not stop early: `verdict` (judgeRun's) is
/// changed to say so, with the team robots' outcomes from `traces`.
void judgeTeams(const std::vector<team::TeamFigures>& figures,
                const std::vector<team::TeamTrace>& traces, const StartOutcome& start,
                const ExecutionOutcome& execution, RunVerdict& verdict);

}  // namespace mrp::runner
