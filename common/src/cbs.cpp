// The CBS / ECBS high level. Nodes keep shared pointers to paths (children copy K pointers and
// replace the replanned ones) and only the constraints added at them; an agent's constraint
// table is rebuilt by walking up to the root.
#include "mrp/cbs.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <queue>
#include <set>
#include <tuple>

#include "mrp/cbs_corridor.hpp"
#include "mrp/cbs_low_level.hpp"
#include "mrp/cbs_rectangle.hpp"
#include "mrp/mdd.hpp"
#include "mrp/weighted_vertex_cover.hpp"

namespace mrp {
namespace {

using namespace cbs;

/// HL nodes a 2-agent CBS may expand for one WDG edge before it falls back to its lower bound.
constexpr std::int64_t kWdgNodeLimit = 64;

struct AgentInfo {
  Cell start = kNoCell;
  Cell goal = kNoCell;
  const DistanceTable* h = nullptr;
};

struct HlNode {
  const HlNode* parent = nullptr;
  std::vector<Constraint> constraints;  // added at this node (the root: the initial ones)
  std::vector<std::shared_ptr<const Path>> paths;
  std::vector<int> lbs;  // per-agent low-level lower bounds (ECBS)
  std::vector<std::shared_ptr<const Mdd>> mdds;
  std::vector<AgentConflict> conflicts;
  std::map<std::pair<int, int>, int> weights;  // WDG edge weights valid at this node
  std::int64_t g = 0;
  std::int64_t h = 0;
  std::int64_t lb = 0;  // ECBS: sum of lbs
  std::int64_t id = 0;
  bool h_computed = false;
  std::int64_t f() const { return g + h; }
};

struct Outcome {
  PlanStatus status = PlanStatus::NoPath;
  std::vector<Path> paths;
  std::int64_t cost = 0;
  std::int64_t lower_bound = 0;
};

enum class Replan { Ok, NoPath, Timeout };

class Search {
 public:
  Search(const Grid& grid, DistanceCache& distances, std::vector<AgentInfo> agents,
         std::vector<Constraint> initial, const CbsOptions& options, const Deadline& deadline,
         CbsStats& stats)
      : grid_(grid),
        distances_(distances),
        agents_(std::move(agents)),
        initial_(std::move(initial)),
        options_(options),
        deadline_(deadline),
        stats_(stats),
        w_(std::max(1.0, options.suboptimality)),
        ecbs_(options.suboptimality > 1.0) {
    if (ecbs_) {
      options_.prioritize_conflicts = false;
      options_.bypass = false;
      options_.wdg_heuristic = false;
      options_.rectangle_reasoning = false;
      options_.corridor_reasoning = false;
      options_.disjoint_splitting = false;
      options_.conflict_avoidance = true;  // ECBS's focal lists order by conflicts
    }
  }

  Outcome run(const std::vector<std::shared_ptr<const Path>>* initial_paths);

 private:
  int size() const { return static_cast<int>(agents_.size()); }
  ConstraintTable table(const HlNode& n, int agent) const {
    ConstraintTable t(agent, agents_[static_cast<std::size_t>(agent)].goal);
    for (const HlNode* p = &n; p != nullptr; p = p->parent) {
      for (const Constraint& c : p->constraints) {
        if (appliesTo(c, agent)) t.add(c);
      }
    }
    return t;
  }
  Replan replan(HlNode& n, int agent, const ConstraintTable& t);
  void finishNode(HlNode& n) {
    n.g = 0;
    n.lb = 0;
    for (int i = 0; i < size(); ++i) {
      n.g += pathCost(*n.paths[static_cast<std::size_t>(i)]);
      n.lb += n.lbs[static_cast<std::size_t>(i)];
    }
  }
  void allConflicts(HlNode& n) const {
    n.conflicts.clear();
    for (int a = 0; a < size(); ++a) {
      for (int b = a + 1; b < size(); ++b)
        findConflicts(a, b, *n.paths[static_cast<std::size_t>(a)],
                      *n.paths[static_cast<std::size_t>(b)], n.conflicts);
    }
  }
  const Mdd& mdd(HlNode& n, int agent) {
    auto& slot = n.mdds[static_cast<std::size_t>(agent)];
    if (!slot) {
      const AgentInfo& info = agents_[static_cast<std::size_t>(agent)];
      slot = std::make_shared<const Mdd>(grid_, *info.h, info.start, table(n, agent),
                                         pathCost(*n.paths[static_cast<std::size_t>(agent)]));
    }
    return *slot;
  }
  /// Static distances from an agent's start (rectangle reasoning), looked up once per search.
  const DistanceTable& fromStart(int agent) {
    const DistanceTable*& slot = from_start_[static_cast<std::size_t>(agent)];
    if (slot == nullptr) slot = &distances_.get(agents_[static_cast<std::size_t>(agent)].start);
    return *slot;
  }
  /// Whether each barrier of rectangle conflict c raises its agent's cost (every path of its
  /// MDD meets the barrier).
  std::pair<bool, bool> barriersRaiseCost(HlNode& n, const AgentConflict& c) {
    return {mdd(n, c.first.front().agent).everyPathMeets(grid_, c.first),
            mdd(n, c.second.front().agent).everyPathMeets(grid_, c.second)};
  }
  void classify(HlNode& n, AgentConflict& c);
  /// Replaces vertex conflict c by a rectangle conflict whose split raises at least one
  /// agent's cost (its cardinality set from the MDDs); false if there is none.
  bool toRectangle(HlNode& n, AgentConflict& c);
  /// Replaces vertex or edge conflict c by a corridor conflict if there is one.
  bool toCorridor(HlNode& n, AgentConflict& c);
  bool pseudoCorridorWorthIt(HlNode& n, const AgentConflict& c);
  AgentConflict& choose(HlNode& n);
  void split(AgentConflict& c) const;
  /// The conflict to split n on, with its children's constraints (corridor and rectangle
  /// reasoning applied).
  AgentConflict chooseAndSplit(HlNode& n);
  /// Bypass: adopts a child's paths into n if one costs the same with fewer conflicts.
  bool bypass(HlNode& n, const AgentConflict& conflict,
              const std::unique_ptr<HlNode> (&children)[2]);
  enum class Expansion { Children, Solution, Timeout };
  Expansion expand(HlNode& n, std::unique_ptr<HlNode> (&children)[2]);
  /// nullptr if a replanned agent has no path; sets timed_out_ on a deadline.
  std::unique_ptr<HlNode> child(const HlNode& parent, const std::vector<Constraint>& cs);
  /// The WDG heuristic; false if a pair is proven to have no solution (prune the node).
  bool computeHeuristic(HlNode& n);
  /// Cost increase of a and b over their current costs, -1 if they cannot be solved together.
  int pairWeight(HlNode& n, int a, int b);

  static std::uint64_t nextSerial() {
    thread_local std::uint64_t serial = 0;
    return ++serial;
  }

  const std::uint64_t serial_ = nextSerial();  // tells the searches of a thread apart
  const Grid& grid_;
  DistanceCache& distances_;
  std::vector<AgentInfo> agents_;
  std::vector<const DistanceTable*> from_start_ = std::vector<const DistanceTable*>(agents_.size());
  std::vector<Constraint> initial_;
  CbsOptions options_;
  Deadline deadline_;
  CbsStats& stats_;
  double w_;
  bool ecbs_;
  bool timed_out_ = false;
  int depth_ = 0;  // 0: the search; 1: a WDG sub-search
  std::int64_t next_id_ = 0;
  std::map<std::pair<std::pair<int, int>, std::vector<Constraint>>, int> wdg_memo_;
};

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

void Search::classify(HlNode& n, AgentConflict& c) {
  if (c.cardinality != Cardinality::Unknown) return;
  if (c.kind == ConflictKind::Corridor) {  // an agent's constraints changed: look again
    c.kind = c.cell2 == kNoCell ? ConflictKind::Vertex : ConflictKind::Edge;
    c.first.clear();
    c.second.clear();
  }
  bool card_a = false;
  bool card_b = false;
  switch (c.kind) {
    case ConflictKind::Vertex:
      card_a = mdd(n, c.a).singleton(c.t, c.cell);
      card_b = mdd(n, c.b).singleton(c.t, c.cell);
      break;
    case ConflictKind::Edge:
      card_a = mdd(n, c.a).singleton(c.t, c.cell) && mdd(n, c.a).singleton(c.t + 1, c.cell2);
      card_b = mdd(n, c.b).singleton(c.t, c.cell2) && mdd(n, c.b).singleton(c.t + 1, c.cell);
      break;
    case ConflictKind::Target: {
      // a sits at its goal: keeping it off there at t >= its arrival lengthens its path.
      card_a = true;
      const Mdd& mb = mdd(n, c.b);
      card_b = c.t <= mb.cost() && mb.singleton(c.t, c.cell);
      break;
    }
    case ConflictKind::Rectangle:
      std::tie(card_a, card_b) = barriersRaiseCost(n, c);
      if (!card_a && !card_b) {  // both barriers can be slipped past now: back to the vertex
        c.kind = ConflictKind::Vertex;
        c.first.clear();
        c.second.clear();
        classify(n, c);
        return;
      }
      break;
    case ConflictKind::Corridor:
      break;
  }
  c.cardinality = card_a && card_b   ? Cardinality::Cardinal
                  : card_a || card_b ? Cardinality::SemiCardinal
                                     : Cardinality::NonCardinal;
  if (options_.corridor_reasoning && toCorridor(n, c)) return;
  if (c.kind == ConflictKind::Vertex && c.cardinality != Cardinality::Cardinal &&
      options_.rectangle_reasoning) {
    // One rectangle split resolves all the symmetric vertex conflicts inside it.
    AgentConflict rectangle = c;
    if (toRectangle(n, rectangle) && rectangle.cardinality <= c.cardinality)
      c = std::move(rectangle);
  }
}

bool Search::toCorridor(HlNode& n, AgentConflict& c) {
  if (c.kind != ConflictKind::Vertex && c.kind != ConflictKind::Edge) return false;
  const auto ia = static_cast<std::size_t>(c.a);
  const auto ib = static_cast<std::size_t>(c.b);
  const bool chain = mayBeCorridorConflict(grid_, c);
  const bool pseudo = pseudoCorridorWorthIt(n, c);
  if (!chain && !pseudo) return false;
  const ConstraintTable ta = table(n, c.a);
  const ConstraintTable tb = table(n, c.b);
  const CorridorAgent a{c.a, agents_[ia].start, n.paths[ia].get(), &ta};
  const CorridorAgent b{c.b, agents_[ib].start, n.paths[ib].get(), &tb};
  AgentConflict found;
  if (!(chain && findCorridorConflict(grid_, c, distances_, a, b, found)) &&
      !(pseudo && findPseudoCorridorConflict(grid_, c, distances_, a, b, found))) {
    return false;
  }
  found.cardinality = c.cardinality;  // as CBSH2-RTC: the conflict's own
  c = std::move(found);
  return true;
}

bool Search::pseudoCorridorWorthIt(HlNode& n, const AgentConflict& c) {
  Cell exit_a = kNoCell;
  Cell exit_b = kNoCell;
  const auto ia = static_cast<std::size_t>(c.a);
  const auto ib = static_cast<std::size_t>(c.b);
  if (!pseudoCorridorPassage(*n.paths[ia], *n.paths[ib], c, exit_a, exit_b)) return false;
  // Only where both agents' every optimal path makes this very pass (CBSH2-RTC's filter).
  const int first = c.kind == ConflictKind::Vertex ? c.t - 1 : c.t;
  for (const int agent : {c.a, c.b}) {
    const Mdd& m = mdd(n, agent);
    const Path& p = *n.paths[static_cast<std::size_t>(agent)];
    for (int t = first; t <= c.t + 1; ++t) {
      if (!m.singleton(t, cellAt(p, t))) return false;
    }
  }
  return true;
}

bool Search::toRectangle(HlNode& n, AgentConflict& c) {
  const auto ia = static_cast<std::size_t>(c.a);
  const auto ib = static_cast<std::size_t>(c.b);
  AgentConflict rectangle;
  if (!findRectangleConflict(grid_, c, {c.a, n.paths[ia].get(), &fromStart(c.a), &mdd(n, c.a)},
                             {c.b, n.paths[ib].get(), &fromStart(c.b), &mdd(n, c.b)}, rectangle)) {
    return false;
  }
  // A barrier that some optimal path slips past (a hole, or a route around the rectangle) does
  // not raise that agent's cost; if neither does, the split only multiplies the nodes.
  const auto [raise_first, raise_second] = barriersRaiseCost(n, rectangle);
  if (!raise_first && !raise_second) return false;
  rectangle.cardinality =
      raise_first && raise_second ? Cardinality::Cardinal : Cardinality::SemiCardinal;
  c = std::move(rectangle);
  return true;
}

AgentConflict Search::chooseAndSplit(HlNode& n) {
  AgentConflict conflict = choose(n);
  split(conflict);
  if (!options_.prioritize_conflicts) {  // with ICBS, classify() has tried these already
    const bool corridor = options_.corridor_reasoning && toCorridor(n, conflict);
    if (!corridor && options_.rectangle_reasoning && conflict.kind == ConflictKind::Vertex)
      toRectangle(n, conflict);
  }
  ++stats_.conflicts_split[static_cast<std::size_t>(conflict.kind)];
  if (conflict.cardinality == Cardinality::Cardinal) ++stats_.cardinal_splits;
  if (conflict.inner_entry) ++stats_.inner_rectangle_splits;
  if (conflict.pseudo_corridor) ++stats_.pseudo_corridor_splits;
  return conflict;
}

bool Search::bypass(HlNode& n, const AgentConflict& conflict,
                    const std::unique_ptr<HlNode> (&children)[2]) {
  if (!options_.bypass || conflict.cardinality == Cardinality::Cardinal) return false;
  HlNode* best = nullptr;
  for (const auto& c : children) {
    if (c && c->g == n.g && c->conflicts.size() < n.conflicts.size() &&
        (!best || c->conflicts.size() < best->conflicts.size())) {
      best = c.get();
    }
  }
  if (best == nullptr) return false;
  // The child's paths satisfy n's constraints too and cost the same (each replanned agent's
  // cost can only have risen, and their sum did not): adopt them; n's bound stays valid.
  ++stats_.bypasses;
  for (std::size_t i = 0; i < n.paths.size(); ++i) {
    if (n.paths[i] != best->paths[i]) {
      n.paths[i] = best->paths[i];
      n.lbs[i] = best->lbs[i];
      n.mdds[i].reset();
    }
  }
  n.conflicts = std::move(best->conflicts);
  for (auto& c : n.conflicts)
    c.cardinality = Cardinality::Unknown;
  return true;
}

Search::Expansion Search::expand(HlNode& n, std::unique_ptr<HlNode> (&children)[2]) {
  // Bypasses are adopted in place and the node is split again, as one expansion (CBSH2-RTC
  // counts them so too).
  for (;;) {
    if (n.conflicts.empty()) return Expansion::Solution;
    const AgentConflict conflict = chooseAndSplit(n);
    children[0] = child(n, conflict.first);
    children[1] = child(n, conflict.second);
    if (timed_out_) return Expansion::Timeout;
    if (!bypass(n, conflict, children)) return Expansion::Children;
  }
}

AgentConflict& Search::choose(HlNode& n) {
  // Cardinal first; among equals the symmetry-breaking kinds, whose one split replaces many
  // (target, corridor, rectangle, then the rest: CBSH2-RTC's order), then the earliest.
  auto kindRank = [](ConflictKind k) {
    switch (k) {
      case ConflictKind::Target:
        return 0;
      case ConflictKind::Corridor:
        return 1;
      case ConflictKind::Rectangle:
        return 2;
      default:
        return 3;
    }
  };
  auto rank = [&](const AgentConflict& c) {
    return std::make_tuple(static_cast<int>(c.cardinality), kindRank(c.kind), c.t, c.a, c.b);
  };
  AgentConflict* best = &n.conflicts.front();
  for (AgentConflict& c : n.conflicts) {
    if (options_.prioritize_conflicts) classify(n, c);
    if (rank(c) < rank(*best)) best = &c;
  }
  return *best;
}

void Search::split(AgentConflict& c) const {
  const auto set = [&c](const Constraint& first, const Constraint& second) {
    c.first = {first};
    c.second = {second};
  };
  switch (c.kind) {
    case ConflictKind::Vertex:
      if (options_.disjoint_splitting) {
        set(Constraint::positive(c.a, c.cell, c.t), Constraint::vertex(c.a, c.cell, c.t));
      } else {
        set(Constraint::vertex(c.a, c.cell, c.t), Constraint::vertex(c.b, c.cell, c.t));
      }
      break;
    case ConflictKind::Edge:
      set(Constraint::edge(c.a, c.cell, c.cell2, c.t), Constraint::edge(c.b, c.cell2, c.cell, c.t));
      break;
    case ConflictKind::Target:
      if (options_.target_reasoning) {
        // Either a reaches its goal for good after t, or by t and then nobody else enters it.
        set(Constraint::lengthAtLeast(c.a, c.cell, c.t + 1),
            Constraint::lengthAtMost(c.a, c.cell, c.t));
      } else {
        set(Constraint::vertex(c.a, c.cell, c.t), Constraint::vertex(c.b, c.cell, c.t));
      }
      break;
    case ConflictKind::Rectangle:
    case ConflictKind::Corridor:
      break;  // constraints were set when the conflict was built
  }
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
  if (options_.wdg_heuristic) {
    n->h = std::max<std::int64_t>(0, parent.f() - n->g);  // pathmax until it is computed
  } else {
    n->h_computed = true;
  }
  ++stats_.hl_generated;
  return n;
}

int Search::pairWeight(HlNode& n, int a, int b) {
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
  // Sibling and cousin nodes often pose the same sub-problem: the weight depends only on the two
  // agents and their constraints (their current costs are optimal under them).
  std::sort(sub.begin(), sub.end());
  sub.erase(std::unique(sub.begin(), sub.end()), sub.end());
  auto memo_key = std::make_pair(std::make_pair(a, b), sub);
  if (const auto it = wdg_memo_.find(memo_key); it != wdg_memo_.end()) return it->second;
  CbsOptions sub_options = options_;
  sub_options.wdg_heuristic = false;
  sub_options.max_hl_nodes = kWdgNodeLimit;
  CbsStats sub_stats;
  Search search(grid_, distances_,
                {agents_[static_cast<std::size_t>(a)], agents_[static_cast<std::size_t>(b)]},
                std::move(sub), sub_options, deadline_, sub_stats);
  search.depth_ = depth_ + 1;
  const std::vector<std::shared_ptr<const Path>> paths{n.paths[static_cast<std::size_t>(a)],
                                                       n.paths[static_cast<std::size_t>(b)]};
  const Outcome o = search.run(&paths);
  ++stats_.wdg_subproblems;
  stats_.ll_expanded += sub_stats.ll_expanded;
  stats_.ll_searches += sub_stats.ll_searches;
  int weight = -1;
  if (o.status != PlanStatus::NoPath) {
    const std::int64_t base = pathCost(*paths[0]) + pathCost(*paths[1]);
    const std::int64_t bound = o.status == PlanStatus::Solved ? o.cost : o.lower_bound;
    weight = static_cast<int>(std::max<std::int64_t>(0, bound - base));
  }
  if (!deadline_.expired()) wdg_memo_.emplace(std::move(memo_key), weight);
  return weight;
}

bool Search::computeHeuristic(HlNode& n) {
  n.h_computed = true;
  std::set<std::pair<int, int>> pairs;
  for (const AgentConflict& c : n.conflicts)
    pairs.emplace(std::min(c.a, c.b), std::max(c.a, c.b));
  std::vector<WeightedEdge> edges;
  for (const auto& pair : pairs) {
    auto it = n.weights.find(pair);
    if (it == n.weights.end()) {
      const int w = pairWeight(n, pair.first, pair.second);
      if (w < 0) return false;
      it = n.weights.emplace(pair, w).first;
    }
    edges.push_back({pair.first, pair.second, it->second});
  }
  n.h = std::max<std::int64_t>(n.h, minWeightedVertexCover(size(), edges));
  return true;
}

Outcome Search::run(const std::vector<std::shared_ptr<const Path>>* initial_paths) {
  Outcome out;
  std::vector<std::unique_ptr<HlNode>> nodes;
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
      return out;
    }
  }
  finishNode(*root);
  allConflicts(*root);
  root->h_computed = !options_.wdg_heuristic;
  ++stats_.hl_generated;
  bool root_seen = false;

  // CBS: best-first on f = g + h, ties to fewer conflicts, then the newest node.
  using Key = std::tuple<std::int64_t, std::size_t, std::int64_t, HlNode*>;
  std::priority_queue<Key, std::vector<Key>, std::greater<>> open;
  // ECBS: OPEN by lower bound, FOCAL = {g <= w * min lb} by conflicts.
  std::set<std::pair<std::int64_t, HlNode*>> open_lb;
  std::set<std::pair<std::int64_t, HlNode*>> open_g;
  std::set<std::tuple<std::size_t, std::int64_t, std::int64_t, HlNode*>> focal;
  std::int64_t focal_bound = -1;
  std::int64_t popped_min_lb = 0;  // ECBS: min lb in OPEN when the last node was taken
  const auto push = [&](HlNode* n) {
    if (!ecbs_) {
      open.emplace(n->f(), n->conflicts.size(), -n->id, n);
      return;
    }
    open_lb.emplace(n->lb, n);
    open_g.emplace(n->g, n);
    if (n->g <= focal_bound) focal.emplace(n->conflicts.size(), n->g, -n->id, n);
  };
  const auto empty = [&] { return ecbs_ ? open_lb.empty() : open.empty(); };
  const auto lowerBound = [&]() -> std::int64_t {
    if (empty()) return 0;
    return ecbs_ ? open_lb.begin()->first : std::get<0>(open.top());
  };
  const auto pop = [&]() -> HlNode* {
    if (!ecbs_) {
      HlNode* n = std::get<3>(open.top());
      open.pop();
      return n;
    }
    const auto bound =
        static_cast<std::int64_t>(w_ * static_cast<double>(open_lb.begin()->first) + 1e-9);
    if (bound > focal_bound) {
      for (auto it = open_g.lower_bound({focal_bound + 1, nullptr});
           it != open_g.end() && it->first <= bound; ++it) {
        focal.emplace(it->second->conflicts.size(), it->second->g, -it->second->id, it->second);
      }
      focal_bound = bound;
    }
    popped_min_lb = open_lb.begin()->first;
    HlNode* n = std::get<3>(*focal.begin());
    focal.erase(focal.begin());
    open_lb.erase({n->lb, n});
    open_g.erase({n->g, n});
    return n;
  };
  push(root.get());
  if (ecbs_) stats_.root_lower_bound = root->lb;
  nodes.push_back(std::move(root));

  while (!empty()) {
    if (deadline_.expired() || timed_out_ ||
        (options_.max_hl_nodes >= 0 && stats_.hl_expanded >= options_.max_hl_nodes)) {
      out.status = PlanStatus::Timeout;
      out.lower_bound = lowerBound();
      return out;
    }
    HlNode* n = pop();
    if (!n->h_computed) {
      const std::int64_t before = n->f();
      if (!computeHeuristic(*n)) continue;  // a pair of its agents cannot be solved
      if (n->f() > before) {
        push(n);
        continue;
      }
    }
    if (!root_seen) {  // the first node expanded is the root, with its heuristic
      root_seen = true;
      if (!ecbs_) stats_.root_lower_bound = n->f();
    }
    if (n->conflicts.empty()) {
      out.status = PlanStatus::Solved;
      out.cost = n->g;
      out.lower_bound = ecbs_ ? std::min(n->g, popped_min_lb) : n->g;
      for (const auto& p : n->paths)
        out.paths.push_back(*p);
      return out;
    }
    ++stats_.hl_expanded;
    std::unique_ptr<HlNode> children[2];
    const Expansion e = expand(*n, children);
    if (e == Expansion::Timeout) continue;
    if (e == Expansion::Solution) {
      out.status = PlanStatus::Solved;
      out.cost = n->g;
      out.lower_bound = n->g;
      for (const auto& p : n->paths)
        out.paths.push_back(*p);
      return out;
    }
    for (auto& c : children) {
      if (!c) continue;
      push(c.get());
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

}  // namespace

CbsResult solveCbs(const Instance& instance, DistanceCache& distances, const CbsOptions& options,
                   const Deadline& deadline) {
  const Stopwatch watch;
  CbsResult result;
  std::vector<AgentInfo> agents;
  for (const Agent& a : instance.agents) {
    const DistanceTable& h = distances.get(a.goal);
    if (!instance.grid.passable(a.start) || !h.reachable(a.start)) {
      result.plan.status = PlanStatus::NoPath;
      result.plan.failure = "robot " + std::to_string(a.id) + ": no path";
      result.stats.runtime_s = watch.seconds();
      result.plan.stats.runtime_s = result.stats.runtime_s;
      return result;
    }
    agents.push_back({a.start, a.goal, &h});
  }
  Search search(instance.grid, distances, std::move(agents), {}, options, deadline, result.stats);
  Outcome o = search.run(nullptr);
  MultiAgentResult& plan = result.plan;
  plan.status = o.status;
  result.stats.lower_bound = o.lower_bound;
  if (o.status == PlanStatus::Solved) {
    plan.paths = std::move(o.paths);
    plan.sum_of_costs = o.cost;
    for (const Path& p : plan.paths)
      plan.makespan = std::max(plan.makespan, pathCost(p));
  } else {
    plan.failure = o.status == PlanStatus::Timeout ? "time or node limit reached"
                                                   : "no conflict-free solution";
  }
  result.stats.runtime_s = watch.seconds();
  plan.stats.expansions = result.stats.ll_expanded;
  plan.stats.generated = result.stats.hl_generated;
  plan.stats.runtime_s = result.stats.runtime_s;
  return result;
}

}  // namespace mrp
