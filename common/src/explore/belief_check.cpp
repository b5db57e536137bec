#include "mrp/explore/belief_check.hpp"

namespace mrp::explore {

BeliefCheck checkBelief(const Grid& truth, const std::vector<Cell>& reachable,
                        const BeliefMap& belief) {
  BeliefCheck check;
  for (Cell c = 0; c < truth.size(); ++c) {
    const Belief b = belief.at(c);
    if (b == Belief::Free && !truth.passable(c)) ++check.wrongly_free;
    if (b == Belief::Blocked && truth.passable(c)) ++check.wrongly_blocked;
  }
  check.reachable = static_cast<int>(reachable.size());
  for (const Cell c : reachable)
    check.reachable_known += belief.knownFree(c) ? 1 : 0;
  return check;
}

}  // namespace mrp::explore
