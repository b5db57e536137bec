#include "mrp/weighted_vertex_cover.hpp"

#include <algorithm>
#include <functional>

namespace mrp::cbs {
namespace {

int greedyMatchingBound(std::vector<WeightedEdge> edges, int vertices) {
  std::sort(edges.begin(), edges.end(),
            [](const WeightedEdge& x, const WeightedEdge& y) { return x.w > y.w; });
  std::vector<char> used(static_cast<std::size_t>(vertices), 0);
  int sum = 0;
  for (const auto& e : edges) {
    if (used[static_cast<std::size_t>(e.u)] || used[static_cast<std::size_t>(e.v)]) continue;
    used[static_cast<std::size_t>(e.u)] = used[static_cast<std::size_t>(e.v)] = 1;
    sum += e.w;
  }
  return sum;
}

/// Branch and bound over the values of the component's vertices, highest degree first.
int exactCover(const std::vector<int>& members, const std::vector<WeightedEdge>& edges,
               int vertices) {
  const std::size_t m = members.size();
  std::vector<int> local(static_cast<std::size_t>(vertices), -1);
  std::vector<int> degree(m, 0);
  for (std::size_t i = 0; i < m; ++i)
    local[static_cast<std::size_t>(members[i])] = static_cast<int>(i);
  std::vector<std::vector<std::pair<int, int>>> adj(m);  // (neighbour, weight)
  for (const auto& e : edges) {
    const int a = local[static_cast<std::size_t>(e.u)];
    const int b = local[static_cast<std::size_t>(e.v)];
    adj[static_cast<std::size_t>(a)].emplace_back(b, e.w);
    adj[static_cast<std::size_t>(b)].emplace_back(a, e.w);
  }
  std::vector<int> order(m);
  for (std::size_t i = 0; i < m; ++i)
    order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int x, int y) {
    return adj[static_cast<std::size_t>(x)].size() > adj[static_cast<std::size_t>(y)].size();
  });
  std::vector<int> value(m, -1);
  int best = 0;
  for (const auto& e : edges)
    best += e.w;  // x_u = w on every edge's first vertex is always feasible
  std::function<void(std::size_t, int)> dfs = [&](std::size_t k, int cost) {
    if (cost >= best) return;
    if (k == m) {
      best = cost;
      return;
    }
    const auto v = static_cast<std::size_t>(order[k]);
    int lo = 0;
    int hi = 0;
    for (const auto& [n, w] : adj[v]) {
      hi = std::max(hi, w);
      if (value[static_cast<std::size_t>(n)] >= 0)
        lo = std::max(lo, w - value[static_cast<std::size_t>(n)]);
    }
    for (int x = lo; x <= hi; ++x) {
      value[v] = x;
      dfs(k + 1, cost + x);
    }
    value[v] = -1;
  };
  dfs(0, 0);
  return best;
}

}  // namespace

int minWeightedVertexCover(int vertices, const std::vector<WeightedEdge>& edges, int exact_limit) {
  // Connected components by union-find over the positive edges.
  std::vector<int> parent(static_cast<std::size_t>(vertices));
  for (int i = 0; i < vertices; ++i)
    parent[static_cast<std::size_t>(i)] = i;
  std::function<int(int)> find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  };
  std::vector<WeightedEdge> positive;
  for (const auto& e : edges) {
    if (e.w <= 0) continue;
    positive.push_back(e);
    parent[static_cast<std::size_t>(find(e.u))] = find(e.v);
  }
  std::vector<std::vector<int>> members(static_cast<std::size_t>(vertices));
  std::vector<std::vector<WeightedEdge>> component_edges(static_cast<std::size_t>(vertices));
  for (const auto& e : positive)
    component_edges[static_cast<std::size_t>(find(e.u))].push_back(e);
  std::vector<char> listed(static_cast<std::size_t>(vertices), 0);
  for (const auto& e : positive) {
    for (const int x : {e.u, e.v}) {
      if (!listed[static_cast<std::size_t>(x)]) {
        listed[static_cast<std::size_t>(x)] = 1;
        members[static_cast<std::size_t>(find(x))].push_back(x);
      }
    }
  }
  int total = 0;
  for (int r = 0; r < vertices; ++r) {
    const auto& es = component_edges[static_cast<std::size_t>(r)];
    if (es.empty()) continue;
    const auto& ms = members[static_cast<std::size_t>(r)];
    total += static_cast<int>(ms.size()) <= exact_limit ? exactCover(ms, es, vertices)
                                                        : greedyMatchingBound(es, vertices);
  }
  return total;
}

}  // namespace mrp::cbs
