// Conversions between the DDS wire types (idl/) and the transport-free messages the agent core
// speaks (mrp/agent/messages.hpp). Conversions copy fields only; checking a received sample is
// the core's job (mrp/agent/sample_checks.hpp), so out-of-range values survive the conversion
// to be rejected there.
#pragma once

#include "Control.h"
#include "Coordination.h"
#include "DeadReport.h"
#include "Market.h"
#include "Observation.h"
#include "Perception.h"
#include "Repair.h"
#include "Reservation.h"
#include "RobotState.h"
#include "TeamVote.h"
#include "mrp/agent/messages.hpp"
#include "mrp/team/leader_election.hpp"
#include "mrp/team/perception_check.hpp"

namespace mrp::dds {

agent::ReservationMsg fromWire(const mrp::msg::Reservation& w);
agent::StateMsg fromWire(const mrp::msg::RobotState& w);
agent::DeadReportMsg fromWire(const mrp::msg::DeadReport& w);
agent::ControlMsg fromWire(const mrp::msg::Control& w);
agent::PlanRequestMsg fromWire(const mrp::msg::PlanRequest& w);
agent::CoordinatedPlanMsg fromWire(const mrp::msg::CoordinatedPlan& w);
MarketMessage fromWire(const mrp::msg::MarketMessage& w);
agent::RepairMsg fromWire(const mrp::msg::Repair& w);
agent::ObservationMsg fromWire(const mrp::msg::Observation& w);
team::PerceptionSample fromWire(const mrp::msg::Perception& w);
team::TeamVote fromWire(const mrp::msg::TeamVote& w);

mrp::msg::Reservation toWire(const agent::ReservationMsg& m);
mrp::msg::RobotState toWire(const agent::StateMsg& m);
mrp::msg::DeadReport toWire(const agent::DeadReportMsg& m);
mrp::msg::Control toWire(const agent::ControlMsg& m);
mrp::msg::PlanRequest toWire(const agent::PlanRequestMsg& m);
mrp::msg::CoordinatedPlan toWire(const agent::CoordinatedPlanMsg& m);
mrp::msg::MarketMessage toWire(const MarketMessage& m);
mrp::msg::Repair toWire(const agent::RepairMsg& m);
mrp::msg::Observation toWire(const agent::ObservationMsg& m);
mrp::msg::Perception toWire(const team::PerceptionSample& m);
mrp::msg::TeamVote toWire(const team::TeamVote& m);

}  // namespace mrp::dds
