#include "mrp/team/team_picture.hpp"

namespace mrp::team {

void styleTeams(const Scenario& s, const std::vector<RobotId>& robots, SvgOptions& options,
                const std::vector<TeamTrace>& traces) {
  options.slots = traces.empty() ? decltype(options.slots){} : slotTracks(s, traces);
  options.colour_group.clear();
  options.ringed.clear();
  for (const RobotId id : robots) {
    const TeamSpec* team = s.teamOf(id);
    const auto t = team == nullptr ? s.teams.size() + static_cast<std::size_t>(s.indexOf(id))
                                   : static_cast<std::size_t>(team - s.teams.data());
    options.colour_group.push_back(t);
    options.ringed.push_back(team == nullptr || team->leader == id);
  }
}

}  // namespace mrp::team
