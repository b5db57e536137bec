#include "mrp/dds/wire.hpp"

#include <algorithm>
#include <type_traits>

namespace mrp::dds {

namespace {

std::vector<Cell> cellsOf(const std::vector<std::int32_t>& w) {
  return {w.begin(), w.end()};
}
std::vector<std::int32_t> wireCells(const std::vector<Cell>& c) {
  return {c.begin(), c.end()};
}

/// An enum on the wire to ours; values past `last` become `last + 1`, which the checks reject.
template <class To, class From>
To enumOf(From w, To last) {
  const auto v = static_cast<std::uint64_t>(static_cast<std::uint32_t>(w));
  return static_cast<To>(std::min<std::uint64_t>(v, static_cast<std::uint64_t>(last) + 1));
}

}  // namespace

agent::ReservationMsg fromWire(const mrp::msg::Reservation& w) {
  agent::ReservationMsg m;
  m.robot = w.robot_id();
  m.priority = w.priority();
  m.plan_version = w.plan_version();
  m.first_tick = w.first_tick();
  m.cells = cellsOf(w.cells());
  m.basis.reserve(w.basis().size());
  for (const auto& b : w.basis())
    m.basis.emplace_back(b.robot_id(), b.plan_version());
  m.joint = w.joint();
  return m;
}

mrp::msg::Reservation toWire(const agent::ReservationMsg& m) {
  mrp::msg::Reservation w;
  w.robot_id(m.robot);
  w.priority(m.priority);
  w.plan_version(m.plan_version);
  w.first_tick(m.first_tick);
  w.cells(wireCells(m.cells));
  std::vector<mrp::msg::BasisEntry> basis;
  basis.reserve(m.basis.size());
  for (const auto& [robot, version] : m.basis) {
    mrp::msg::BasisEntry b;
    b.robot_id(robot);
    b.plan_version(version);
    basis.push_back(b);
  }
  w.basis(std::move(basis));
  w.joint(m.joint);
  return w;
}

agent::StateMsg fromWire(const mrp::msg::RobotState& w) {
  agent::StateMsg m;
  m.robot = w.robot_id();
  m.tick = w.tick();
  m.cell = w.cell();
  m.plan_version = w.plan_version();
  m.latest_plan_version = w.latest_plan_version();
  m.settled = w.settled();
  m.step_index = w.step_index();
  m.status = enumOf(w.status(), PeerStatus::Stopped);
  m.waiting = {w.waiting().robot_id(), w.waiting().cell(),
               enumOf(w.waiting().reason(), WaitReason::NoView), w.waiting().ticks()};
  m.target = w.target();
  m.frozen_for = {w.repair_resolver(), w.repair_seq()};
  auto seen = std::make_shared<SeenList>();
  seen->entries.reserve(w.seen_versions().size());
  for (const auto& v : w.seen_versions())
    seen->entries.push_back(
        {v.robot_id(), {v.plan_version(), v.executing_version(), v.step_index(), v.heard_tick()}});
  // Robots send their lists sorted; the lookups need it, whoever sent this one.
  const auto by_id = [](const auto& a, const auto& b) { return a.first < b.first; };
  if (!std::is_sorted(seen->entries.begin(), seen->entries.end(), by_id))
    std::sort(seen->entries.begin(), seen->entries.end(), by_id);
  m.seen = std::move(seen);
  return m;
}

mrp::msg::RobotState toWire(const agent::StateMsg& m) {
  mrp::msg::RobotState w;
  w.robot_id(m.robot);
  w.tick(m.tick);
  w.cell(m.cell);
  w.plan_version(m.plan_version);
  w.latest_plan_version(m.latest_plan_version);
  w.settled(m.settled);
  w.step_index(m.step_index);
  w.status(static_cast<mrp::msg::RobotStatus>(m.status));
  w.waiting().robot_id(m.waiting.robot);
  w.waiting().cell(m.waiting.cell);
  w.waiting().reason(static_cast<mrp::msg::WaitReason>(m.waiting.reason));
  w.waiting().ticks(m.waiting.ticks);
  w.target(m.target);
  w.repair_resolver(m.frozen_for.resolver);
  w.repair_seq(m.frozen_for.seq);
  std::vector<mrp::msg::SeenVersion> seen;
  if (m.seen) {
    seen.reserve(m.seen->entries.size());
    for (const auto& [robot, s] : m.seen->entries) {
      mrp::msg::SeenVersion v;
      v.robot_id(robot);
      v.plan_version(s.plan_version);
      v.executing_version(s.executing_version);
      v.step_index(s.step_index);
      v.heard_tick(s.heard_tick);
      seen.push_back(v);
    }
  }
  w.seen_versions(std::move(seen));
  return w;
}

agent::DeadReportMsg fromWire(const mrp::msg::DeadReport& w) {
  agent::DeadReportMsg m;
  m.reporter = w.reporter();
  m.dead.reserve(w.dead().size());
  for (const auto& d : w.dead()) {
    m.dead.push_back({d.robot_id(),
                      d.last_tick(),
                      {d.plan_version(), d.executing_version(), d.step_index()},
                      cellsOf(d.cells())});
  }
  return m;
}

mrp::msg::DeadReport toWire(const agent::DeadReportMsg& m) {
  mrp::msg::DeadReport w;
  w.reporter(m.reporter);
  for (const auto& d : m.dead) {
    mrp::msg::DeadRobot e;
    e.robot_id(d.robot);
    e.last_tick(d.last_tick);
    e.plan_version(d.knowledge.plan_version);
    e.executing_version(d.knowledge.executing_version);
    e.step_index(d.knowledge.step_index);
    e.cells(wireCells(d.cells));
    w.dead().push_back(std::move(e));
  }
  return w;
}

agent::ControlMsg fromWire(const mrp::msg::Control& w) {
  agent::ControlMsg m;
  m.command = static_cast<agent::ControlCommand>(static_cast<std::uint32_t>(w.command()));
  m.epoch_ms = w.epoch_ms();
  return m;
}

mrp::msg::Control toWire(const agent::ControlMsg& m) {
  mrp::msg::Control w;
  using Command = std::remove_cvref_t<decltype(w.command())>;
  w.command(static_cast<Command>(m.command));
  w.epoch_ms(m.epoch_ms);
  return w;
}

agent::PlanRequestMsg fromWire(const mrp::msg::PlanRequest& w) {
  return {w.robot_id(), w.start(), w.goal()};
}

mrp::msg::PlanRequest toWire(const agent::PlanRequestMsg& m) {
  mrp::msg::PlanRequest w;
  w.robot_id(m.robot);
  w.start(m.start);
  w.goal(m.goal);
  return w;
}

agent::CoordinatedPlanMsg fromWire(const mrp::msg::CoordinatedPlan& w) {
  return {w.robot_id(), w.solution_id(), w.robots_in_solution(), w.sum_of_costs(),
          cellsOf(w.cells())};
}

mrp::msg::CoordinatedPlan toWire(const agent::CoordinatedPlanMsg& m) {
  mrp::msg::CoordinatedPlan w;
  w.robot_id(m.robot);
  w.solution_id(m.solution_id);
  w.robots_in_solution(m.robots_in_solution);
  w.sum_of_costs(m.sum_of_costs);
  w.cells(wireCells(m.cells));
  return w;
}

MarketMessage fromWire(const mrp::msg::MarketMessage& w) {
  MarketMessage m;
  // Out-of-range kinds survive the cast and are rejected by MarketNode::check.
  m.kind = static_cast<MarketMsgKind>(w.kind());
  m.task = w.task_id();
  m.sender = w.sender();
  m.record = {w.epoch(), static_cast<RecordKind>(w.record_kind()), w.owner()};
  m.to = w.to();
  m.auction = w.auction();
  m.amount = w.amount();
  return m;
}

mrp::msg::MarketMessage toWire(const MarketMessage& m) {
  mrp::msg::MarketMessage w;
  w.kind(static_cast<std::uint32_t>(m.kind));
  w.task_id(m.task);
  w.sender(m.sender);
  w.epoch(m.record.epoch);
  w.record_kind(static_cast<std::uint32_t>(m.record.kind));
  w.owner(m.record.owner);
  w.to(m.to);
  w.auction(m.auction);
  w.amount(m.amount);
  return w;
}

agent::RepairMsg fromWire(const mrp::msg::Repair& w) {
  agent::RepairMsg m;
  m.kind = enumOf(w.kind(), agent::RepairKind::Release);
  m.id = {w.resolver_id(), w.seq()};
  m.members = {w.members().begin(), w.members().end()};
  m.first_tick = w.first_tick();
  m.paths.reserve(w.paths().size());
  for (const auto& p : w.paths())
    m.paths.push_back({p.robot_id(), cellsOf(p.cells())});
  return m;
}

mrp::msg::Repair toWire(const agent::RepairMsg& m) {
  mrp::msg::Repair w;
  w.resolver_id(m.id.resolver);
  w.seq(m.id.seq);
  w.kind(static_cast<mrp::msg::RepairKind>(m.kind));
  w.members({m.members.begin(), m.members.end()});
  w.first_tick(m.first_tick);
  std::vector<mrp::msg::RepairPath> paths;
  paths.reserve(m.paths.size());
  for (const auto& p : m.paths) {
    mrp::msg::RepairPath wp;
    wp.robot_id(p.robot);
    wp.cells(wireCells(p.cells));
    paths.push_back(std::move(wp));
  }
  w.paths(std::move(paths));
  return w;
}

agent::ObservationMsg fromWire(const mrp::msg::Observation& w) {
  agent::ObservationMsg m;
  m.robot = w.robot_id();
  m.seq = w.seq();
  m.from = w.from_cell();
  m.free = cellsOf(w.free_cells());
  m.blocked = cellsOf(w.blocked_cells());
  return m;
}

mrp::msg::Observation toWire(const agent::ObservationMsg& m) {
  mrp::msg::Observation w;
  w.robot_id(m.robot);
  w.seq(m.seq);
  w.from_cell(m.from);
  w.free_cells(wireCells(m.free));
  w.blocked_cells(wireCells(m.blocked));
  return w;
}

team::PerceptionSample fromWire(const mrp::msg::Perception& w) {
  team::PerceptionSample m;
  m.observer = w.observer();
  m.seen.tick = w.tick();
  for (const mrp::msg::SeenRobot& r : w.robots())
    m.seen.robots.push_back({r.robot_id(), cellsOf(r.cells()), r.alive(), r.follows_rule()});
  return m;
}

mrp::msg::Perception toWire(const team::PerceptionSample& m) {
  mrp::msg::Perception w;
  w.observer(m.observer);
  w.tick(m.seen.tick);
  for (const team::SeenRobot& r : m.seen.robots) {
    mrp::msg::SeenRobot s;
    s.robot_id(r.id);
    s.cells(wireCells(r.cells));
    s.alive(r.alive);
    s.follows_rule(r.follows_rule);
    w.robots().push_back(std::move(s));
  }
  return w;
}

team::TeamVote fromWire(const mrp::msg::TeamVote& w) {
  return {w.voter(), w.team(), w.candidate()};
}

mrp::msg::TeamVote toWire(const team::TeamVote& m) {
  mrp::msg::TeamVote w;
  w.voter(m.voter);
  w.team(m.team);
  w.candidate(m.candidate);
  return w;
}

}  // namespace mrp::dds
