#include "mrp/team/succession.hpp"

#include <algorithm>
#include <stdexcept>

namespace mrp::team {

Succession::Succession(std::vector<RobotId> line, RobotId self, int lost_after)
    : line_(std::move(line)), self_(self), lost_after_(lost_after) {
  if (std::find(line_.begin(), line_.end(), self_) == line_.end())
    throw std::invalid_argument("a member must be in its team's line of succession");
}

void Succession::observe(const Perception& seen) {
  if (first_tick_ < 0) first_tick_ = seen.tick;
  for (const SeenRobot& r : seen.robots) {
    if (std::find(line_.begin(), line_.end(), r.id) == line_.end()) continue;
    if (r.alive) {
      last_seen_[r.id] = std::max(last_seen_[r.id], seen.tick);
    } else {
      dead_.try_emplace(r.id, seen.tick);
    }
  }
}

void Succession::learnDead(RobotId id, int tick) {
  if (id != self_ && std::find(line_.begin(), line_.end(), id) != line_.end())
    dead_.try_emplace(id, tick);
}

RobotId Succession::leader(int tick) const {
  for (const RobotId id : line_) {
    if (id == self_) return self_;
    if (dead_.count(id)) continue;
    // The first robot ahead not seen dead leads; lost from view, we go on by ourselves rather
    // than follow one further down the line, which may be behind us.
    const auto it = last_seen_.find(id);
    const int seen = it == last_seen_.end() ? first_tick_ : it->second;
    return first_tick_ < 0 || tick - seen <= lost_after_ ? id : self_;
  }
  return self_;
}

}  // namespace mrp::team
