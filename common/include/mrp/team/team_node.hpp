// A team robot's life on the shared tick clock, as a pure state machine (docs/teams.md): the
// runner's GO and STOP and the world model's perceptions in, the robot's moves, its log and its
// state reports out. The robot_agent process is a thin adapter around it. Each tick t it waits
// for the view of tick t - 1 until 60 % of the tick, then moves by the local rule (or stays, if
// the view is late: waiting is safe), logs the cell and reports it. It hears no other robot.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "mrp/agent/fleet_ids.hpp"
#include "mrp/agent/messages.hpp"
#include "mrp/agent/outbox.hpp"
#include "mrp/scenario.hpp"
#include "mrp/team/leader_election.hpp"
#include "mrp/team/member.hpp"
#include "mrp/team/perception_check.hpp"
#include "mrp/tick_clock.hpp"

namespace mrp::team {

class TeamNode {
 public:
  /// `scenario` must outlive the node; `self` must be one of its robots. With `communication`,
  /// the team elects its leader over DDS (mrp/team/leader_election.hpp).
  TeamNode(const Scenario& scenario, RobotId self, bool communication = false);

  /// The runner's GO: tick 0 starts at `epoch`.
  void go(Time epoch);
  /// The runner's control sample (GO with an epoch more than a day from `now` is rejected).
  void receive(const agent::ControlMsg& c, Time now);
  /// The runner's STOP: the node is finished.
  void stop() { finished_ = true; }
  /// A perception sample (checked: a bad or foreign one is counted and dropped).
  void receive(const PerceptionSample& p);

  /// With communication: a team robot's vote, a leader's plan, and a robot whose state writer
  /// DDS lost.
  void receive(const TeamVote& v);
  void receive(const agent::ReservationMsg& r);
  void peerLost(RobotId id);
  /// Our vote, when it changed or is due again (every 10 ticks); nullopt otherwise.
  std::optional<TeamVote> takeVote();

  /// Time passes; returns when to step again (earlier if a perception arrives).
  Time step(Time now);
  std::vector<agent::Output> takeOutput() { return outbox_.take(); }
  bool finished() const { return finished_; }
  /// Where it is, and whether it is where it ends.
  Cell cell() const { return member_->cell(); }
  bool done() const { return member_->done(); }
  /// For the robot's summary file.
  nlohmann::json summary() const;

 private:
  void decide(int tick);
  /// A leader with communication plans its route once the leaders before it published theirs,
  /// 3 s after its first step at the latest, or at tick 0.
  void planIfDue(Time now, int tick);
  void publishState(int tick);

  const Scenario& scenario_;
  RobotId self_;
  agent::FleetIds fleet_;
  std::unique_ptr<TeamMember> member_;
  std::unique_ptr<LeaderElection> election_;  // with communication only
  std::optional<TeamVote> vote_sent_;
  int vote_sent_at_ = -100;
  bool vote_due_ = false;
  std::optional<RobotId> elected_;  // as it stood at the last tick decided
  // A leader's plan, with communication.
  bool plans_ = false;
  bool planned_ = false;
  std::vector<RobotId> leaders_before_;  // scenario leaders of smaller ids
  std::map<RobotId, Path> above_;        // their plans, as received
  std::optional<Time> first_step_;
  int planned_arrival_ = -1;
  std::size_t planned_turns_ = 0;
  std::optional<TickClock> clock_;
  std::optional<Perception> view_;  // the newest received
  agent::Outbox outbox_;
  int last_tick_done_ = -1;
  Time last_state_{};
  bool finished_ = false;
  int late_views_ = 0;  // ticks decided without the view of the tick before
  std::map<std::string, int> rejected_;
};

}  // namespace mrp::team
