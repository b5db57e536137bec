#include "mrp/agent/team_robots.hpp"

#include <algorithm>

namespace mrp::agent {

TeamRobots::TeamRobots(const Scenario& s) {
  for (const RobotSpec& r : s.robots)
    if (s.teamOf(r.id) != nullptr) ids_.insert(r.id);
}

void TeamRobots::see(const team::Perception& view) {
  if (view.tick <= view_.tick) return;
  view_.tick = view.tick;
  view_.robots.clear();
  for (const team::SeenRobot& r : view.robots)  // planning robots we hear over DDS
    if (contains(r.id)) view_.robots.push_back(r);
}

std::optional<TeamRobots::Block> TeamRobots::mayStandIn(Cell c, int tick) const {
  if (view_.tick != tick) return Block{0, true};
  for (const team::SeenRobot& r : view_.robots)
    if (std::find(r.cells.begin(), r.cells.end(), c) != r.cells.end()) return Block{r.id, false};
  return std::nullopt;
}

}  // namespace mrp::agent
