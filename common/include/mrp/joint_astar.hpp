// Joint state-space A* for tiny MAPF instances: the optimality oracle that CBS is tested against.
// Exponential in the number of robots, so it is meant for at most a handful of robots on small
// grids; it shares no code with CBS on purpose.
#pragma once

#include "mrp/deadline.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/instance.hpp"
#include "mrp/plan_result.hpp"

namespace mrp {

/// Optimal sum of costs (docs/design.md section 1) by A* over joint configurations. A
/// state also carries, per robot, the ticks it has waited at its goal since arriving: they cost
/// nothing unless the robot leaves again, and then they are charged. NoPath is exact: before the
/// A* a breadth-first search over joint configurations decides whether the goals are reachable.
/// Throws std::invalid_argument if the state does not fit in 64 bits (roughly: more than 4
/// robots or more than 64 cells).
/// `max_expansions` (< 0: none) bounds the A* deterministically; reaching it returns Timeout.
/// With SumOfLoss, waits at a goal are free even if the robot leaves it again (LaCAM*'s cost,
/// mrp/lacam.hpp): the paths minimise that, and sum_of_costs is still theirs.
enum class JointObjective { SumOfCosts, SumOfLoss };
MultiAgentResult planJointAStar(const Instance& instance, DistanceCache& distances,
                                const Deadline& deadline = Deadline::never(),
                                std::int64_t max_expansions = -1,
                                JointObjective objective = JointObjective::SumOfCosts);

}  // namespace mrp
