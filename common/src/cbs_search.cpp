// The CBS / ECBS / EECBS high level: the root, children, expansion with bypass, the main loop.
#include "cbs_search.hpp"

#include <algorithm>
#include <array>

#include "mrp/cbs_low_level.hpp"

namespace mrp::cbs {

Search::Search(const Grid& grid, DistanceCache& distances, std::vector<AgentInfo> agents,
               std::vector<Constraint> initial, const CbsOptions& options, const Deadline& deadline,
               CbsStats& stats, int depth)
    : grid_(grid),
      distances_(distances),
      agents_(std::move(agents)),
      initial_(std::move(initial)),
      options_(options),
      deadline_(deadline),
      stats_(stats),
      w_(std::max(1.0, options.suboptimality)),
      mode_(options.suboptimality <= 1.0  ? HlOpen::Mode::BestFirst
            : options.explicit_estimation ? HlOpen::Mode::ExplicitEstimation
                                          : HlOpen::Mode::Focal),
      depth_(depth) {
  if (mode_ == HlOpen::Mode::Focal) {  // ECBS as in Barer et al.: target reasoning only
    options_.prioritize_conflicts = false;
    options_.bypass = false;
    options_.wdg_heuristic = false;
    options_.rectangle_reasoning = false;
    options_.corridor_reasoning = false;
    options_.disjoint_splitting = false;
  }
  if (bounded()) options_.conflict_avoidance = true;  // the focal lists order by conflicts
}

ConstraintTable Search::table(const HlNode& n, int agent) const {
  ConstraintTable t(agent, agents_[static_cast<std::size_t>(agent)].goal);
  for (const HlNode* p = &n; p != nullptr; p = p->parent) {
    for (const Constraint& c : p->constraints) {
      if (appliesTo(c, agent)) t.add(c);
    }
  }
  return t;
}

Replan Search::replan(HlNode& n, int agent, const ConstraintTable& t) {
  const auto i = static_cast<std::size_t>(agent);
  // One table per thread and nesting depth (the search, its WDG sub-searches), holding the
  // paths of the last search that used it: brought up to date with this node's paths (all but
  // the agent's own) by taking out and adding only the paths that differ, which after the
  // sibling or parent is a few of them.
  struct CatCache {
    std::uint64_t owner = 0;
    std::vector<std::shared_ptr<const Path>> paths;  // held, so pointers stay unique
    ConflictAvoidanceTable cat;
  };
  thread_local std::array<CatCache, 2> caches;
  CatCache& cache = caches[static_cast<std::size_t>(std::min(depth_, 1))];
  if (options_.conflict_avoidance) {
    if (cache.owner != serial_ || cache.paths.size() != n.paths.size()) {
      cache.owner = serial_;
      cache.cat.reset(grid_.size());
      cache.paths.assign(n.paths.size(), nullptr);
    }
    for (std::size_t j = 0; j < n.paths.size(); ++j) {
      const std::shared_ptr<const Path>& want = j == i ? nullptr : n.paths[j];
      if (cache.paths[j] == want) continue;
      if (cache.paths[j]) cache.cat.removePath(*cache.paths[j]);
      if (want) cache.cat.addPath(*want);
      cache.paths[j] = want;
    }
  }
  LowLevelResult r = planAgent(grid_, *agents_[i].h, agents_[i].start, t,
                               options_.conflict_avoidance ? &cache.cat : nullptr, w_, deadline_);
  stats_.ll_expanded += r.expansions;
  ++stats_.ll_searches;
  if (r.status == PlanStatus::Timeout) return Replan::Timeout;
  if (!r.solved()) return Replan::NoPath;
  n.lbs[i] = std::max(n.lbs[i], r.lower_bound);
  n.paths[i] = std::make_shared<const Path>(std::move(r.path));
  n.mdds[i].reset();
  return Replan::Ok;
}

void Search::finishNode(HlNode& n) const {
  n.g = 0;
  n.lb = 0;
  for (int i = 0; i < size(); ++i) {
    n.g += pathCost(*n.paths[static_cast<std::size_t>(i)]);
    n.lb += n.lbs[static_cast<std::size_t>(i)];
  }
}

void Search::allConflicts(HlNode& n) const {
  n.conflicts.clear();
  for (int a = 0; a < size(); ++a) {
    for (int b = a + 1; b < size(); ++b)
      findConflicts(a, b, *n.paths[static_cast<std::size_t>(a)],
                    *n.paths[static_cast<std::size_t>(b)], n.conflicts);
  }
}

namespace {

/// EECBS's distance to go: the number of pairs of agents in conflict.
int conflictingPairs(const std::vector<AgentConflict>& conflicts) {
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(conflicts.size());
  for (const AgentConflict& c : conflicts)
    pairs.emplace_back(std::min(c.a, c.b), std::max(c.a, c.b));
  std::sort(pairs.begin(), pairs.end());
  return static_cast<int>(std::unique(pairs.begin(), pairs.end()) - pairs.begin());
}

}  // namespace

std::unique_ptr<HlNode> Search::makeRoot(
    const std::vector<std::shared_ptr<const Path>>* initial_paths, Outcome& out) {
  auto root = std::make_unique<HlNode>();
  root->constraints = initial_;
  root->paths.resize(agents_.size());
  root->lbs.assign(agents_.size(), 0);
  root->mdds.resize(agents_.size());
  root->id = next_id_++;
  for (int i = 0; i < size(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (initial_paths != nullptr) {
      root->paths[k] = (*initial_paths)[k];
      root->lbs[k] = pathCost(*root->paths[k]);
      continue;
    }
    const Replan r = replan(*root, i, table(*root, i));
    if (r != Replan::Ok) {
      out.status = r == Replan::Timeout ? PlanStatus::Timeout : PlanStatus::NoPath;
      return nullptr;
    }
  }
  finishNode(*root);
  allConflicts(*root);
  root->distance = conflictingPairs(root->conflicts);
  root->h_computed = !options_.wdg_heuristic;
  for (const auto& p : root->paths)
    root_costs_.push_back(pathCost(*p));
  ++stats_.hl_generated;
  return root;
}

std::unique_ptr<HlNode> Search::child(const HlNode& parent, const std::vector<Constraint>& cs) {
  auto n = std::make_unique<HlNode>();
  n->parent = &parent;
  n->constraints = cs;
  n->paths = parent.paths;
  n->lbs = parent.lbs;
  n->mdds = parent.mdds;
  n->id = next_id_++;
  std::vector<char> affected(static_cast<std::size_t>(size()), 0);
  for (const Constraint& c : cs) {
    for (int i = 0; i < size(); ++i) {
      if (!appliesTo(c, i)) continue;
      const auto ii = static_cast<std::size_t>(i);
      if (c.kind == ConstraintKind::Positive && c.agent != i) {
        // Another agent's Positive only bans (cell, t): it changes nothing for an agent whose
        // path and MDD do not use that cell then.
        const bool uses = cellAt(*n->paths[ii], c.t) == c.cell ||
                          (n->mdds[ii] != nullptr && n->mdds[ii]->contains(c.t, c.cell));
        if (!uses) continue;
      }
      affected[ii] = 1;
    }
  }
  std::vector<int> replanned;
  for (int i = 0; i < size(); ++i) {
    if (!affected[static_cast<std::size_t>(i)]) continue;
    n->mdds[static_cast<std::size_t>(i)].reset();
    const ConstraintTable t = table(*n, i);
    if (t.satisfiedBy(*n->paths[static_cast<std::size_t>(i)])) continue;
    const Replan r = replan(*n, i, t);
    if (r == Replan::Timeout) timed_out_ = true;
    if (r != Replan::Ok) return nullptr;
    replanned.push_back(i);
  }
  finishNode(*n);
  std::vector<char> is_replanned(static_cast<std::size_t>(size()), 0);
  for (const int r : replanned)
    is_replanned[static_cast<std::size_t>(r)] = 1;
  for (const AgentConflict& c : parent.conflicts) {
    if (!is_replanned[static_cast<std::size_t>(c.a)] &&
        !is_replanned[static_cast<std::size_t>(c.b)]) {
      n->conflicts.push_back(c);
      if (affected[static_cast<std::size_t>(c.a)] || affected[static_cast<std::size_t>(c.b)])
        n->conflicts.back().cardinality = Cardinality::Unknown;  // an MDD may have changed
    }
  }
  for (const int r : replanned) {
    for (int j = 0; j < size(); ++j) {
      if (j == r || (is_replanned[static_cast<std::size_t>(j)] && j < r)) continue;
      findConflicts(r, j, *n->paths[static_cast<std::size_t>(r)],
                    *n->paths[static_cast<std::size_t>(j)], n->conflicts);
    }
  }
  for (const auto& [pair, weight] : parent.weights) {
    if (!affected[static_cast<std::size_t>(pair.first)] &&
        !affected[static_cast<std::size_t>(pair.second)]) {
      n->weights.emplace(pair, weight);
    }
  }
  n->distance = conflictingPairs(n->conflicts);
  if (options_.wdg_heuristic) {
    n->h = std::max<std::int64_t>(0, parent.f() - n->lb);  // pathmax until it is computed
  } else {
    n->h_computed = true;
  }
  if (mode_ == HlOpen::Mode::ExplicitEstimation) estimate(*n);
  ++stats_.hl_generated;
  return n;
}

bool Search::bypass(HlNode& n, const AgentConflict& conflict, const Children& children,
                    std::int64_t lower_bound) {
  if (!options_.bypass) return false;
  HlNode* best = nullptr;
  if (!bounded()) {
    if (conflict.cardinality == Cardinality::Cardinal) return false;
    for (const auto& c : children) {
      if (c && c->g == n.g && c->conflicts.size() < n.conflicts.size() &&
          (!best || c->conflicts.size() < best->conflicts.size())) {
        best = c.get();
      }
    }
  } else {
    // EECBS: not for nodes taken to raise the lower bound; each new path must keep within w
    // of its agent's bound at n, since n keeps its bounds.
    if (n.source == NodeSource::Cleanup) return false;
    for (const auto& c : children) {
      if (!c || static_cast<double>(c->g) > w_ * static_cast<double>(lower_bound) + 1e-9 ||
          c->distance >= n.distance) {
        continue;
      }
      bool within = true;
      for (std::size_t i = 0; i < n.paths.size() && within; ++i) {
        within = n.paths[i] == c->paths[i] || static_cast<double>(pathCost(*c->paths[i])) <=
                                                  w_ * static_cast<double>(n.lbs[i]) + 1e-9;
      }
      if (within) {
        best = c.get();
        break;
      }
    }
  }
  if (best == nullptr) return false;
  // The child's paths satisfy n's constraints too. CBS: they cost the same (each replanned
  // agent's cost can only have risen, and their sum did not), so n's bounds stay valid;
  // EECBS keeps n's bounds, which hold for n's constraints.
  ++stats_.bypasses;
  for (std::size_t i = 0; i < n.paths.size(); ++i) {
    if (n.paths[i] != best->paths[i]) {
      n.paths[i] = best->paths[i];
      if (!bounded()) n.lbs[i] = best->lbs[i];
      n.mdds[i].reset();
    }
  }
  n.g = best->g;
  n.conflicts = std::move(best->conflicts);
  for (auto& c : n.conflicts)
    c.cardinality = Cardinality::Unknown;
  n.distance = best->distance;
  n.cost_to_go = std::max(best->cost_to_go, n.f() - n.g);
  return true;
}

Search::Expansion Search::expand(HlNode& n, Children& children, std::int64_t lower_bound) {
  // Bypasses are adopted in place and the node is split again, as one expansion (CBSH2-RTC
  // counts them so too).
  for (;;) {
    if (n.conflicts.empty()) return Expansion::Solution;
    const AgentConflict conflict = chooseAndSplit(n);
    children[0] = child(n, conflict.first);
    children[1] = child(n, conflict.second);
    if (timed_out_) return Expansion::Timeout;
    if (!bypass(n, conflict, children, lower_bound)) return Expansion::Children;
  }
}

void Search::estimate(HlNode& n) const {
  n.cost_to_go = 0;
  if (errors_ > 0) {
    // The cost added per step towards a solution, over the steps a conflict really takes.
    const double e = static_cast<double>(errors_);
    const double per_conflict =
        e <= distance_errors_ ? cost_errors_ / e * 10.0 : cost_errors_ / (e - distance_errors_);
    n.cost_to_go = static_cast<std::int64_t>(n.distance * per_conflict);
  }
  n.cost_to_go = std::max(n.cost_to_go, n.f() - n.g);  // f^ >= f
}

void Search::learn(const HlNode& n, const Children& children) {
  const HlNode* best = nullptr;
  for (const auto& c : children) {
    if (c && (!best || c->fHat() < best->fHat() ||
              (c->fHat() == best->fHat() && c->distance < best->distance))) {
      best = c.get();
    }
  }
  if (best == nullptr) return;
  distance_errors_ += 1.0 + best->distance - n.distance;
  cost_errors_ += static_cast<double>(best->g - n.g);
  ++errors_;
}

Outcome Search::run(const std::vector<std::shared_ptr<const Path>>* initial_paths) {
  Outcome out;
  std::unique_ptr<HlNode> root = makeRoot(initial_paths, out);
  if (!root) return out;
  const HlNode* root_node = root.get();
  HlOpen open(mode_, w_);
  open.push(root.get());
  std::vector<std::unique_ptr<HlNode>> nodes;
  nodes.push_back(std::move(root));
  bool root_seen = false;
  const auto solution = [&](const HlNode& n) {
    out.status = PlanStatus::Solved;
    out.cost = n.g;
    out.lower_bound = bounded() ? std::min(n.g, open.poppedLowerBound()) : n.g;
    for (const auto& p : n.paths)
      out.paths.push_back(*p);
    return out;
  };
  while (!open.empty()) {
    if (deadline_.expired() || timed_out_ ||
        (options_.max_hl_nodes >= 0 && stats_.hl_expanded >= options_.max_hl_nodes)) {
      out.status = PlanStatus::Timeout;
      out.lower_bound = open.lowerBound();
      return out;
    }
    HlNode* n = open.pop();
    // EECBS computes the expensive heuristic only for nodes that may raise the lower bound.
    const bool informed = mode_ != HlOpen::Mode::ExplicitEstimation || n == root_node ||
                          n->source == NodeSource::Cleanup;
    if (!n->h_computed && informed) {
      const std::int64_t before = n->f();
      if (!computeHeuristic(*n)) continue;  // a pair of its agents cannot be solved
      n->cost_to_go = std::max(n->cost_to_go, n->f() - n->g);
      if (n->f() > before || mode_ == HlOpen::Mode::ExplicitEstimation) {
        open.push(n);
        continue;
      }
    }
    if (!root_seen) {  // the first node expanded is the root, with its heuristic
      root_seen = true;
      stats_.root_lower_bound = n->f();
    }
    if (n->conflicts.empty()) return solution(*n);
    ++stats_.hl_expanded;
    if (bounded()) {
      ++(n->source == NodeSource::Cleanup ? stats_.expanded_cleanup
         : n->source == NodeSource::Open  ? stats_.expanded_open
                                          : stats_.expanded_focal);
    }
    Children children;
    const Expansion e = expand(*n, children, open.poppedLowerBound());
    if (e == Expansion::Timeout) continue;
    if (e == Expansion::Solution) return solution(*n);
    if (mode_ == HlOpen::Mode::ExplicitEstimation) learn(*n, children);
    for (auto& c : children) {
      if (!c) continue;
      open.push(c.get());
      nodes.push_back(std::move(c));
    }
    // Expanded: only its constraints (and path pointers, for the children) are needed.
    n->conflicts.clear();
    n->conflicts.shrink_to_fit();
    n->mdds.clear();
    n->weights.clear();
    n->paths.clear();
    n->lbs.clear();
  }
  out.status = PlanStatus::NoPath;
  return out;
}

}  // namespace mrp::cbs
