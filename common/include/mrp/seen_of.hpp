// What a robot reports having received of another: the unit of the fleet's confirmations.
#pragma once

#include <cstdint>

namespace mrp {

/// What a peer reports having received of another robot.
struct SeenOf {
  std::uint32_t plan_version = 0;       // newest plan received
  std::uint32_t executing_version = 0;  // from its latest state
  int step_index = -1;
  /// The tick of its newest state received (-1: none since the start). Not news of where it
  /// is (knowsAsMuch ignores it): evidence that it still talks to the reporter
  /// (mrp/agent/delivery_watch.hpp).
  int heard_tick = -1;
  bool operator==(const SeenOf&) const = default;
};

/// True if `a` holds at least everything of a robot that `b` holds: its plans up to as new a
/// version, and its progress as far.
inline bool knowsAsMuch(const SeenOf& a, const SeenOf& b) {
  return a.plan_version >= b.plan_version &&
         (a.executing_version > b.executing_version ||
          (a.executing_version == b.executing_version && a.step_index >= b.step_index));
}

}  // namespace mrp
