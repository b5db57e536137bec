// Which robots may go on when the fleet is split (docs/design.md section 4): the robots one hears,
// itself included, are a quorum when they are a strict majority of the fleet, or exactly half of
// it with the fleet's smallest id among them. Any two quorums share a robot, so the two sides of
// a partition never both move on or declare each other dead; with the tie broken by id, a fleet
// of two (or any even split) survives the death of the robots without the smallest id.
#pragma once

#include <cstddef>
#include <optional>

#include "mrp/instance.hpp"

namespace mrp {

struct Quorum {
  std::size_t fleet_size = 0;
  /// The smallest id of the fleet (none: no tie is broken).
  std::optional<RobotId> smallest;

  bool isSmallest(RobotId id) const { return smallest && *smallest == id; }
  /// `heard` robots (us included), `with_smallest` if the robot of the smallest id is one.
  bool heldBy(std::size_t heard, bool with_smallest) const {
    return 2 * heard > fleet_size || (2 * heard == fleet_size && with_smallest && smallest);
  }
};

}  // namespace mrp
