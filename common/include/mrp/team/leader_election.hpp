// Who leads a team when communication is on (docs/teams.md, "Losing the leader"): an election
// over DDS under the fleet's majority rule (mrp/quorum.hpp). Every robot of the team votes for
// the first robot of the line of succession it does not believe dead; it believes a robot dead
// when its sensor saw it dead, or when DDS lost that robot's state writer (its liveliness). A
// candidate leads once the votes of a quorum of the team name it: a strict majority of the
// team's robots, or exactly half with its smallest id among them. Votes of robots believed dead
// do not count. Two quorums share a robot, so two leaders are never elected at once by robots
// that agree on who is dead; without a quorum (a minority left), every robot keeps the leader
// its own sensor gives it (mrp/team/succession.hpp), so no robot ever waits for the election.
// A pure state machine: beliefs and votes in, its own vote out.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <vector>

#include "mrp/instance.hpp"
#include "mrp/quorum.hpp"

namespace mrp::team {

/// A team robot's vote (topic mrp/team_votes), keyed by the voter.
struct TeamVote {
  RobotId voter = 0;
  RobotId team = 0;  // the team's leader in the scenario: names the team
  RobotId candidate = 0;
  bool operator==(const TeamVote&) const = default;
};

class LeaderElection {
 public:
  /// `line`: the leader first, then the members in slot order; `self` is one of them.
  LeaderElection(std::vector<RobotId> line, RobotId self);

  /// `id` is dead: seen so, or its liveliness lost. For good.
  void believeDead(RobotId id);
  /// A vote heard (ignored unless from the team, for one of its robots).
  void receive(const TeamVote& vote);

  /// Our vote as it stands.
  TeamVote vote() const;
  /// The candidate a quorum of live robots votes for (nullopt: none has one).
  std::optional<RobotId> elected() const;
  const std::set<RobotId>& believedDead() const { return dead_; }

 private:
  bool inLine(RobotId id) const;

  std::vector<RobotId> line_;
  RobotId self_;
  Quorum quorum_;
  std::set<RobotId> dead_;
  std::map<RobotId, RobotId> votes_;  // voter -> candidate (ours included, as it stands)
};

}  // namespace mrp::team
