// A node of the CBS constraint tree (internal to the CBS, ECBS and EECBS searches). Nodes keep
// shared pointers to paths (children copy K pointers and replace the replanned ones) and only
// the constraints added at them; an agent's constraint table is rebuilt by walking up to the
// root.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "mrp/cbs_conflicts.hpp"
#include "mrp/mdd.hpp"

namespace mrp::cbs {

/// What the WDG heuristic learns about a pair of agents under their constraints at a node.
struct PairBound {
  int weight = 0;          // optimal joint cost minus the sum of their single optimal costs
  int single[2] = {0, 0};  // the single optimal costs of the pair's two agents
};

/// The list a bounded-suboptimal search took a node from (EECBS computes its WDG heuristic
/// only for nodes taken from CLEANUP, the lower-bound list).
enum class NodeSource : std::uint8_t { Cleanup, Open, Focal };

struct HlNode {
  const HlNode* parent = nullptr;
  std::vector<Constraint> constraints;  // added at this node (the root: the initial ones)
  std::vector<std::shared_ptr<const Path>> paths;
  std::vector<int> lbs;  // per-agent lower bounds on the optimal cost under the constraints
  std::vector<std::shared_ptr<const Mdd>> mdds;
  std::vector<AgentConflict> conflicts;
  std::map<std::pair<int, int>, PairBound> weights;  // WDG edges valid at this node
  std::int64_t g = 0;                                // sum of costs of the paths
  std::int64_t lb = 0;  // sum of lbs (equals g when every path is optimal: CBS)
  std::int64_t h = 0;   // admissible: f = lb + h bounds every solution below the node
  std::int64_t id = 0;
  bool h_computed = false;
  /// EECBS: d, the distance to go (conflicting pairs), and the inadmissible cost-to-go
  /// estimate, so that f^ = g + cost_to_go estimates the cost of the best solution below.
  int distance = 0;
  std::int64_t cost_to_go = 0;
  NodeSource source = NodeSource::Cleanup;
  std::int64_t f() const { return lb + h; }
  std::int64_t fHat() const { return g + cost_to_go; }
};

}  // namespace mrp::cbs
