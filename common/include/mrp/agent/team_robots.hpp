// The team robots of the map as a planning robot sees them (docs/teams.md, "Sharing the map
// with planning robots"). A team robot plans nothing and reserves nothing: it moves by the local
// rule, one cell a tick at most, and keeps out of every cell next to a planning robot. A
// planning robot sees the team robots around it with the same sensor (the world model's views,
// mrp/team/perception_server.hpp), and enters a cell only if its view of the tick before says
// no team robot may stand there; without that view it stays. The cells next to it are always
// in view, and the sensor is sound, so the two rules together keep team robots and planning
// robots apart (LocalRule.TeamRobotsAndAPlanningRobotNeverShareACellOrSwap). Clock-free and
// DDS-free: the caller passes the views and ticks.
#pragma once

#include <optional>
#include <set>

#include "mrp/scenario.hpp"
#include "mrp/team/local_rule.hpp"

namespace mrp::agent {

class TeamRobots {
 public:
  /// The team robots of `s` (none without teams).
  explicit TeamRobots(const Scenario& s);

  bool empty() const { return ids_.empty(); }
  bool contains(RobotId id) const { return ids_.count(id) > 0; }

  /// Our sensor's view of a tick (checked by the caller); an older one than held is ignored.
  void see(const team::Perception& view);
  /// The newest view held (tick -1: none yet).
  const team::Perception& view() const { return view_; }

  /// What keeps us out of cell `c` at tick `tick` + 1: the first team robot (by id) our view
  /// of `tick` says may stand in it, or no view of `tick` at all; nullopt when nothing does.
  struct Block {
    RobotId robot = 0;
    bool no_view = false;
  };
  std::optional<Block> mayStandIn(Cell c, int tick) const;

 private:
  std::set<RobotId> ids_;
  team::Perception view_;
};

}  // namespace mrp::agent
