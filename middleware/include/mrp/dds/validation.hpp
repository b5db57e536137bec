// Checks of received DDS samples: the wire types converted (mrp/dds/wire.hpp) and checked by the
// core's rules (mrp/agent/sample_checks.hpp, docs/design.md section 3), for the processes that
// read the wire types directly (runner, coordinator).
#pragma once

#include <optional>
#include <string>

#include "mrp/agent/sample_checks.hpp"
#include "mrp/dds/wire.hpp"

namespace mrp::dds {

using SampleLimits = agent::SampleLimits;

inline std::optional<std::string> checkReservation(const mrp::msg::Reservation& r,
                                                   const SampleLimits& limits, int now_tick) {
  return agent::checkReservation(fromWire(r), limits, now_tick);
}
inline std::optional<std::string> checkState(const mrp::msg::RobotState& s,
                                             const SampleLimits& limits, int now_tick) {
  return agent::checkState(fromWire(s), limits, now_tick);
}
inline std::optional<std::string> checkPlanRequest(const mrp::msg::PlanRequest& r,
                                                   const SampleLimits& limits) {
  return agent::checkPlanRequest(fromWire(r), limits);
}
inline std::optional<std::string> checkDeadReport(const mrp::msg::DeadReport& r,
                                                  const SampleLimits& limits, int now_tick,
                                                  std::size_t max_cells) {
  return agent::checkDeadReport(fromWire(r), limits, now_tick, max_cells);
}
inline std::optional<std::string> checkCoordinatedPlan(const mrp::msg::CoordinatedPlan& p,
                                                       const SampleLimits& limits, Cell start,
                                                       Cell goal) {
  return agent::checkCoordinatedPlan(fromWire(p), limits, start, goal);
}

}  // namespace mrp::dds
