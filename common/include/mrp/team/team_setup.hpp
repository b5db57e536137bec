// A team scenario's robots as team members (docs/teams.md): the teams, with a team of one for
// every robot in none, and what each member knows from the scenario.
#pragma once

#include <vector>

#include "mrp/scenario.hpp"
#include "mrp/team/member.hpp"

namespace mrp::team {

/// The scenario's teams, then a team of one (a leader alone) for each robot in none.
std::vector<TeamSpec> allTeams(const Scenario& s);
/// The team of robot `id` among `teams` (throws std::invalid_argument for none).
const TeamSpec& teamOf(const std::vector<TeamSpec>& teams, RobotId id);
/// What robot `id` of `team` knows: its line, route, goals, slot and sensor.
MemberSetup memberSetupOf(const Scenario& s, const TeamSpec& team, RobotId id);

}  // namespace mrp::team
