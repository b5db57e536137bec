// A robot's route through the cells its behaviour wants to visit, leg by leg, each by SIPP
// against the reservations above it (mrp/agent/behaviour.hpp).
#pragma once

#include <cstddef>
#include <vector>

#include "mrp/deadline.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/plan_result.hpp"
#include "mrp/reservation_table.hpp"

namespace mrp::agent {

/// From `anchor` at `anchor_tick` to each of `legs` in turn, with the distances `to` gives for
/// each leg's end (the heuristic, and where the robot may go: SIPP expands no cell the leg's
/// end is unreachable from). Each leg ends where the robot could stay for ever: stricter than a
/// waypoint needs, so a route may wait longer than it must, but every route found is safe. If a
/// leg fails, `failed_leg` (when given) says which.
SingleAgentResult planLegs(const ReservationTable& table, Cell anchor, int anchor_tick,
                           const std::vector<Cell>& legs, DistanceCache& to,
                           const Deadline& deadline, std::size_t* failed_leg = nullptr);

}  // namespace mrp::agent
