#include "mrp/agent/wait_for.hpp"

#include <algorithm>

namespace mrp::agent {

bool waitsOnARobot(WaitReason reason) {
  return reason == WaitReason::Occupied || reason == WaitReason::Precedence ||
         reason == WaitReason::DeadCell;
}

bool repairableWait(WaitReason reason) {
  return waitsOnARobot(reason) || reason == WaitReason::Acknowledging ||
         reason == WaitReason::NoPlan;
}

std::vector<RobotId> waitChain(RobotId self, const WaitInfo& own, const PeerTable& peers) {
  std::vector<RobotId> chain{self};
  const WaitInfo* w = &own;
  while (waitsOnARobot(w->reason)) {
    const RobotId next = w->robot;
    if (next == self) {
      chain.push_back(self);  // closes a cycle through us
      break;
    }
    const PeerView* p = peers.find(next);
    if (p == nullptr || !p->has_state) break;
    if (std::find(chain.begin(), chain.end(), next) != chain.end()) break;  // a cycle ahead
    chain.push_back(next);
    if (!p->alive) break;  // a dead robot waits no more
    w = &p->waiting;
  }
  return chain;
}

std::optional<Deadlock> detectDeadlock(RobotId self, const WaitInfo& own, const PeerTable& peers,
                                       const WaitBounds& bounds) {
  if (!repairableWait(own.reason)) return std::nullopt;
  std::vector<RobotId> chain = waitChain(self, own, peers);
  const bool cycle = chain.size() > 2 && chain.back() == self;
  if (cycle) chain.pop_back();
  const auto waited = [&](RobotId id) {
    return id == self ? own.ticks : peers.find(id)->waiting.ticks;
  };
  const bool cycle_stuck = cycle && std::all_of(chain.begin(), chain.end(), [&](RobotId id) {
                             return waited(id) >= bounds.cycle_ticks;
                           });
  if (!cycle_stuck && own.ticks < bounds.wait_ticks) return std::nullopt;
  Deadlock d;
  d.cycle = cycle;
  for (const RobotId id : chain) {
    const PeerView* p = id == self ? nullptr : peers.find(id);
    if (p != nullptr && !p->alive) continue;
    const int ticks = waited(id);
    if ((cycle_stuck && ticks >= bounds.cycle_ticks) || ticks >= bounds.wait_ticks)
      d.seeing.push_back(id);
  }
  d.chain = std::move(chain);
  return d;
}

bool leadsRepair(RobotId self, const Deadlock& d) {
  return !d.seeing.empty() && *std::min_element(d.seeing.begin(), d.seeing.end()) == self;
}

}  // namespace mrp::agent
