// Checks of every received sample (docs/design.md section 3): a rogue or buggy participant must
// not crash or mislead a robot. A rejected sample is counted and dropped, never trusted.
#pragma once

#include <optional>
#include <string>

#include "mrp/agent/fleet_ids.hpp"
#include "mrp/agent/messages.hpp"
#include "mrp/grid.hpp"

namespace mrp::agent {

struct SampleLimits {
  const Grid* grid = nullptr;
  const FleetIds* robots = nullptr;  // the fleet's ids
  int max_plan_length = 0;           // cells in one reservation
  int tick_window = 0;               // how far from now a tick may plausibly be
};

/// nullopt if the sample is plausible, else the reason (one short phrase).
std::optional<std::string> checkReservation(const ReservationMsg& r, const SampleLimits& limits,
                                            int now_tick);
std::optional<std::string> checkState(const StateMsg& s, const SampleLimits& limits, int now_tick);
std::optional<std::string> checkPlanRequest(const PlanRequestMsg& r, const SampleLimits& limits);
/// At most `max_cells` cells per dead robot.
std::optional<std::string> checkDeadReport(const DeadReportMsg& r, const SampleLimits& limits,
                                           int now_tick, std::size_t max_cells);
/// A joint repair: members of the fleet, sorted; paths that are walks on the map, one per
/// member at most, starting at a plausible tick.
std::optional<std::string> checkRepair(const RepairMsg& m, const SampleLimits& limits,
                                       int now_tick);
/// An exploration delta: a robot of the fleet, a sequence number, cells on the map (of its
/// size: the receiver does not know which are free), at most as many as the map has.
std::optional<std::string> checkObservation(const ObservationMsg& o, const SampleLimits& limits);
/// A coordinated plan must also lead from `start` to `goal` (the robot's own).
std::optional<std::string> checkCoordinatedPlan(const CoordinatedPlanMsg& p,
                                                const SampleLimits& limits, Cell start, Cell goal);

}  // namespace mrp::agent
