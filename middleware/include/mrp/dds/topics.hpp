// mrp's DDS topics (docs/design.md section 3), one per wire type: its name and the QoS that
// differ from topic to topic. A writer or reader is made for a type, never looked up by name.
#pragma once

#include "ControlPubSubTypes.h"
#include "CoordinationPubSubTypes.h"
#include "DeadReportPubSubTypes.h"
#include "MarketPubSubTypes.h"
#include "ObservationPubSubTypes.h"
#include "PerceptionPubSubTypes.h"
#include "TeamVotePubSubTypes.h"
#include "RepairPubSubTypes.h"
#include "ReservationPubSubTypes.h"
#include "RobotStatePubSubTypes.h"

namespace mrp::dds {

/// What a topic's QoS depend on.
struct TopicInfo {
  const char* name;
  /// Its writers assert liveliness (MANUAL_BY_TOPIC): robots write their state every tick, and
  /// a reader is told when a writer's lease expires.
  bool watch_liveliness = false;
  /// One instance per sender, task and message kind (the market), not one per robot.
  bool per_task = false;
  /// One instance per sender and sequence number (exploration's deltas).
  bool per_sequence = false;
};

template <class Msg>
struct Topic;

template <>
struct Topic<mrp::msg::Reservation> {
  using Type = mrp::msg::ReservationPubSubType;
  static constexpr TopicInfo info{"mrp/reservations"};
};
template <>
struct Topic<mrp::msg::RobotState> {
  using Type = mrp::msg::RobotStatePubSubType;
  static constexpr TopicInfo info{"mrp/robot_state", true};
};
template <>
struct Topic<mrp::msg::DeadReport> {
  using Type = mrp::msg::DeadReportPubSubType;
  static constexpr TopicInfo info{"mrp/dead_reports"};
};
template <>
struct Topic<mrp::msg::Control> {
  using Type = mrp::msg::ControlPubSubType;
  static constexpr TopicInfo info{"mrp/control"};
};
template <>
struct Topic<mrp::msg::PlanRequest> {
  using Type = mrp::msg::PlanRequestPubSubType;
  static constexpr TopicInfo info{"mrp/plan_requests"};
};
template <>
struct Topic<mrp::msg::CoordinatedPlan> {
  using Type = mrp::msg::CoordinatedPlanPubSubType;
  static constexpr TopicInfo info{"mrp/coordinated_plans"};
};
template <>
struct Topic<mrp::msg::MarketMessage> {
  using Type = mrp::msg::MarketMessagePubSubType;
  static constexpr TopicInfo info{"mrp/market", false, true};
};
template <>
struct Topic<mrp::msg::Repair> {
  using Type = mrp::msg::RepairPubSubType;
  static constexpr TopicInfo info{"mrp/repair"};
};

template <>
struct Topic<mrp::msg::Observation> {
  using Type = mrp::msg::ObservationPubSubType;
  static constexpr TopicInfo info{"mrp/observations", false, false, true};
};

template <>
struct Topic<mrp::msg::Perception> {
  using Type = mrp::msg::PerceptionPubSubType;
  static constexpr TopicInfo info{"mrp/perception"};
};

template <>
struct Topic<mrp::msg::TeamVote> {
  using Type = mrp::msg::TeamVotePubSubType;
  static constexpr TopicInfo info{"mrp/team_votes"};
};

}  // namespace mrp::dds
