#include "mrp/lacam.hpp"

#include <algorithm>
#include <deque>
#include <memory>
#include <queue>
#include <random>
#include <unordered_map>

#include "mrp/pibt.hpp"
#include "mrp/rotation.hpp"

namespace mrp {

std::int64_t sumOfLoss(const Instance& instance, const std::vector<Path>& paths) {
  std::int64_t loss = 0;
  for (std::size_t i = 0; i < paths.size() && i < instance.agents.size(); ++i) {
    const Path& p = paths[i];
    const Cell goal = instance.agents[i].goal;
    for (std::size_t t = 0; t + 1 < p.size(); ++t)
      loss += (p[t] == goal && p[t + 1] == goal) ? 0 : 1;
  }
  return loss;
}

namespace {

/// One more constraint on top of its parent's: `agent` is at `where` in the successor.
struct LowNode {
  std::shared_ptr<const LowNode> parent;
  int agent = -1;
  Cell where = kNoCell;
  int depth = 0;
};

struct HighNode {
  Config config;
  HighNode* parent = nullptr;
  std::vector<HighNode*> neighbours;  // configurations reached from or reaching this one
  std::int64_t g = 0;
  std::int64_t h = 0;
  std::int64_t f = 0;
  std::vector<float> priorities;
  std::vector<int> order;                                  // agents by priority, highest first
  std::deque<std::shared_ptr<const LowNode>> constraints;  // the lazy low-level tree, BFS
};

struct ConfigHash {
  std::size_t operator()(const Config* c) const {
    std::size_t h = c->size();
    for (const Cell v : *c)
      h ^= static_cast<std::size_t>(v) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    return h;
  }
};
struct ConfigEqual {
  bool operator()(const Config* a, const Config* b) const { return *a == *b; }
};

void link(HighNode* a, HighNode* b) {
  if (std::find(a->neighbours.begin(), a->neighbours.end(), b) == a->neighbours.end())
    a->neighbours.push_back(b);
}

class Search {
 public:
  Search(const Instance& instance, DistanceCache& distances, const LacamOptions& options,
         const Deadline& deadline)
      : instance_(instance), options_(options), deadline_(deadline), rng_(options.seed) {
    for (const Agent& a : instance.agents) {
      to_goal_.push_back(&distances.get(a.goal));
      goals_.push_back(a.goal);
      starts_.push_back(a.start);
    }
  }

  LacamResult run();

 private:
  /// SUO paths (if asked for) and the PIBT generators, on the clock of the search.
  void prepare(const CpuStopwatch& cpu) {
    if (options_.space_utilization) {
      const double left = deadline_.secondsLeft();
      guide_ =
          std::make_unique<SpaceUtilization>(instance_, to_goal_, options_.space_utilization_margin,
                                             options_.seed, deadline_.within(left / 2.0));
      stats_.space_utilization_s = cpu.seconds();
      stats_.space_utilization_collisions = guide_->collisions();
    }
    for (int r = 0; r < std::max(1, options_.pibt_runs); ++r) {
      pibts_.emplace_back(instance_.grid, to_goal_, options_.seed + static_cast<std::uint64_t>(r),
                          options_.swap, guide_.get());
    }
  }

  int agents() const { return static_cast<int>(goals_.size()); }
  std::int64_t edgeCost(const Config& from, const Config& to) const {
    std::int64_t cost = 0;
    for (std::size_t i = 0; i < goals_.size(); ++i)
      cost += (from[i] == goals_[i] && to[i] == goals_[i]) ? 0 : 1;
    return cost;
  }
  std::int64_t heuristic(const Config& q) const {
    std::int64_t h = 0;
    for (std::size_t i = 0; i < q.size(); ++i)
      h += to_goal_[i]->at(q[i]);
    return h;
  }
  HighNode* create(const Config& q, HighNode* parent);
  std::shared_ptr<const LowNode> nextConstraints(HighNode& n);
  bool successor(const HighNode& n, const LowNode& constraints, Config& out);
  /// Makes the robots of every rotation from `from` to `q` wait; false if a constraint moves one.
  bool stopRotations(const Config& from, const LowNode& constraints, Config& q) const;
  void rewire(HighNode* from, HighNode* to);
  void extract(const HighNode* goal, MultiAgentResult& plan) const;
  bool chance(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p; }

  const Instance& instance_;
  LacamOptions options_;
  Deadline deadline_;
  std::mt19937_64 rng_;
  std::vector<const DistanceTable*> to_goal_;
  Config goals_;
  Config starts_;
  std::unique_ptr<SpaceUtilization> guide_;
  std::vector<Pibt> pibts_;
  std::vector<std::unique_ptr<HighNode>> nodes_;
  std::unordered_map<const Config*, HighNode*, ConfigHash, ConfigEqual> explored_;
  std::deque<HighNode*> open_;
  HighNode* goal_ = nullptr;
  LacamStats stats_;
};

HighNode* Search::create(const Config& q, HighNode* parent) {
  auto node = std::make_unique<HighNode>();
  node->config = q;
  node->parent = parent;
  node->g = parent == nullptr ? 0 : parent->g + edgeCost(parent->config, q);
  node->h = heuristic(q);
  node->f = node->g + node->h;
  const auto n = static_cast<std::size_t>(agents());
  node->priorities.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int d = to_goal_[i]->at(q[i]);
    if (parent == nullptr) {
      node->priorities[i] = static_cast<float>(d) / 10000.0f;  // farther first, at the start
    } else {
      // PIBT's dynamic priorities: grow while away from the goal, drop to the fraction there.
      const float p = parent->priorities[i];
      node->priorities[i] = d != 0 ? p + 1.0f : p - static_cast<float>(static_cast<int>(p));
    }
  }
  node->order.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    node->order[i] = static_cast<int>(i);
  std::stable_sort(node->order.begin(), node->order.end(), [&](int a, int b) {
    return node->priorities[static_cast<std::size_t>(a)] >
           node->priorities[static_cast<std::size_t>(b)];
  });
  node->constraints.push_back(std::make_shared<const LowNode>());
  if (parent != nullptr) {
    link(parent, node.get());
    link(node.get(), parent);
  }
  HighNode* raw = node.get();
  explored_.emplace(&raw->config, raw);
  nodes_.push_back(std::move(node));
  ++stats_.hl_nodes;
  return raw;
}

std::shared_ptr<const LowNode> Search::nextConstraints(HighNode& n) {
  if (n.constraints.empty()) return nullptr;
  std::shared_ptr<const LowNode> l = std::move(n.constraints.front());
  n.constraints.pop_front();
  if (l->depth < agents()) {
    // One more agent, in priority order, fixed to each of its moves (in random order).
    const int i = n.order[static_cast<std::size_t>(l->depth)];
    const Cell at = n.config[static_cast<std::size_t>(i)];
    std::vector<Cell> moves(instance_.grid.neighbours(at).begin(),
                            instance_.grid.neighbours(at).end());
    moves.push_back(at);
    std::shuffle(moves.begin(), moves.end(), rng_);
    for (const Cell v : moves) {
      n.constraints.push_back(std::make_shared<const LowNode>(LowNode{l, i, v, l->depth + 1}));
      ++stats_.ll_nodes;
    }
  }
  return l;
}

bool Search::stopRotations(const Config& from, const LowNode& constraints, Config& q) const {
  // The robots of a rotation wait instead, unless a constraint moves one of them. Skipping
  // every rotating successor left LaCAM without a plan for 1000 robots on Berlin_1_256 after
  // 20000 iterations (442 with rotations allowed), and a repair of such a fleet stalled it.
  const std::vector<std::size_t> rotating = rotatingRobots(from, q);
  if (rotating.empty()) return true;
  for (const LowNode* l = &constraints; l != nullptr && l->depth > 0; l = l->parent.get()) {
    if (std::binary_search(rotating.begin(), rotating.end(), static_cast<std::size_t>(l->agent)))
      return false;
  }
  for (const std::size_t i : rotating)
    q[i] = from[i];
  return true;
}

bool Search::successor(const HighNode& n, const LowNode& constraints, Config& out) {
  std::int64_t best = -1;
  Config q(goals_.size());
  for (Pibt& pibt : pibts_) {
    std::fill(q.begin(), q.end(), kNoCell);
    for (const LowNode* l = &constraints; l != nullptr && l->depth > 0; l = l->parent.get())
      q[static_cast<std::size_t>(l->agent)] = l->where;
    if (!pibt.next(n.config, q, n.order)) continue;
    if (!options_.rotations && !stopRotations(n.config, constraints, q)) continue;
    const std::int64_t f = edgeCost(n.config, q) + heuristic(q);
    if (best < 0 || f < best) {
      best = f;
      out = q;
    }
  }
  return best >= 0;
}

void Search::rewire(HighNode* from, HighNode* to) {
  link(from, to);
  // Dijkstra over the links from `from` (a FIFO suffices: costs only drop along it).
  std::queue<HighNode*> queue;
  queue.push(from);
  while (!queue.empty()) {
    HighNode* a = queue.front();
    queue.pop();
    for (HighNode* b : a->neighbours) {
      const std::int64_t g = a->g + edgeCost(a->config, b->config);
      if (g >= b->g) continue;
      if (b == goal_) ++stats_.improvements;
      b->g = g;
      b->f = g + b->h;
      b->parent = a;
      queue.push(b);
      if (goal_ != nullptr && b->f < goal_->f) open_.push_front(b);
    }
  }
}

void Search::extract(const HighNode* goal, MultiAgentResult& plan) const {
  std::vector<const Config*> configs;
  for (const HighNode* n = goal; n != nullptr; n = n->parent)
    configs.push_back(&n->config);
  std::reverse(configs.begin(), configs.end());
  plan.paths.assign(goals_.size(), {});
  plan.sum_of_costs = 0;
  plan.makespan = 0;
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    Path& p = plan.paths[i];
    for (const Config* c : configs)
      p.push_back((*c)[i]);
    trimTrailingWaits(p);
    plan.sum_of_costs += pathCost(p);
    plan.makespan = std::max(plan.makespan, pathCost(p));
  }
}

LacamResult Search::run() {
  const CpuStopwatch cpu;
  LacamResult result;
  prepare(cpu);
  HighNode* start = create(starts_, nullptr);
  open_.push_front(start);
  Config next(goals_.size());
  while (!open_.empty()) {
    if (deadline_.expired() ||
        (options_.max_iterations >= 0 && stats_.iterations >= options_.max_iterations)) {
      break;
    }
    HighNode* n = open_.front();  // not popped: it is revisited until its tree is spent
    if (goal_ != nullptr && chance(options_.random_node_probability)) {
      n = open_[std::uniform_int_distribution<std::size_t>(0, open_.size() - 1)(rng_)];
    }
    if (goal_ != nullptr && n->f >= goal_->f) {  // cannot lead to a better solution
      if (n == open_.front()) open_.pop_front();
      continue;
    }
    if (goal_ == nullptr && n->config == goals_) {
      goal_ = n;
      stats_.first_solution_s = cpu.seconds();
      extract(goal_, result.plan);
      stats_.first_sum_of_costs = result.plan.sum_of_costs;
      stats_.first_sum_of_loss = goal_->g;
      if (!options_.anytime) break;
      continue;
    }
    const std::shared_ptr<const LowNode> constraints = nextConstraints(*n);
    if (!constraints) {
      if (n == open_.front()) open_.pop_front();
      continue;
    }
    ++stats_.iterations;
    if (!successor(*n, *constraints, next)) continue;
    const auto known = explored_.find(&next);
    if (known != explored_.end()) {
      rewire(n, known->second);
      open_.push_front(chance(options_.restart_probability) ? start : known->second);
    } else {
      open_.push_front(create(next, n));
    }
  }
  stats_.exhausted = open_.empty();
  if (goal_ != nullptr) {
    extract(goal_, result.plan);
    result.plan.status = PlanStatus::Solved;
    stats_.sum_of_loss = goal_->g;
  } else {
    result.plan.status = stats_.exhausted ? PlanStatus::NoPath : PlanStatus::Timeout;
    result.plan.failure = stats_.exhausted ? "no solution" : "time or iteration limit reached";
  }
  stats_.runtime_s = cpu.seconds();
  result.plan.stats.expansions = stats_.iterations;
  result.plan.stats.generated = stats_.hl_nodes;
  result.plan.stats.runtime_s = stats_.runtime_s;
  result.stats = stats_;
  return result;
}

}  // namespace

LacamResult solveLacam(const Instance& instance, DistanceCache& distances,
                       const LacamOptions& options, const Deadline& deadline) {
  for (const Agent& a : instance.agents) {
    if (!instance.grid.passable(a.start) || !distances.get(a.goal).reachable(a.start)) {
      LacamResult r;
      r.plan.status = PlanStatus::NoPath;
      r.plan.failure = "robot " + std::to_string(a.id) + ": no path";
      r.stats.exhausted = true;
      return r;
    }
  }
  Search search(instance, distances, options, deadline);
  return search.run();
}

}  // namespace mrp
