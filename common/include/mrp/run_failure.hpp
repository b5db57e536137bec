// Why a run failed, in one line a user can act on: why watching stopped (the tick limit, no
// progress, an interrupt, no plan at the start), then what was not done: the robots that did not
// arrive, where they stand and what they waited for, the tasks lost or done twice, collisions.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "mrp/run_verdict.hpp"

namespace mrp {

/// A robot's waits from its summary (the agent's summary JSON: waiting_by_reason,
/// plan_failures, and waiting_for when the agent reports it); empty for a missing summary.
RobotWaits robotWaits(const nlohmann::json& summary);

/// The failure text of a run judged `verdict` (not a success), e.g. "tick limit 412 reached;
/// robot 3 did not arrive: at (4,2), goal (8,2), waited 54 ticks (occupied 54); tasks lost: 1, 4".
std::string describeFailure(const Scenario& scenario, const RunEvidence& evidence,
                            const RunVerdict& verdict);

}  // namespace mrp
