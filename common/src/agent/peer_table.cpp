#include "mrp/agent/peer_table.hpp"

namespace mrp::agent {

PeerView& PeerTable::peer(RobotId id) {
  auto [it, inserted] = peers_.try_emplace(id);
  if (inserted) it->second.id = id;
  return it->second;
}

const PeerView* PeerTable::find(RobotId id) const {
  const auto it = peers_.find(id);
  return it == peers_.end() ? nullptr : &it->second;
}

std::vector<const PeerView*> PeerTable::view() const {
  std::vector<const PeerView*> out;
  out.reserve(peers_.size());
  for (const auto& [id, p] : peers_)
    out.push_back(&p);
  return out;
}

std::optional<RobotId> PeerTable::robotOfWriter(std::uint64_t writer) const {
  const auto it = writers_.find(writer);
  if (it == writers_.end()) return std::nullopt;
  return it->second;
}

void PeerTable::refreshHigherView() const {
  if (!higher_dirty_) return;
  higher_versions_.clear();
  for (const auto& [id, p] : peers_) {
    if (p.alive && p.priority < self_priority_ && !p.plans.empty())
      higher_versions_[id] = p.latestVersion();
  }
  higher_final_ = plansAboveAreFinal(view(), self_priority_);
  higher_dirty_ = false;
}

const std::map<RobotId, std::uint32_t>& PeerTable::higherPriorityVersions() const {
  refreshHigherView();
  return higher_versions_;
}

bool PeerTable::higherPrioritySettled() const {
  refreshHigherView();
  return higher_final_;
}

std::vector<Cell> PeerTable::deadCells(Cell except) const {
  std::vector<Cell> dead;
  for (const auto& [id, p] : peers_) {
    if (p.alive) continue;
    for (const Cell c : p.deadCells())
      if (c != except) dead.push_back(c);
  }
  return dead;
}

}  // namespace mrp::agent
