#include "cbs_open.hpp"

#include <algorithm>
#include <cstdint>

namespace mrp::cbs {

HlOpen::Key HlOpen::cleanupKey(const HlNode* n) const {
  switch (mode_) {
    case Mode::BestFirst:
      return {n->f(), n->distance, -n->id, 0, const_cast<HlNode*>(n)};
    case Mode::Focal:
      return {n->lb, -n->id, 0, 0, const_cast<HlNode*>(n)};
    case Mode::ExplicitEstimation:
      break;
  }
  return {n->f(), n->distance, n->fHat(), -n->id, const_cast<HlNode*>(n)};
}

HlOpen::Key HlOpen::focalKey(const HlNode* n) const {
  if (mode_ == Mode::Focal) {
    return {static_cast<std::int64_t>(n->conflicts.size()), n->g, -n->id, 0,
            const_cast<HlNode*>(n)};
  }
  return {n->distance, n->f(), n->fHat(), -n->id, const_cast<HlNode*>(n)};
}

bool HlOpen::inFocal(const HlNode* n) const {
  if (focal_reference_ < 0) return false;
  const std::int64_t v = mode_ == Mode::Focal ? n->g : n->fHat();
  return static_cast<double>(v) <= bound(focal_reference_);
}

void HlOpen::push(HlNode* n) {
  cleanup_.insert(cleanupKey(n));
  if (mode_ == Mode::BestFirst) return;
  if (mode_ == Mode::Focal) {
    open_.insert({n->g, -n->id, 0, 0, n});
  } else {
    open_.insert(openKey(n));
  }
  if (inFocal(n)) focal_.insert(focalKey(n));
}

void HlOpen::erase(HlNode* n) {
  cleanup_.erase(cleanupKey(n));
  if (mode_ == Mode::BestFirst) return;
  open_.erase(mode_ == Mode::Focal ? Key{n->g, -n->id, 0, 0, n} : openKey(n));
  focal_.erase(focalKey(n));
}

void HlOpen::refocus() {
  // The reference of FOCAL: least lb (Focal, only ever grows) or least f^ (may also drop).
  const std::int64_t reference =
      mode_ == Mode::Focal ? std::get<0>(*cleanup_.begin()) : std::get<0>(*open_.begin());
  if (reference == focal_reference_) return;
  if (mode_ == Mode::Focal && focal_reference_ >= 0) {
    // Only nodes between the old and the new bound join (open_ is sorted by g).
    const auto first = static_cast<std::int64_t>(bound(focal_reference_)) + 1;
    for (auto it = open_.lower_bound({first, INT64_MIN, 0, 0, nullptr}); it != open_.end(); ++it) {
      if (static_cast<double>(std::get<0>(*it)) > bound(reference)) break;
      focal_.insert(focalKey(std::get<4>(*it)));
    }
  } else {
    focal_.clear();
    for (const Key& k : open_) {
      if (static_cast<double>(std::get<0>(k)) > bound(reference)) break;
      focal_.insert(focalKey(std::get<4>(k)));
    }
  }
  focal_reference_ = reference;
}

HlNode* HlOpen::pop() {
  HlNode* n = nullptr;
  switch (mode_) {
    case Mode::BestFirst:
      n = std::get<4>(*cleanup_.begin());
      lb_ = std::max(lb_, n->f());
      break;
    case Mode::Focal:
      refocus();
      lb_ = std::max(lb_, std::get<0>(*cleanup_.begin()));
      n = std::get<4>(*focal_.begin());
      n->source = NodeSource::Focal;
      break;
    case Mode::ExplicitEstimation: {
      refocus();
      lb_ = std::max(lb_, std::get<0>(*cleanup_.begin()));
      HlNode* best_d = focal_.empty() ? nullptr : std::get<4>(*focal_.begin());
      HlNode* best_fhat = std::get<4>(*open_.begin());
      if (best_d != nullptr && static_cast<double>(best_d->g) <= bound(lb_)) {
        n = best_d;
        n->source = NodeSource::Focal;
      } else if (static_cast<double>(best_fhat->g) <= bound(lb_)) {
        n = best_fhat;
        n->source = NodeSource::Open;
      } else {
        n = std::get<4>(*cleanup_.begin());
        n->source = NodeSource::Cleanup;
      }
      break;
    }
  }
  erase(n);
  return n;
}

std::int64_t HlOpen::lowerBound() const {
  if (cleanup_.empty()) return lb_;
  return std::max(lb_, std::get<0>(*cleanup_.begin()));
}

}  // namespace mrp::cbs
