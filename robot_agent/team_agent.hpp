// A team robot's process (docs/teams.md): the team node (mrp/team/team_node.hpp), which makes
// every decision, carried over DDS. It moves by the views the world model sends it
// (mrp/perception) and writes its state. With communication on, it also hears the other robots'
// states (only to learn, from DDS liveliness, which of them died) and the team's votes for its
// leader (mrp/team_votes). With --comm-off it hears no robot, and its transport drops every
// datagram to another robot.
#pragma once

#include <atomic>
#include <condition_variable>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>

#include "Control.h"
#include "Perception.h"
#include "Reservation.h"
#include "RobotState.h"
#include "TeamVote.h"
#include "agent.hpp"
#include "mrp/dds/participant.hpp"
#include "mrp/team/team_node.hpp"

namespace mrp::agent {

class TeamAgent {
 public:
  explicit TeamAgent(AgentConfig config);
  ~TeamAgent();
  /// Runs until STOP, max_ticks or stop(); returns the process exit code.
  int run();
  /// Safe from a signal handler.
  void stop() { stop_requested_ = true; }

 private:
  /// A sample from a DDS listener thread, handed to the node under our lock.
  template <class Wire>
  void onSample(const Wire& w);
  /// The run loop has news (called with mutex_ held).
  void wake();
  void carryOut();
  /// The other robots' states (their liveliness) and the team's votes.
  void listenToTheTeam();
  void writeSummary();

  AgentConfig config_;
  team::TeamNode node_;
  std::unique_ptr<dds::Participant> participant_;
  dds::Writer<mrp::msg::RobotState> state_writer_;
  std::unique_ptr<dds::Subscription<mrp::msg::Perception>> perception_sub_;
  std::unique_ptr<dds::Subscription<mrp::msg::Control>> control_sub_;
  // With communication on.
  dds::Writer<mrp::msg::TeamVote> vote_writer_;
  dds::Writer<mrp::msg::Reservation> plan_writer_;  // a leader's plan
  std::unique_ptr<dds::Subscription<mrp::msg::TeamVote>> vote_sub_;
  std::unique_ptr<dds::FleetSubscription> fleet_sub_;  // leaders' plans, and states
  std::map<dds::Handle, RobotId> robot_of_writer_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool news_ = false;
  std::atomic<bool> stop_requested_{false};
  std::ofstream trajectory_;
};

}  // namespace mrp::agent
