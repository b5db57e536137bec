// Conflict-Based Search (Sharon et al., AIJ 2015), optimal for sum of costs, with the high-level
// improvements of ICBS and CBSH2-RTC, each switchable for ablation; and its bounded-suboptimal
// versions: EECBS (Li, Ruml and Koenig, AAAI 2021; see mrp/eecbs.hpp), with the same
// reasoning, and ECBS (Barer et al., SoCS 2014), focal search at both levels.
#pragma once

#include <array>
#include <cstdint>

#include "mrp/cbs_conflicts.hpp"
#include "mrp/deadline.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/instance.hpp"
#include "mrp/plan_result.hpp"

namespace mrp {

struct CbsOptions {
  /// ICBS (Boyarski et al., IJCAI 2015): classify conflicts with MDDs, split cardinal first.
  bool prioritize_conflicts = true;
  /// Bypass (Boyarski et al., SoCS 2015): adopt a child's path of equal cost and fewer conflicts.
  bool bypass = true;
  /// Low-level ties are broken towards fewer conflicts with the other agents' paths.
  bool conflict_avoidance = true;
  /// WDG heuristic (Li et al., IJCAI 2019): pairwise cost increases, solved by a 2-agent CBS,
  /// combined by a minimum weighted vertex cover.
  bool wdg_heuristic = true;
  /// Target reasoning (Li et al., AIJ 2021): target conflicts split on the goal agent's length.
  bool target_reasoning = true;
  /// Rectangle reasoning (Li et al., AAAI 2019 and AIJ 2021): a vertex conflict of two agents
  /// whose paths cross a rectangle monotonically is split with barrier constraints at its far
  /// borders, when a barrier raises an agent's cost. Entries may lie after the start if every
  /// path that violates a barrier cell must pass them: checked on the static shortest-path DAG
  /// or on the agent's MDD at the node (see mrp/cbs_rectangle.hpp).
  bool rectangle_reasoning = true;
  /// Corridor reasoning (Li et al., AIJ 2021): vertex and swap conflicts inside a chain of
  /// degree-2 cells, and pseudo-corridors (two agents passing each other over one edge on cells
  /// every optimal path of theirs uses), are split with range constraints on the exits (see
  /// mrp/cbs_corridor.hpp).
  bool corridor_reasoning = true;
  /// Disjoint splitting (Li et al., ICAPS 2019): a vertex conflict of a and b at (v, t) is split
  /// into "a is at v at t" (so nobody else is) and "a is not at v at t", so the children's
  /// solution sets are disjoint. Edge conflicts split as usual. On the benchmark suite it
  /// solved one run more and was 0.73x as fast (geometric mean, docs/benchmarks.md).
  bool disjoint_splitting = true;
  /// Suboptimality bound w: 1 is CBS; w > 1 finds a sum of costs <= w * optimal, with EECBS
  /// (explicit_estimation) or else ECBS, which ignores the ICBS, bypass, WDG, rectangle,
  /// corridor and disjoint switches (target reasoning still applies). Both always count
  /// conflicts in the low level: their focal lists need them.
  double suboptimality = 1.0;
  /// w > 1: EECBS's explicit estimation search at the high level (else ECBS's focal search).
  bool explicit_estimation = true;
  /// High-level node budget (< 0: none); reaching it returns Timeout.
  std::int64_t max_hl_nodes = -1;

  static CbsOptions none() {
    return {false, false, false, false, false, false, false, false, 1.0, false, -1};
  }
  static CbsOptions ecbs(double w) {
    CbsOptions o;
    o.suboptimality = w;
    o.explicit_estimation = false;
    return o;
  }
  static CbsOptions eecbs(double w) {
    CbsOptions o;
    o.suboptimality = w;
    return o;
  }
};

struct CbsStats {
  std::int64_t hl_expanded = 0;
  std::int64_t hl_generated = 0;
  std::int64_t ll_expanded = 0;
  std::int64_t ll_searches = 0;
  std::int64_t bypasses = 0;
  std::int64_t wdg_subproblems = 0;  // 2-agent CBS runs for WDG edge weights
  double runtime_s = 0.0;
  /// f of the root, after its heuristic.
  std::int64_t root_lower_bound = 0;
  /// The best proven lower bound on the optimal sum of costs when the search stopped.
  std::int64_t lower_bound = 0;
  /// Conflicts split on, by ConflictKind, and how many of them were cardinal.
  std::array<std::int64_t, cbs::kConflictKinds> conflicts_split{};
  std::int64_t cardinal_splits = 0;
  /// Rectangle splits with an entry that is not an agent's start.
  std::int64_t inner_rectangle_splits = 0;
  /// Corridor splits on a pseudo-corridor (one edge between two open areas).
  std::int64_t pseudo_corridor_splits = 0;
  /// EECBS: nodes expanded from CLEANUP (to raise the bound), OPEN (best f^) and FOCAL (best d).
  std::int64_t expanded_cleanup = 0;
  std::int64_t expanded_open = 0;
  std::int64_t expanded_focal = 0;
};

struct CbsResult {
  MultiAgentResult plan;
  CbsStats stats;
};

/// CBS (options.suboptimality == 1), else EECBS or ECBS. The deadline is polled at both levels.
CbsResult solveCbs(const Instance& instance, DistanceCache& distances,
                   const CbsOptions& options = {}, const Deadline& deadline = Deadline::never());

}  // namespace mrp
