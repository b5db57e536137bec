// Checks of every received sample (docs/design.md section 3): a rogue or buggy participant must not
// crash or mislead a robot. A rejected sample is counted and dropped, never trusted.
#pragma once

#include <optional>
#include <set>
#include <string>

#include "Control.h"
#include "Coordination.h"
#include "DeadReport.h"
#include "Reservation.h"
#include "RobotState.h"
#include "mrp/grid.hpp"
#include "mrp/instance.hpp"

namespace mrp::dds {

struct SampleLimits {
  const Grid* grid = nullptr;
  const std::set<RobotId>* robots = nullptr;  // the fleet's ids
  int max_plan_length = 0;                    // cells in one reservation
  int tick_window = 0;                        // how far from now a tick may plausibly be
};

/// nullopt if the sample is plausible, else the reason (one short phrase).
std::optional<std::string> checkReservation(const mrp::msg::Reservation& r,
                                            const SampleLimits& limits, int now_tick);
std::optional<std::string> checkState(const mrp::msg::RobotState& s, const SampleLimits& limits,
                                      int now_tick);
std::optional<std::string> checkPlanRequest(const mrp::msg::PlanRequest& r,
                                            const SampleLimits& limits);
/// At most `max_cells` cells per dead robot.
std::optional<std::string> checkDeadReport(const mrp::msg::DeadReport& r,
                                           const SampleLimits& limits, int now_tick,
                                           std::size_t max_cells);
/// A coordinated plan must also lead from `start` to `goal` (the robot's own).
std::optional<std::string> checkCoordinatedPlan(const mrp::msg::CoordinatedPlan& p,
                                                const SampleLimits& limits, Cell start, Cell goal);

}  // namespace mrp::dds
