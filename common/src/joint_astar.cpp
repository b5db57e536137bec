#include "mrp/joint_astar.hpp"

#include <bit>
#include <queue>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace mrp {
namespace {

constexpr int kParkBits = 8;
constexpr std::uint64_t kParkMax = (1u << kParkBits) - 1;

struct JointState {
  std::vector<Cell> cells;
  std::vector<int> parked;  // ticks waited at the goal since the last arrival, not yet charged
};

class Codec {
 public:
  Codec(const Grid& grid, std::size_t robots)
      : cell_bits_(std::bit_width(static_cast<unsigned>(grid.size()))) {
    if (static_cast<std::size_t>(cell_bits_ + kParkBits) * robots > 64) {
      throw std::invalid_argument("joint A*: instance too large for a 64-bit state");
    }
  }
  std::uint64_t cellsKey(const std::vector<Cell>& cells) const {
    std::uint64_t key = 0;
    for (const Cell c : cells)
      key = (key << cell_bits_) | static_cast<std::uint64_t>(c);
    return key;
  }
  std::uint64_t key(const JointState& s) const {
    std::uint64_t key = cellsKey(s.cells);
    for (const int p : s.parked)
      key = (key << kParkBits) | static_cast<std::uint64_t>(p);
    return key;
  }

 private:
  int cell_bits_;
};

/// Calls f(next) for every conflict-free joint move from `cells`: each robot waits or moves to a
/// neighbour, no two robots end in one cell and no two robots swap.
template <typename F>
void forEachJointMove(const Grid& grid, const std::vector<Cell>& cells, F&& f) {
  std::vector<Cell> next(cells.size());
  auto rec = [&](auto& self, std::size_t i) -> void {
    if (i == cells.size()) {
      f(next);
      return;
    }
    auto attempt = [&](Cell c) {
      for (std::size_t j = 0; j < i; ++j) {
        if (next[j] == c) return;                          // vertex conflict
        if (next[j] == cells[i] && cells[j] == c) return;  // swap conflict
      }
      next[i] = c;
      self(self, i + 1);
    };
    attempt(cells[i]);
    for (const Cell n : grid.neighbours(cells[i]))
      attempt(n);
  };
  rec(rec, 0);
}

bool goalsReachable(const Grid& grid, const Codec& codec, const std::vector<Cell>& starts,
                    const std::vector<Cell>& goals, const Deadline& deadline, bool& timed_out) {
  std::unordered_set<std::uint64_t> seen{codec.cellsKey(starts)};
  std::vector<std::vector<Cell>> queue{starts};
  const std::uint64_t target = codec.cellsKey(goals);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    if ((head & 1023) == 0 && deadline.expired()) {
      timed_out = true;
      return false;
    }
    if (codec.cellsKey(queue[head]) == target) return true;
    const std::vector<Cell> cells = queue[head];
    forEachJointMove(grid, cells, [&](const std::vector<Cell>& next) {
      if (seen.insert(codec.cellsKey(next)).second) queue.push_back(next);
    });
  }
  return false;
}

}  // namespace

MultiAgentResult planJointAStar(const Instance& instance, DistanceCache& distances,
                                const Deadline& deadline, std::int64_t max_expansions,
                                JointObjective objective) {
  const bool loss = objective == JointObjective::SumOfLoss;
  const Stopwatch watch;
  MultiAgentResult result;
  const Grid& grid = instance.grid;
  const std::size_t k = instance.agents.size();
  const Codec codec(grid, k);
  auto finish = [&](PlanStatus status, std::string failure) {
    result.status = status;
    result.failure = std::move(failure);
    result.stats.runtime_s = watch.seconds();
    return result;
  };
  std::vector<Cell> starts;
  std::vector<Cell> goals;
  std::vector<const DistanceTable*> h;
  for (const Agent& a : instance.agents) {
    starts.push_back(a.start);
    goals.push_back(a.goal);
    h.push_back(&distances.get(a.goal));
    if (!grid.passable(a.start) || !h.back()->reachable(a.start)) {
      return finish(PlanStatus::NoPath, "robot " + std::to_string(a.id) + ": no path");
    }
  }
  bool timed_out = false;
  if (!goalsReachable(grid, codec, starts, goals, deadline, timed_out)) {
    return timed_out ? finish(PlanStatus::Timeout, "deadline")
                     : finish(PlanStatus::NoPath, "goal configuration unreachable");
  }

  struct Node {
    JointState state;
    int g;
    int parent;
  };
  struct Entry {
    int f;
    int g;
    int node;
    bool operator<(const Entry& o) const { return f != o.f ? f > o.f : g < o.g; }
  };
  auto heuristic = [&](const std::vector<Cell>& cells) {
    int sum = 0;
    for (std::size_t i = 0; i < k; ++i)
      sum += h[i]->at(cells[i]);
    return sum;
  };
  std::vector<Node> nodes;
  std::priority_queue<Entry> open;
  std::unordered_map<std::uint64_t, int> best_g;
  nodes.push_back({{starts, std::vector<int>(k, 0)}, 0, -1});
  open.push({heuristic(starts), 0, 0});
  best_g[codec.key(nodes[0].state)] = 0;
  while (!open.empty()) {
    if (((result.stats.expansions & 1023) == 0 && deadline.expired()) ||
        (max_expansions >= 0 && result.stats.expansions >= max_expansions)) {
      return finish(PlanStatus::Timeout, "deadline or expansion limit");
    }
    const Entry top = open.top();
    open.pop();
    const Node node = nodes[static_cast<std::size_t>(top.node)];
    if (best_g[codec.key(node.state)] < node.g) continue;  // stale entry
    ++result.stats.expansions;
    if (node.state.cells == goals) {
      // Rebuild the joint path, then split it into per-robot paths.
      std::vector<std::vector<Cell>> joint;
      for (int i = top.node; i >= 0; i = nodes[static_cast<std::size_t>(i)].parent)
        joint.push_back(nodes[static_cast<std::size_t>(i)].state.cells);
      result.paths.assign(k, {});
      for (auto it = joint.rbegin(); it != joint.rend(); ++it) {
        for (std::size_t r = 0; r < k; ++r)
          result.paths[r].push_back((*it)[r]);
      }
      result.sum_of_costs = 0;
      result.makespan = 0;
      for (auto& p : result.paths) {
        trimTrailingWaits(p);
        result.sum_of_costs += pathCost(p);
        result.makespan = std::max(result.makespan, pathCost(p));
      }
      return finish(PlanStatus::Solved, "");
    }
    forEachJointMove(grid, node.state.cells, [&](const std::vector<Cell>& next) {
      JointState s{next, node.state.parked};
      int cost = 0;
      for (std::size_t r = 0; r < k; ++r) {
        const bool was_at_goal = node.state.cells[r] == goals[r];
        if (next[r] == goals[r] && was_at_goal) {
          if (!loss) ++s.parked[r];  // free for now, charged if the robot leaves again
        } else {
          cost += 1 + s.parked[r];
          s.parked[r] = 0;
        }
      }
      for (const int p : s.parked) {
        if (static_cast<std::uint64_t>(p) > kParkMax) return;  // never optimal on tiny grids
      }
      const int g = node.g + cost;
      const std::uint64_t key = codec.key(s);
      const auto it = best_g.find(key);
      if (it != best_g.end() && it->second <= g) return;
      best_g[key] = g;
      nodes.push_back({std::move(s), g, top.node});
      open.push({g + heuristic(next), g, static_cast<int>(nodes.size()) - 1});
      ++result.stats.generated;
    });
  }
  // Unreachable in theory (the BFS said the goals are reachable); kept for safety.
  return finish(PlanStatus::NoPath, "search space exhausted");
}

}  // namespace mrp
