// The lists from which the CBS high level takes nodes: best-first (CBS), focal search (ECBS,
// Barer et al. 2014) or explicit estimation search (EECBS, Li, Ruml and Koenig 2021, after
// Thayer and Ruml's EES, IJCAI 2011).
#pragma once

#include <cstdint>
#include <set>
#include <tuple>

#include "cbs_node.hpp"

namespace mrp::cbs {

class HlOpen {
 public:
  enum class Mode { BestFirst, Focal, ExplicitEstimation };
  HlOpen(Mode mode, double w) : mode_(mode), w_(w) {}

  void push(HlNode* n);
  bool empty() const { return cleanup_.empty(); }
  /// Takes the next node to expand out of every list and records where it came from.
  ///  - BestFirst: least f, then fewer conflicting pairs (CBSH2-RTC), then the newest.
  ///  - Focal: least conflicts among the nodes with g <= w * (least lb).
  ///  - ExplicitEstimation: LB = least f (CLEANUP); f^min = least f^ (OPEN); FOCAL = the nodes
  ///    with f^ <= w * f^min by distance to go. The best of FOCAL if its g <= w * LB, else the
  ///    best of OPEN if its g <= w * LB, else the best of CLEANUP (raising LB).
  HlNode* pop();
  /// A lower bound on the cost of every solution below the nodes in the lists (and, for the
  /// bounded-suboptimal modes, the bound that a node's g was held to when it was taken).
  std::int64_t lowerBound() const;
  /// The lower bound when the last node was taken, that node included.
  std::int64_t poppedLowerBound() const { return lb_; }

 private:
  using Key = std::tuple<std::int64_t, std::int64_t, std::int64_t, std::int64_t, HlNode*>;
  Key cleanupKey(const HlNode* n) const;
  static Key openKey(const HlNode* n) {
    return {n->fHat(), n->f(), n->distance, -n->id, const_cast<HlNode*>(n)};
  }
  Key focalKey(const HlNode* n) const;
  bool inFocal(const HlNode* n) const;
  void refocus();
  void erase(HlNode* n);
  double bound(std::int64_t value) const { return w_ * static_cast<double>(value) + 1e-9; }

  Mode mode_;
  double w_;
  std::set<Key> cleanup_;  // by f (BestFirst, ExplicitEstimation) or lb (Focal)
  std::set<Key> open_;     // by f^ (ExplicitEstimation) or g (Focal)
  std::set<Key> focal_;
  std::int64_t focal_reference_ = -1;  // least f^ (ExplicitEstimation) or lb (Focal) it is for
  std::int64_t lb_ = 0;
};

}  // namespace mrp::cbs
