#include "mrp/agent/go_to_goal.hpp"

#include "mrp/single_agent_planner.hpp"

namespace mrp::agent {

SingleAgentResult GoToGoal::planRoute(const ReservationTable& table, Cell anchor, int anchor_tick,
                                      const std::vector<Cell>&, Cell target,
                                      const Deadline& deadline) {
  if (target == goal_) return planSipp(table, to_goal_, {anchor, target, anchor_tick}, deadline);
  return planSipp(table, DistanceTable(grid_, target), {anchor, target, anchor_tick}, deadline);
}

}  // namespace mrp::agent
