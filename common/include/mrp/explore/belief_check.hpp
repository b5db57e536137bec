// The verdict of an exploration run (docs/design.md section 11): a robot's belief against the
// true map, which only the runner and the sensors read.
#pragma once

#include <vector>

#include "mrp/explore/belief_map.hpp"
#include "mrp/grid.hpp"

namespace mrp::explore {

struct BeliefCheck {
  int wrongly_free = 0;     // believed free, blocked in truth
  int wrongly_blocked = 0;  // believed blocked, free in truth
  int reachable = 0;        // free cells reachable from the starts
  int reachable_known = 0;  // of which the belief knows
  bool correct() const { return wrongly_free == 0 && wrongly_blocked == 0; }
  bool complete() const { return reachable_known == reachable; }
};

/// `reachable`: the free cells reachable from the starts (reachableCells()).
BeliefCheck checkBelief(const Grid& truth, const std::vector<Cell>& reachable,
                        const BeliefMap& belief);

}  // namespace mrp::explore
