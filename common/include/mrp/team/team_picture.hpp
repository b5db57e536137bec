// How a team run is drawn (mrp-bench teams and mrp-run alike): one colour per team, its
// leader ringed; a planning robot beside the teams in a colour of its own, not ringed.
#pragma once

#include <vector>

#include "mrp/scenario.hpp"
#include "mrp/svg_writer.hpp"
#include "mrp/team/team_figures.hpp"

namespace mrp::team {

/// Colours and rings for `robots` (ids of `s`, in the order they are drawn), and the members'
/// formation slots from what the run left (`traces` of the team robots; none: no slots).
void styleTeams(const Scenario& s, const std::vector<RobotId>& robots, SvgOptions& options,
                const std::vector<TeamTrace>& traces = {});

}  // namespace mrp::team
