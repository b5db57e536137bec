// Teams in one process (docs/teams.md, "Figures"): every robot of a team scenario is a
// TeamMember (a robot in no team leads itself), a world model plays their sensors from the true
// positions, and each tick every live robot makes its move at once. Nothing is communicated.
// The executed paths are checked with the validator; the figures are the issue's: arrival,
// formation error, members that lost sight of their team.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "mrp/path.hpp"
#include "mrp/scenario.hpp"
#include "mrp/team/team_figures.hpp"

namespace mrp::team {

struct TeamSimOptions {
  std::map<RobotId, int> kills;  // robot -> tick at whose start it dies (0: before its first move)
  /// Each perception sample is lost with this probability (the robot then stays that tick).
  double perception_loss = 0.0;
  std::uint64_t seed = 1;
  int max_ticks = 0;  // 0: derived from the routes
  /// Robots to run (the others are left out of the world); empty: all.
  std::vector<RobotId> only;
};

struct TeamSimResult {
  std::vector<RobotId> robots;     // in the scenario's order (those run)
  std::vector<Path> paths;         // executed, one cell per tick from tick 0
  std::vector<TeamFigures> teams;  // the scenario's teams, then one per robot in no team
  std::vector<TeamTrace> traces;   // what each robot run left, in `robots` order
  int ticks = 0;
  std::vector<std::string> errors;  // the validator's: illegal moves, collisions (must be none)
  std::size_t collisions = 0;
  bool all_arrived = false;
};

/// Ticks a team run may take: generous for the longest route, with room for pacing and
/// succession.
int teamTickLimit(const Scenario& scenario);

TeamSimResult simulateTeams(const Scenario& scenario, const TeamSimOptions& options);

}  // namespace mrp::team
