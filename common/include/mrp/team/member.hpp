// One robot of a team, as a pure state machine (docs/teams.md): each tick it takes what its
// sensor saw of the tick before and makes one move by the local rule. It knows the map, its
// team from the scenario, and nothing of the others but what it sees. Leading (the scenario's
// leader, or a member the succession rule makes one), it goes along the team's route to the
// goal and waits for members that fall out of its view; following, it keeps its formation
// slot (follow_leader) or keeps close to the members it sees (follow_neighbours).
#pragma once

#include <deque>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "mrp/distance_table.hpp"
#include "mrp/grid.hpp"
#include "mrp/team/formation.hpp"
#include "mrp/team/local_rule.hpp"
#include "mrp/team/succession.hpp"

namespace mrp::team {

struct MemberSetup {
  RobotId self = 0;
  std::vector<RobotId> line;         // the leader, then the members in slot order
  std::vector<Cell> line_goals;      // where each of them ends (the scenario tells every robot)
  std::vector<Offset> line_offsets;  // and each one's slot (the leader's: none, 0)
  std::vector<Cell> route;           // the team's waypoints, the team's goal (the leader's) last
  Cell goal = kNoCell;   // where this robot ends (a member: its slot at the team's goal)
  Offset offset{0, 0};   // its slot (members)
  std::size_t rank = 0;  // 0 for the leader, k for the k-th member
  bool follow_neighbours = false;
  int spacing = 1;
  int sensor_range = 4;
  int lost_after = 24;    // ticks out of view before a robot of the line counts as lost
  int pace_patience = 8;  // ticks a leader waits for a member that fell out of its view
};

class TeamMember {
 public:
  /// `grid` must outlive the member.
  TeamMember(const Grid& grid, MemberSetup setup, Cell start);

  /// Decides the move of `tick` on `seen` (what the sensor saw at tick - 1), makes it, and
  /// returns the cell it is in at `tick`.
  Cell step(int tick, const Perception& seen);

  Cell cell() const { return cell_; }
  /// The robot it follows now (itself when it leads).
  RobotId following() const { return following_; }
  bool leading() const { return following_ == setup_.self; }
  /// Where it ends: at its goal (the leader's is the team's; a member's is its slot there);
  /// following its neighbours, within `spacing` + 1 of the leader once the leader arrived.
  bool done() const;
  /// It ended beside its goal, which robots parked for good keep it out of.
  bool settled() const { return settled_; }
  /// Ticks it led and waited for a member out of view.
  int pacedTicks() const { return paced_ticks_; }
  /// Moves it made to give way to a planning robot (wayOutFor).
  int gaveWay() const { return gave_way_; }
  /// The leader its team elected over DDS (mrp/team/leader_election.hpp): the robots ahead of it
  /// in the line are gone for good, though the sensor did not see them die; nullopt: none
  /// elected (or no communication).
  void elect(std::optional<RobotId> leader) { elected_ = leader; }
  /// A leader's new route (its turning cells, its goal last): the plan it made with
  /// communication on (mrp/team/leader_route.hpp).
  void followRoute(std::vector<Cell> route);
  /// The robots of its line it saw dead.
  bool seenDead(RobotId id) const { return succession_.seenDead(id); }
  const MemberSetup& setup() const { return setup_; }

 private:
  /// Takes in what the sensor saw; `view`: the cells in our view.
  void observe(const Perception& seen, const std::vector<Cell>& view);
  /// Past the route's waypoints (never its last, the goal) that `at` stands on.
  void passWaypointsAt(Cell at);
  Cell goalOf(RobotId id) const;
  Cell leaderTarget();
  Cell followerTarget(const SeenRobot* leader, const Perception& seen) const;
  /// Cells of robots seen dead or standing still: obstacles on the way.
  std::vector<Cell> standingCells(const Perception& seen) const;
  /// Its goal, or the reachable cell nearest to it when robots parked for good hold or wall it.
  Cell settleTarget(const std::vector<Cell>& blocked) const;
  /// The moves that bring it closer to `target` around `blocked` (best first), then staying.
  std::vector<Cell> wishes(Cell target, std::vector<Cell> blocked) const;
  /// A planning robot that stood next to us for a few ticks may be waiting for our cell: it
  /// does not go around us by our rule, and we never enter a cell next to it, so neither would
  /// move again. The moves away from it, sideways first (empty: no such robot). The local rule
  /// still decides which one is made.
  std::vector<Cell> wayOutFor(const Perception& seen) const;

  const Grid& grid_;
  MemberSetup setup_;
  Cell cell_;
  Succession succession_;
  RobotId following_;
  std::optional<RobotId> elected_;
  std::size_t next_waypoint_ = 0;
  // Of the robot it follows, as seen: its trail (newest last) and heading.
  std::deque<Cell> trail_;
  Direction heading_ = Direction::East;
  bool leader_arrived_ = false;
  Cell leader_cell_ = kNoCell;  // where the robot it follows was last seen
  // Where each robot was last seen, since which tick it was seen there, and until which: a
  // robot seen standing a while is an obstacle on our way, and stays one out of view until we
  // see its cell empty.
  struct Sighting {
    Cell cell = kNoCell;
    int since = 0;
    int last = 0;
  };
  std::map<RobotId, Sighting> standing_;
  std::set<RobotId> in_view_;
  std::set<RobotId> fell_out_;  // robots behind it in the line that left its view this tick
  std::set<RobotId> waiting_for_;
  int waited_ = 0;
  int paced_ticks_ = 0;
  int gave_way_ = 0;
  DistanceTable to_goal_;  // on the map, to our goal: where we settle when it is walled in
  bool settled_ = false;   // beside its goal, which robots parked for good keep it out of
};

}  // namespace mrp::team
