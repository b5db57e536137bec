// Values returned by planners: paths plus the statistics a benchmark reports.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mrp/path.hpp"

namespace mrp {

struct SearchStats {
  std::int64_t expansions = 0;
  std::int64_t generated = 0;
  double runtime_s = 0.0;

  SearchStats& operator+=(const SearchStats& o) {
    expansions += o.expansions;
    generated += o.generated;
    runtime_s += o.runtime_s;
    return *this;
  }
};

enum class PlanStatus { Solved, NoPath, Timeout };
const char* toString(PlanStatus s);

/// One robot's plan: path[k] is the cell at tick start_tick + k.
struct SingleAgentResult {
  PlanStatus status = PlanStatus::NoPath;
  Path path;
  int start_tick = 0;
  /// Tick at which the robot reaches its goal for the last time.
  int arrival_tick = -1;
  SearchStats stats;
  bool solved() const { return status == PlanStatus::Solved; }
};

/// A plan for a whole team, paths indexed like the instance's agents and starting at tick 0.
struct MultiAgentResult {
  PlanStatus status = PlanStatus::NoPath;
  std::vector<Path> paths;
  std::int64_t sum_of_costs = 0;
  int makespan = 0;
  SearchStats stats;
  /// Human-readable reason when not solved, e.g. "robot 7: no path".
  std::string failure;
  /// Prioritized planning: how many times the order was changed and planning started over.
  int restarts = 0;
  /// One line each: what the caller should know even when solved (e.g. the instance is not
  /// well-formed, so revised prioritized planning fell back to plain ordering).
  std::vector<std::string> warnings;
  bool solved() const { return status == PlanStatus::Solved; }
};

}  // namespace mrp
