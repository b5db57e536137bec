#include "mrp/team/perception_check.hpp"

#include <set>

namespace mrp::team {

std::optional<std::string> checkPerception(const PerceptionSample& p, const Grid& grid,
                                           const agent::FleetIds& fleet, std::size_t max_cells) {
  if (!fleet.contains(p.observer)) return "perception for a robot not in the fleet";
  if (p.seen.tick < -1) return "perception of a tick before -1";
  std::set<RobotId> seen;
  for (const SeenRobot& r : p.seen.robots) {
    if (!fleet.contains(r.id)) return "perception of a robot not in the fleet";
    if (r.id == p.observer) return "perception that sees the observer itself";
    if (!seen.insert(r.id).second) return "perception that sees a robot twice";
    if (r.cells.empty() || r.cells.size() > max_cells)
      return "perception with no cell, or too many, for a robot";
    for (const Cell c : r.cells)
      if (!grid.passable(c)) return "perception with a cell off the map or on an obstacle";
  }
  return std::nullopt;
}

}  // namespace mrp::team
