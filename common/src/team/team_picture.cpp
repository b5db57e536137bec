#include "mrp/team/team_picture.hpp"

#include <algorithm>

namespace mrp::team {

void styleTeams(const Scenario& s, const std::vector<RobotId>& robots, SvgOptions& options,
                const std::vector<TeamTrace>& traces) {
  // Per robot drawn: the slots of its trace (none for a planning robot).
  const auto tracks = traces.empty() ? decltype(options.slots){} : slotTracks(s, traces);
  options.slots.clear();
  options.colour_group.clear();
  options.ringed.clear();
  for (const RobotId id : robots) {
    if (!tracks.empty()) {
      const auto t = std::find_if(traces.begin(), traces.end(),
                                  [&](const TeamTrace& x) { return x.id == id; });
      options.slots.push_back(t == traces.end()
                                  ? std::vector<std::optional<Point>>{}
                                  : tracks[static_cast<std::size_t>(t - traces.begin())]);
    }
    const TeamSpec* team = s.teamOf(id);
    const auto t = team == nullptr ? s.teams.size() + static_cast<std::size_t>(s.indexOf(id))
                                   : static_cast<std::size_t>(team - s.teams.data());
    options.colour_group.push_back(t);
    options.ringed.push_back(team != nullptr && team->leader == id);
  }
}

}  // namespace mrp::team
