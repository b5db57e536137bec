#include "mrp/agent/execution_gate.hpp"

namespace mrp::agent {

bool tryAdvance(Progress& progress, const OwnPlan& plan, int now,
                const std::vector<const PeerView*>& peers, std::size_t fleet_size, bool late,
                std::optional<MoveBlock>& block) {
  block.reset();
  const TimedPath& path = plan.path;
  const int n = static_cast<int>(path.cells.size());
  // What keeps us from entering path.cells[step] now (precedence, unconfirmed progress).
  const auto blockedAt = [&](int step) {
    if (late) {
      block = MoveBlock{0, WaitReason::Late};
    } else {
      block = moveBlockedBy(plan, step, peers);
      if (!block) block = progressUnconfirmed(plan, step, peers, fleet_size);
    }
    return block.has_value();
  };
  if (!progress.entered) {
    if (now < path.first_tick || blockedAt(0)) return false;
    progress.entered = true;
    progress.cell = path.cells.front();
    progress.step = 0;
    return true;
  }
  int& step = progress.step;
  while (step + 1 < n && path.cells[static_cast<std::size_t>(step + 1)] == progress.cell &&
         path.first_tick + step + 1 <= now) {
    ++step;
  }
  if (step + 1 >= n || path.first_tick + step + 1 > now) return false;
  const Cell next = path.cells[static_cast<std::size_t>(step + 1)];
  if (next == progress.cell || blockedAt(step + 1)) return false;
  ++step;
  progress.cell = next;
  return true;
}

}  // namespace mrp::agent
