// mrp's DDS topics (docs/design.md section 3), one per wire type, and the robot-to-robot types
// that share mrp/fleet: a topic's name and the QoS that differ from topic to topic. A writer
// or reader is made for a type, never looked up by name.
#pragma once

#include <cstdint>

#include "ControlPubSubTypes.h"
#include "CoordinationPubSubTypes.h"
#include "FleetPubSubTypes.h"
#include "MarketPubSubTypes.h"
#include "ObservationPubSubTypes.h"
#include "PerceptionPubSubTypes.h"
#include "TeamVotePubSubTypes.h"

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
  /// One instance per sender and message kind (mrp/fleet).
  bool per_kind = false;
};

/// The kinds of message carried on mrp/fleet: how each is wrapped, and whose it is.
template <class Msg>
struct FleetKind;

template <>
struct FleetKind<mrp::msg::RobotState> {
  static constexpr auto kind = mrp::msg::FleetKind::FLEET_STATE;
  static std::uint32_t robot(const mrp::msg::RobotState& m) { return m.robot_id(); }
  static void put(mrp::msg::FleetBody& b, const mrp::msg::RobotState& m) { b.state(m); }
  static const mrp::msg::RobotState& get(const mrp::msg::FleetBody& b) { return b.state(); }
};
template <>
struct FleetKind<mrp::msg::Reservation> {
  static constexpr auto kind = mrp::msg::FleetKind::FLEET_RESERVATION;
  static std::uint32_t robot(const mrp::msg::Reservation& m) { return m.robot_id(); }
  static void put(mrp::msg::FleetBody& b, const mrp::msg::Reservation& m) { b.reservation(m); }
  static const mrp::msg::Reservation& get(const mrp::msg::FleetBody& b) { return b.reservation(); }
};
template <>
struct FleetKind<mrp::msg::DeadReport> {
  static constexpr auto kind = mrp::msg::FleetKind::FLEET_DEAD_REPORT;
  static std::uint32_t robot(const mrp::msg::DeadReport& m) { return m.reporter(); }
  static void put(mrp::msg::FleetBody& b, const mrp::msg::DeadReport& m) { b.dead_report(m); }
  static const mrp::msg::DeadReport& get(const mrp::msg::FleetBody& b) { return b.dead_report(); }
};
template <>
struct FleetKind<mrp::msg::Repair> {
  static constexpr auto kind = mrp::msg::FleetKind::FLEET_REPAIR;
  static std::uint32_t robot(const mrp::msg::Repair& m) { return m.resolver_id(); }
  static void put(mrp::msg::FleetBody& b, const mrp::msg::Repair& m) { b.repair(m); }
  static const mrp::msg::Repair& get(const mrp::msg::FleetBody& b) { return b.repair(); }
};

template <class Msg>
concept OnFleetTopic = requires {
  FleetKind<Msg>::kind;
};

/// `m` as a sample of mrp/fleet.
template <OnFleetTopic Msg>
mrp::msg::FleetMessage onFleet(const Msg& m) {
  mrp::msg::FleetMessage f;
  f.robot_id(FleetKind<Msg>::robot(m));
  f.kind(FleetKind<Msg>::kind);
  FleetKind<Msg>::put(f.body(), m);
  return f;
}

template <class Msg>
struct Topic;

/// All four kinds of robot-to-robot message share one topic (idl/Fleet.idl): states every
/// tick, so its writers assert liveliness; one instance per robot and kind.
template <>
struct Topic<mrp::msg::FleetMessage> {
  using Type = mrp::msg::FleetMessagePubSubType;
  static constexpr TopicInfo info{"mrp/fleet", true, false, false, true};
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
