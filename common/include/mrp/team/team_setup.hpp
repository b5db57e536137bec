// A team scenario's robots as team members (docs/teams.md): what each member knows from the
// scenario. A robot in no team is a planning robot, which shares the map with the teams.
#pragma once

#include <vector>

#include "mrp/scenario.hpp"
#include "mrp/team/member.hpp"

namespace mrp::team {

/// The team of robot `id` among `teams` (throws std::invalid_argument for none).
const TeamSpec& teamOf(const std::vector<TeamSpec>& teams, RobotId id);
/// What robot `id` of `team` knows: its line, route, goals, slot and sensor.
MemberSetup memberSetupOf(const Scenario& s, const TeamSpec& team, RobotId id);

}  // namespace mrp::team
