// The high level shared by CBS, ECBS and EECBS (internal to mrp_common): conflict tree nodes
// are generated, classified and split the same way; only the lists nodes are taken from, the
// low level's bound, and which nodes get the WDG heuristic differ (cbs_open.hpp).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "cbs_node.hpp"
#include "cbs_open.hpp"
#include "mrp/cbs.hpp"
#include "mrp/cbs_constraints.hpp"
#include "mrp/deadline.hpp"
#include "mrp/distance_table.hpp"

namespace mrp::cbs {

struct AgentInfo {
  Cell start = kNoCell;
  Cell goal = kNoCell;
  const DistanceTable* h = nullptr;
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
         CbsStats& stats, int depth = 0);

  /// Searches from the given root paths (optimal ones; nullptr: plan them).
  Outcome run(const std::vector<std::shared_ptr<const Path>>* initial_paths);
  /// The costs of the root's paths (the single optimal costs when w == 1); empty if the root
  /// could not be built.
  const std::vector<int>& rootCosts() const { return root_costs_; }

 private:
  enum class Expansion { Children, Solution, Timeout };
  using Children = std::unique_ptr<HlNode>[2];

  int size() const { return static_cast<int>(agents_.size()); }
  bool bounded() const { return mode_ != HlOpen::Mode::BestFirst; }

  // cbs_search.cpp: nodes.
  ConstraintTable table(const HlNode& n, int agent) const;
  Replan replan(HlNode& n, int agent, const ConstraintTable& t);
  void finishNode(HlNode& n) const;
  void allConflicts(HlNode& n) const;
  std::unique_ptr<HlNode> makeRoot(const std::vector<std::shared_ptr<const Path>>* initial_paths,
                                   Outcome& out);
  /// nullptr if a replanned agent has no path; sets timed_out_ on a deadline.
  std::unique_ptr<HlNode> child(const HlNode& parent, const std::vector<Constraint>& cs);
  /// Splits n, adopting bypasses in place, until it has children or turns out a solution.
  Expansion expand(HlNode& n, Children& children, std::int64_t lower_bound);
  /// Bypass: adopts a child's paths into n (CBS: same cost, fewer conflicts; EECBS: within the
  /// bound, nearer to a solution, each new path within w of its agent's bound at n).
  bool bypass(HlNode& n, const AgentConflict& conflict, const Children& children,
              std::int64_t lower_bound);
  /// EECBS: the inadmissible cost-to-go of a new node from the errors learned so far.
  void estimate(HlNode& n) const;
  /// EECBS: learns one-step errors of d and of the cost from n's best child.
  void learn(const HlNode& n, const Children& children);

  // cbs_classify.cpp: conflicts.
  const Mdd& mdd(HlNode& n, int agent);
  /// Whether the agent's path is a shortest one under its constraints (always, for CBS).
  bool optimalPath(const HlNode& n, int agent) const;
  const DistanceTable& fromStart(int agent);
  std::pair<bool, bool> barriersRaiseCost(HlNode& n, const AgentConflict& c);
  void classify(HlNode& n, AgentConflict& c);
  bool toRectangle(HlNode& n, AgentConflict& c);
  bool toCorridor(HlNode& n, AgentConflict& c);
  bool pseudoCorridorWorthIt(HlNode& n, const AgentConflict& c);
  AgentConflict& choose(HlNode& n);
  void split(AgentConflict& c) const;
  AgentConflict chooseAndSplit(HlNode& n);

  // cbs_heuristic.cpp: the WDG heuristic.
  /// False if a pair is proven to have no solution (prune the node).
  bool computeHeuristic(HlNode& n);
  /// The pair's joint cost increase over their single optima (a 2-agent CBS under their
  /// constraints); nullopt if they cannot be solved together.
  std::optional<PairBound> pairBound(HlNode& n, int a, int b);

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
  HlOpen::Mode mode_;
  int depth_;  // 0: the search; 1: a WDG sub-search
  bool timed_out_ = false;
  std::int64_t next_id_ = 0;
  std::vector<int> root_costs_;
  std::map<std::pair<std::pair<int, int>, std::vector<Constraint>>, std::optional<PairBound>>
      wdg_memo_;
  // EECBS's online learning (the "global" variant): sums of the one-step errors.
  double distance_errors_ = 0.0;
  double cost_errors_ = 0.0;
  std::int64_t errors_ = 0;
};

}  // namespace mrp::cbs
