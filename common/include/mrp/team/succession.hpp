// Who leads a team, as one member sees it, without communication (docs/teams.md, "Losing the
// leader"). Every member knows the team's line of succession from the scenario: the leader,
// then the members in slot order. A member follows the first robot of the line ahead of it
// that it has not seen dead; if that one has been out of its view for `lost_after` ticks, or
// none is left, it leads itself (the scenario gives every member the route and every goal).
// Members that see the same robots agree; a member cut off from the team goes on alone.
#pragma once

#include <map>
#include <vector>

#include "mrp/instance.hpp"
#include "mrp/team/local_rule.hpp"

namespace mrp::team {

class Succession {
 public:
  /// `line`: the leader first, then the members in slot order; `self` is one of them.
  Succession(std::vector<RobotId> line, RobotId self, int lost_after);

  /// What the sensor saw at `seen.tick`.
  void observe(const Perception& seen);
  /// `id` is gone for good though we did not see it dead (the team elected a robot behind it).
  void learnDead(RobotId id, int tick);
  /// The robot `self` follows at `tick` (`self` when it leads).
  RobotId leader(int tick) const;
  /// True if `id` was seen dead.
  bool seenDead(RobotId id) const { return dead_.count(id) > 0; }
  const std::vector<RobotId>& line() const { return line_; }

 private:
  std::vector<RobotId> line_;
  RobotId self_;
  int lost_after_;
  int first_tick_ = -1;               // of the first observation: nobody is lost before
  std::map<RobotId, int> last_seen_;  // tick a robot of the line was last in view, alive
  std::map<RobotId, int> dead_;       // tick it was first seen dead
};

}  // namespace mrp::team
