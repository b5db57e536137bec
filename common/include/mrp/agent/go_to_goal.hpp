// The plainest behaviour: go to the robot's goal and stay there.
#pragma once

#include "mrp/agent/behaviour.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/grid.hpp"

namespace mrp::agent {

class GoToGoal final : public Behaviour {
 public:
  /// `to_goal`: distances to the robot's goal (the planner's heuristic); both must outlive us.
  GoToGoal(const Grid& grid, Cell goal, const DistanceTable& to_goal)
      : grid_(grid), goal_(goal), to_goal_(to_goal) {}

  void poll(int, Time, Outbox&) override {}
  bool receive(const Message&, const Sender&, Time, Outbox&) override { return false; }
  bool readyToPlan(Time) const override { return true; }
  std::vector<Cell> waypoints() const override { return {}; }
  bool replanDue(const PlanView&) const override { return false; }
  SingleAgentResult planRoute(const ReservationTable& table, Cell anchor, int anchor_tick,
                              const std::vector<Cell>& waypoints, Cell target,
                              const Deadline& deadline) override;
  void onCell(Cell, int, Outbox&) override {}
  void peerDead(RobotId, const std::vector<Cell>&, Time, Outbox&) override {}
  void peerAlive(RobotId) override {}
  nlohmann::json summary() const override { return nullptr; }

 private:
  const Grid& grid_;
  Cell goal_;
  const DistanceTable& to_goal_;
};

}  // namespace mrp::agent
