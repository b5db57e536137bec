// The WDG heuristic (Li et al., IJCAI 2019), and EECBS's version of it for nodes whose paths
// are bounded-suboptimal (Li, Ruml and Koenig, AAAI 2021): with g the sum of the agents'
// low-level lower bounds lb_i, a node's solutions cost at least
//   sum_i lb_i + sum over agents i in a conflict of (opt_i - lb_i) + MVC(w),
// opt_i the single optimal cost and w_ab the pair's optimal joint cost minus opt_a + opt_b:
// every solution has c_i >= opt_i, and c_a + c_b >= opt_a + opt_b + w_ab, so the c_i - opt_i
// cover w. For CBS, lb_i = opt_i and it is the plain WDG.
#include <algorithm>
#include <set>

#include "cbs_search.hpp"
#include "mrp/weighted_vertex_cover.hpp"

namespace mrp::cbs {
namespace {

/// HL nodes a 2-agent CBS may expand for one WDG edge before it falls back to its lower bound.
constexpr std::int64_t kWdgNodeLimit = 64;

}  // namespace

std::optional<PairBound> Search::pairBound(HlNode& n, int a, int b) {
  // The sub-problem keeps everything that constrains a and b here; other agents' length
  // constraints become bans on their goals.
  std::vector<Constraint> sub;
  const int ids[2] = {a, b};
  for (const HlNode* p = &n; p != nullptr; p = p->parent) {
    for (const Constraint& c : p->constraints) {
      if (c.kind == ConstraintKind::LengthAtMost && c.agent != a && c.agent != b) {
        for (int k = 0; k < 2; ++k)
          sub.push_back(Constraint::range(k, c.cell, c.t, kForever));
        continue;
      }
      if (c.kind == ConstraintKind::Positive && c.agent != a && c.agent != b) {
        for (int k = 0; k < 2; ++k)
          sub.push_back(Constraint::vertex(k, c.cell, c.t));
        continue;
      }
      for (int k = 0; k < 2; ++k) {
        if (c.agent == ids[k]) {
          Constraint copy = c;
          copy.agent = k;
          sub.push_back(copy);
        }
      }
    }
  }
  // Sibling and cousin nodes often pose the same sub-problem: the bound depends only on the two
  // agents and their constraints.
  std::sort(sub.begin(), sub.end());
  sub.erase(std::unique(sub.begin(), sub.end()), sub.end());
  auto memo_key = std::make_pair(std::make_pair(a, b), sub);
  if (const auto it = wdg_memo_.find(memo_key); it != wdg_memo_.end()) return it->second;
  CbsOptions sub_options = options_;
  sub_options.wdg_heuristic = false;
  sub_options.suboptimality = 1.0;  // the pair's optimum, also under EECBS
  sub_options.max_hl_nodes = kWdgNodeLimit;
  CbsStats sub_stats;
  Search search(grid_, distances_,
                {agents_[static_cast<std::size_t>(a)], agents_[static_cast<std::size_t>(b)]},
                std::move(sub), sub_options, deadline_, sub_stats, depth_ + 1);
  // CBS's paths are optimal already and make the sub-search's root; EECBS's are not.
  const std::vector<std::shared_ptr<const Path>> paths{n.paths[static_cast<std::size_t>(a)],
                                                       n.paths[static_cast<std::size_t>(b)]};
  const Outcome o = search.run(bounded() ? nullptr : &paths);
  ++stats_.wdg_subproblems;
  stats_.ll_expanded += sub_stats.ll_expanded;
  stats_.ll_searches += sub_stats.ll_searches;
  std::optional<PairBound> result;
  if (o.status != PlanStatus::NoPath && search.rootCosts().size() == 2) {
    PairBound pb;
    pb.single[0] = search.rootCosts()[0];
    pb.single[1] = search.rootCosts()[1];
    const std::int64_t bound = o.status == PlanStatus::Solved ? o.cost : o.lower_bound;
    pb.weight = static_cast<int>(std::max<std::int64_t>(0, bound - pb.single[0] - pb.single[1]));
    result = pb;
  } else if (o.status != PlanStatus::NoPath) {  // out of time before the root: no information
    PairBound pb;
    pb.single[0] = n.lbs[static_cast<std::size_t>(a)];
    pb.single[1] = n.lbs[static_cast<std::size_t>(b)];
    result = pb;
  }
  if (!deadline_.expired()) wdg_memo_.emplace(std::move(memo_key), result);
  return result;
}

bool Search::computeHeuristic(HlNode& n) {
  n.h_computed = true;
  std::set<std::pair<int, int>> pairs;
  for (const AgentConflict& c : n.conflicts)
    pairs.emplace(std::min(c.a, c.b), std::max(c.a, c.b));
  std::vector<WeightedEdge> edges;
  std::vector<int> single(n.lbs);  // opt_i for the agents in a conflict, lb_i for the others
  for (const auto& pair : pairs) {
    auto it = n.weights.find(pair);
    if (it == n.weights.end()) {
      const std::optional<PairBound> pb = pairBound(n, pair.first, pair.second);
      if (!pb) return false;
      it = n.weights.emplace(pair, *pb).first;
    }
    const PairBound& pb = it->second;
    edges.push_back({pair.first, pair.second, pb.weight});
    for (int k = 0; k < 2; ++k) {
      const auto agent = static_cast<std::size_t>(k == 0 ? pair.first : pair.second);
      single[agent] = std::max(single[agent], pb.single[k]);
    }
  }
  std::int64_t raise = 0;  // sum of opt_i - lb_i: zero for CBS
  for (std::size_t i = 0; i < single.size(); ++i)
    raise += single[i] - n.lbs[i];
  n.h = std::max<std::int64_t>(n.h, raise + minWeightedVertexCover(size(), edges));
  return true;
}

}  // namespace mrp::cbs
