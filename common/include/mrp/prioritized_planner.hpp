// In-process prioritized planning (the lecture's "for i = 1..N plan R_i avoiding R_1..R_{i-1}"),
// the reference that the decentralized agents must reproduce.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "mrp/deadline.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/instance.hpp"
#include "mrp/plan_result.hpp"
#include "mrp/single_agent_planner.hpp"

namespace mrp {

enum class PriorityOrder {
  ById,                 // lower robot id = higher priority
  LongestDistanceFirst  // larger start-goal distance = higher priority, ties by id
};
/// Parses "id" or "longest_first"; throws std::invalid_argument otherwise.
PriorityOrder parsePriorityOrder(std::string_view name);
const char* toString(PriorityOrder order);

struct PrioritizedOptions {
  PriorityOrder order = PriorityOrder::ById;
  SingleAgentAlgorithm algorithm = SingleAgentAlgorithm::Sipp;
  /// Revised prioritized planning (Cap et al. 2015): every robot also avoids the start cells of
  /// all lower-priority robots, which makes the method complete on well-formed instances (see
  /// wellFormedViolation). On others it can fail where plain ordering succeeds (a robot whose
  /// goal is a lower-priority robot's start can never arrive): then, with rpp_fallback, the
  /// same order is planned again without it, so RPP is never worse than plain ordering, and the
  /// result's warnings say so.
  bool avoid_lower_priority_starts = false;
  bool rpp_fallback = true;
  /// When a robot finds no path, move it to the front of the order and plan everyone again, up
  /// to this many times (0: plain prioritized planning, which is incomplete).
  int max_restarts = 0;
};

/// Indices into instance.agents, highest priority first.
std::vector<std::size_t> priorityOrder(const Instance& instance, DistanceCache& distances,
                                       PriorityOrder order);

/// Empty if the instance is well-formed (Cap et al.): every robot can go from its start to its
/// goal without entering any other robot's start or goal. Else why not, for one robot.
std::string wellFormedViolation(const Instance& instance);

/// Paths start at tick 0. Fails (NoPath) when a robot finds no path and no restart is left.
MultiAgentResult planPrioritized(const Instance& instance, DistanceCache& distances,
                                 const PrioritizedOptions& options,
                                 const Deadline& deadline = Deadline::never());

}  // namespace mrp
