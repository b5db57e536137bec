// The central planner of the coordinator (docs/design.md section 6): an optimal (CBS) or bounded-
// suboptimal (EECBS) plan when the fleet is small enough to get one in time, else a complete
// one from LaCAM (Okumura, AAAI 2023), whose first solution for a thousand robots takes about a
// second. Every plan it returns has passed the validator.
#pragma once

#include <string>

#include "mrp/deadline.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/instance.hpp"
#include "mrp/plan_result.hpp"

namespace mrp {

enum class CentralSolver {
  Auto,  // CBS / EECBS within a share of the deadline, then LaCAM within the rest
  Cbs,   // CBS / EECBS only (nothing if it does not finish)
  Lacam  // LaCAM's first solution only
};
/// Parses "auto", "cbs" or "lacam"; throws std::invalid_argument otherwise.
CentralSolver parseCentralSolver(const std::string& name);

struct CentralOptions {
  CentralSolver solver = CentralSolver::Auto;
  /// Suboptimality bound of the CBS stage: 1 is CBS, > 1 is EECBS.
  double w = 1.0;
  /// Auto: the share of the deadline the CBS stage may use.
  double cbs_share = 0.5;
  /// The CBS stage's high-level node budget (< 0: none), so tests need no clock.
  std::int64_t cbs_max_hl_nodes = -1;
};

struct CentralPlan {
  MultiAgentResult plan;
  /// Which stage produced the plan: "cbs", "eecbs", "lacam", or "" if none did.
  std::string solver;
};

CentralPlan planCentrally(const Instance& instance, DistanceCache& distances,
                          const CentralOptions& options, const Deadline& deadline);

}  // namespace mrp
