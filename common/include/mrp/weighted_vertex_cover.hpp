// Minimum weighted vertex cover of an edge-weighted graph, the combination step of the WDG
// heuristic: integer vertex values x >= 0 with x_u + x_v >= w_uv on every edge, minimal sum.
#pragma once

#include <vector>

namespace mrp::cbs {

struct WeightedEdge {
  int u = 0;
  int v = 0;
  int w = 0;
};

/// Exact on connected components of at most `exact_limit` vertices; on larger ones the sum of a
/// greedy matching's weights, which is still a lower bound (so the heuristic stays admissible).
int minWeightedVertexCover(int vertices, const std::vector<WeightedEdge>& edges,
                           int exact_limit = 12);

}  // namespace mrp::cbs
