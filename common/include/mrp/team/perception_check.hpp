// A perception sample as a team robot receives it over DDS, and the checks it must pass: a bad
// or forged sample is rejected with a reason, never trusted (mrp/agent/sample_checks.hpp does
// the same for the fleet's topics).
#pragma once

#include <optional>
#include <string>

#include "mrp/agent/fleet_ids.hpp"
#include "mrp/grid.hpp"
#include "mrp/team/local_rule.hpp"

namespace mrp::team {

/// A robot's view of a tick, addressed to it.
struct PerceptionSample {
  RobotId observer = 0;
  Perception seen;
};

/// Why `p` is not a perception of `fleet` on `grid` (nullopt: it is): an observer or a robot
/// not of the fleet, the observer itself or a robot twice among those seen, no cell or more
/// than `max_cells` for one robot, a cell off the map or on an obstacle, a tick before -1.
std::optional<std::string> checkPerception(const PerceptionSample& p, const Grid& grid,
                                           const agent::FleetIds& fleet,
                                           std::size_t max_cells = 64);

}  // namespace mrp::team
