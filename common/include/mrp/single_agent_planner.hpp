// Optimal single-robot planners in space-time against a reservation table. Both return the
// earliest tick at which the robot can reach its goal and stay there for ever.
#pragma once

#include "mrp/deadline.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/plan_result.hpp"
#include "mrp/reservation_table.hpp"

namespace mrp {

struct SingleAgentQuery {
  Cell start = kNoCell;
  Cell goal = kNoCell;
  int start_tick = 0;
};

/// Space-time A* over (cell, tick) with wait and 4 moves (the reference planner).
SingleAgentResult planSpaceTimeAStar(const ReservationTable& table, const DistanceTable& h,
                                     const SingleAgentQuery& query,
                                     const Deadline& deadline = Deadline::never());

/// Safe Interval Path Planning (Phillips & Likhachev, ICRA 2011): A* over (cell, safe interval)
/// states with earliest arrival times. Same optimal arrival as space-time A*, far fewer states.
SingleAgentResult planSipp(const ReservationTable& table, const DistanceTable& h,
                           const SingleAgentQuery& query,
                           const Deadline& deadline = Deadline::never());

enum class SingleAgentAlgorithm { Sipp, SpaceTimeAStar };

inline SingleAgentResult planSingleAgent(SingleAgentAlgorithm algorithm,
                                         const ReservationTable& table, const DistanceTable& h,
                                         const SingleAgentQuery& query,
                                         const Deadline& deadline = Deadline::never()) {
  return algorithm == SingleAgentAlgorithm::Sipp ? planSipp(table, h, query, deadline)
                                                 : planSpaceTimeAStar(table, h, query, deadline);
}

}  // namespace mrp
