#include "mrp/agent/execution_gate.hpp"

namespace mrp::agent {

bool tryAdvance(Progress& progress, const OwnPlan& plan, int now,
                const std::vector<const PeerView*>& peers, const Quorum& quorum, bool late,
                std::optional<MoveBlock>& block, const TeamRobots* teams) {
  block.reset();
  const TimedPath& path = plan.path;
  const int n = static_cast<int>(path.cells.size());
  // What keeps us from entering path.cells[step] now (precedence, unconfirmed progress).
  const auto blockedAt = [&](int step) {
    if (late) {
      block = MoveBlock{0, WaitReason::Late};
    } else {
      block = moveBlockedBy(plan, step, peers);
      if (!block) block = progressUnconfirmed(plan, step, peers, quorum);
      if (!block && teams != nullptr) {
        const Cell c = path.cells[static_cast<std::size_t>(step)];
        if (const auto b = teams->mayStandIn(c, now - 1))
          block = MoveBlock{b->robot, b->no_view ? WaitReason::NoView : WaitReason::Occupied};
      }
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

PeerStamp PeerStamp::of(const PeerView& p) {
  PeerStamp s;
  s.cell = p.cell;
  s.alive = p.alive;
  s.has_state = p.has_state;
  s.step_index = p.step_index;
  s.executing_version = p.executing_version;
  s.plan_count = p.plans.size();
  s.oldest_plan = p.plans.empty() ? 0 : p.plans.begin()->first;
  s.priority = p.priority;
  s.death_reports = p.reported_dead.revision();
  s.seen = p.seen;
  return s;
}

std::optional<MoveBlock> BlockMemo::recall(int tick, const OwnPlan& plan, const Progress& progress,
                                           const PeerView& behind) const {
  if (!valid_ || tick != tick_ || plan.version != version_ || progress.step != step_ ||
      progress.entered != entered_ || behind.id != block_.peer || PeerStamp::of(behind) != peer_)
    return std::nullopt;
  return block_;
}

void BlockMemo::remember(int tick, const OwnPlan& plan, const Progress& progress,
                         const std::optional<MoveBlock>& block, const PeerView* behind) {
  valid_ = block && behind != nullptr && behind->id == block->peer &&
           block->kind != WaitReason::NoQuorum && block->kind != WaitReason::Late;
  if (!valid_) return;
  tick_ = tick;
  version_ = plan.version;
  step_ = progress.step;
  entered_ = progress.entered;
  block_ = *block;
  peer_ = PeerStamp::of(*behind);
}

}  // namespace mrp::agent
