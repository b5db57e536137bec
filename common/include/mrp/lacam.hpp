// LaCAM*: Lazy Constraints Addition search for MAPF (Okumura, "LaCAM: Search-Based Algorithm for
// Quick Multi-Agent Pathfinding", AAAI 2023; "Improving LaCAM for Scalable Eventually Optimal
// Multi-Agent Pathfinding", IJCAI 2023). Complete, and eventually optimal for the sum of loss.
//
// The search runs over configurations (where every agent is). Each high-level node owns a tree
// of low-level constraints ("agent i goes to v next", one agent more per level, in the node's
// priority order), expanded lazily breadth-first; each time a node is visited its next
// constraint set is taken and PIBT (mrp/pibt.hpp) completes it into a successor configuration.
// OPEN is a stack (depth first towards the goals, so the first solution comes fast); a
// configuration seen before is not added again but linked, and its cost updated through the
// links (LaCAM*'s rewiring). After the first solution the search goes on, pruning nodes whose
// f is not below the best solution's, until OPEN is empty (the solution is then optimal) or
// the deadline.
//
// Its cost is the sum of loss, lacam3's: every action that is not staying at one's goal costs
// 1. It equals the sum of costs (mrp's, docs/design.md section 1) except for waits at a goal that
// the agent leaves again, which the sum of costs counts and the sum of loss does not, so the
// optimum of one may differ from the other's; the result reports both.
#pragma once

#include <cstdint>

#include "mrp/deadline.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/instance.hpp"
#include "mrp/plan_result.hpp"
#include "mrp/space_utilization.hpp"

namespace mrp {

struct LacamOptions {
  /// LaCAM*: improve the first solution until it is proven optimal or the deadline.
  bool anytime = true;
  /// PIBT's swap emulation (LaCAM*, after push-and-swap): needed on corridors and dead ends.
  bool swap = true;
  /// PIBT runs per successor, the best kept (lacam3's Monte-Carlo configuration generator).
  int pibt_runs = 10;
  /// Guide PIBT along SUO paths (mrp/space_utilization.hpp), computed first within half the
  /// time left and this margin over each agent's distance.
  bool space_utilization = true;
  int space_utilization_margin = 10;
  /// After a solution: sometimes restart from the start configuration, or from a random node
  /// of OPEN, when a known configuration is reached (LaCAM*'s random insertion), so the
  /// improving search does not stay in one part of the graph.
  double restart_probability = 0.1;
  double random_node_probability = 0.01;
  std::uint64_t seed = 0;
  /// Successors in which robots rotate (mrp/rotation.hpp): allowed in MAPF, but a plan for
  /// precedence-based execution must have none.
  bool rotations = true;
  /// Search iterations (configurations generated) before Timeout; < 0: none.
  std::int64_t max_iterations = -1;
};

struct LacamStats {
  std::int64_t iterations = 0;       // successor configurations asked of PIBT
  std::int64_t hl_nodes = 0;         // distinct configurations explored
  std::int64_t ll_nodes = 0;         // low-level constraint sets generated
  std::int64_t improvements = 0;     // better solutions after the first
  double first_solution_s = -1.0;    // CPU seconds to the first solution (-1: none)
  double space_utilization_s = 0.0;  // of them, computing the SUO paths
  std::int64_t space_utilization_collisions = -1;
  std::int64_t first_sum_of_costs = -1;
  std::int64_t first_sum_of_loss = -1;
  std::int64_t sum_of_loss = -1;  // of the returned solution
  /// OPEN ran empty: the sum of loss is optimal (or, with no solution, there is none).
  bool exhausted = false;
  double runtime_s = 0.0;
};

struct LacamResult {
  MultiAgentResult plan;
  LacamStats stats;
};

/// Sum of loss of paths that start at tick 0 (every step of an agent costs 1 except a wait on
/// its goal), the cost LaCAM* minimises.
std::int64_t sumOfLoss(const Instance& instance, const std::vector<Path>& paths);

/// Solved with the best solution found by the deadline; NoPath if the search proved there is
/// none; Timeout if it found none in time.
LacamResult solveLacam(const Instance& instance, DistanceCache& distances,
                       const LacamOptions& options = {},
                       const Deadline& deadline = Deadline::never());

}  // namespace mrp
