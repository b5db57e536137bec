// The ids of a fleet's robots, sorted: membership and a dense index, asked for every received
// sample (a robot that is not in the fleet is a stranger).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "mrp/instance.hpp"
#include "mrp/quorum.hpp"

namespace mrp::agent {

class FleetIds {
 public:
  FleetIds() = default;
  explicit FleetIds(std::vector<RobotId> ids) : ids_(std::move(ids)) {
    std::sort(ids_.begin(), ids_.end());
    ids_.erase(std::unique(ids_.begin(), ids_.end()), ids_.end());
    contiguous_ = !ids_.empty() && ids_.back() - ids_.front() + 1 == ids_.size();
  }

  std::size_t size() const { return ids_.size(); }
  /// Who may go on when the fleet is split: the tie broken by the smallest id.
  Quorum quorum() const {
    return {ids_.size(), ids_.empty() ? std::nullopt : std::optional<RobotId>(ids_.front())};
  }
  const std::vector<RobotId>& ids() const { return ids_; }
  /// The position of `id` among the sorted ids, or -1 for a stranger.
  int indexOf(RobotId id) const {
    if (contiguous_) {
      return id >= ids_.front() && id <= ids_.back() ? static_cast<int>(id - ids_.front()) : -1;
    }
    const auto it = std::lower_bound(ids_.begin(), ids_.end(), id);
    return it != ids_.end() && *it == id ? static_cast<int>(it - ids_.begin()) : -1;
  }
  bool contains(RobotId id) const { return indexOf(id) >= 0; }
  /// Same interface as std::set for the checks.
  std::size_t count(RobotId id) const { return contains(id) ? 1 : 0; }

 private:
  std::vector<RobotId> ids_;
  bool contiguous_ = false;
};

}  // namespace mrp::agent
