#include "mrp/team/team_setup.hpp"

#include <algorithm>
#include <stdexcept>

namespace mrp::team {

MemberSetup memberSetupOf(const Scenario& s, const TeamSpec& team, RobotId id) {
  const Grid& g = s.grid;
  MemberSetup m;
  m.self = id;
  m.line.push_back(team.leader);
  m.line.insert(m.line.end(), team.members.begin(), team.members.end());
  for (const RobotId r : m.line)
    m.line_goals.push_back(g.cellOf(s.robots[static_cast<std::size_t>(s.indexOf(r))].goal));
  m.line_offsets.push_back(Offset(0, 0));
  for (const auto& [forward, left] : team.offsets)
    m.line_offsets.push_back(Offset(forward, left));
  for (const Point p : team.route)
    m.route.push_back(g.cellOf(p));
  m.route.push_back(g.cellOf(s.robots[static_cast<std::size_t>(s.indexOf(team.leader))].goal));
  m.goal = g.cellOf(s.robots[static_cast<std::size_t>(s.indexOf(id))].goal);
  const auto k = std::find(team.members.begin(), team.members.end(), id);
  if (k != team.members.end()) {
    const auto i = static_cast<std::size_t>(k - team.members.begin());
    m.offset = Offset(team.offsets[i].first, team.offsets[i].second);
    m.rank = i + 1;
  }
  m.follow_neighbours = team.follow_neighbours;
  m.spacing = team.spacing;
  m.sensor_range = team.sensor_range;
  m.pace_patience = team.pace_ticks;
  return m;
}

const TeamSpec& teamOf(const std::vector<TeamSpec>& teams, RobotId id) {
  for (const TeamSpec& t : teams)
    if (t.leader == id || std::find(t.members.begin(), t.members.end(), id) != t.members.end())
      return t;
  throw std::invalid_argument("robot " + std::to_string(id) + " is in no team");
}

}  // namespace mrp::team
