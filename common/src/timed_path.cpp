#include "mrp/timed_path.hpp"

#include <algorithm>

namespace mrp {

std::optional<PathConflict> firstConflict(const TimedPath& a, const TimedPath& b, int from) {
  if (a.empty() || b.empty()) return std::nullopt;
  // After both have started and ended nothing changes, so one tick past the later end suffices.
  const int last = std::max(a.lastTick(), b.lastTick()) + 1;
  for (int t = from; t <= last; ++t) {
    if (a.at(t) == b.at(t)) return PathConflict{t, false};
    if (t > from && a.at(t) == b.at(t - 1) && b.at(t) == a.at(t - 1))
      return PathConflict{t - 1, true};
  }
  return std::nullopt;
}

}  // namespace mrp
