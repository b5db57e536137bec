// The scenario's teams section (docs/scenario-format.md, "teams"). Internal to scenario.cpp.
#pragma once

#include <vector>

#include "mrp/scenario.hpp"
#include "scenario_reader.hpp"

namespace mrp::scenario_yaml {

/// Reads `teams`, checks them against `robots`, and gives each member that has no goal of its
/// own (`has_goal`) its slot at the leader's goal, as the leader arrives along its route (or
/// the nearest free cell no other robot ends in). A robot in no team needs a goal unless
/// `planners_may_park` (a scenario with tasks: it parks where it starts).
std::vector<TeamSpec> readTeams(const Reader& r, const Value& v, const Grid& grid,
                                std::vector<RobotSpec>& robots, const std::vector<bool>& has_goal,
                                bool planners_may_park);

}  // namespace mrp::scenario_yaml
