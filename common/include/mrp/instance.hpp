// A MAPF instance: a map and robots with a start and a goal each.
#pragma once

#include <cstdint>
#include <vector>

#include "mrp/grid.hpp"

namespace mrp {

using RobotId = std::uint32_t;

struct Agent {
  RobotId id = 0;
  Cell start = kNoCell;
  Cell goal = kNoCell;
};

struct Instance {
  Grid grid;
  std::vector<Agent> agents;
};

}  // namespace mrp
