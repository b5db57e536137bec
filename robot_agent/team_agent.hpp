// A team robot's process (docs/teams.md): the team node (mrp/team/team_node.hpp), which makes
// every decision, carried over DDS. It reads only the runner's control and the views the world
// model sends it (mrp/perception), and writes only its state: nothing of another robot reaches
// it, and with --comm-off its transport drops every datagram to another robot as well.
#pragma once

#include <atomic>
#include <condition_variable>
#include <fstream>
#include <memory>
#include <mutex>

#include "Control.h"
#include "Perception.h"
#include "RobotState.h"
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
  void carryOut();
  void writeSummary();

  AgentConfig config_;
  team::TeamNode node_;
  std::unique_ptr<dds::Participant> participant_;
  dds::Writer<mrp::msg::RobotState> state_writer_;
  std::unique_ptr<dds::Subscription<mrp::msg::Perception>> perception_sub_;
  std::unique_ptr<dds::Subscription<mrp::msg::Control>> control_sub_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool news_ = false;
  std::atomic<bool> stop_requested_{false};
  std::ofstream trajectory_;
};

}  // namespace mrp::agent
