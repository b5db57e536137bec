#include "mrp/agent/peer_table.hpp"

#include <algorithm>

namespace mrp::agent {

PeerTable::PeerTable(RobotId self, const FleetIds& fleet, PriorityKey self_priority)
    : fleet_(&fleet), self_index_(fleet.indexOf(self)), self_priority_(self_priority) {
  for (const RobotId id : fleet.ids()) {
    if (id == self) continue;
    PeerView p;
    p.id = id;
    p.priority = {0, id};
    peers_.push_back(std::move(p));
  }
  for (const PeerView& p : peers_)
    view_.push_back(&p);
  next_cell_.assign(peers_.size(), kNoCell);
  placed_at_.assign(peers_.size(), std::nullopt);
  // The first look sees every peer (tests and the runner fill views in by hand).
  is_dirty_.assign(peers_.size(), 1);
  for (std::size_t k = 0; k < peers_.size(); ++k)
    dirty_.push_back(k);
  next_cell_stale_.assign(peers_.size(), 0);
}

PeerView* PeerTable::find(RobotId id) {
  const int index = fleet_->indexOf(id);
  if (index < 0 || index == self_index_) return nullptr;
  return &peers_[static_cast<std::size_t>(index > self_index_ && self_index_ >= 0 ? index - 1
                                                                                  : index)];
}

const PeerView* PeerTable::find(RobotId id) const {
  return const_cast<PeerTable*>(this)->find(id);
}

namespace {

constexpr std::uint64_t kDenseWriters = 1 << 16;

}  // namespace

void PeerTable::noteWriter(std::uint64_t writer, RobotId id) {
  if (writer >= kDenseWriters) {
    other_writers_[writer] = id;
    return;
  }
  if (writer >= writer_robot_.size()) {
    writer_robot_.resize(writer + 1);
    writer_known_.resize(writer + 1);
  }
  writer_robot_[writer] = id;
  writer_known_[writer] = true;
}

std::optional<RobotId> PeerTable::robotOfWriter(std::uint64_t writer) const {
  if (writer < writer_robot_.size() && writer_known_[writer]) return writer_robot_[writer];
  const auto it = other_writers_.find(writer);
  if (it == other_writers_.end()) return std::nullopt;
  return it->second;
}

void PeerTable::markChanged(RobotId id) {
  changed_.insert(id);
  markHigherDirty(id);
}

void PeerTable::markHigherDirty(RobotId id) {
  const PeerView* p = find(id);
  if (p == nullptr) return;
  const auto k = static_cast<std::size_t>(p - peers_.data());
  if (!is_dirty_[k]) {
    is_dirty_[k] = 1;
    dirty_.push_back(k);
  }
}

std::vector<RobotId> PeerTable::enteringNext(Cell cell) const {
  std::vector<RobotId> ids;
  for (std::size_t k = 0; k < next_cell_.size(); ++k) {
    if (next_cell_stale_[k]) {
      const PeerView& p = peers_[k];
      const TimedPath* plan = p.executingPlan();
      next_cell_[k] = plan && p.step_index + 1 < static_cast<int>(plan->cells.size())
                          ? plan->cells[static_cast<std::size_t>(p.step_index + 1)]
                          : kNoCell;
      next_cell_stale_[k] = 0;
    }
    if (next_cell_[k] == cell) ids.push_back(peers_[k].id);
  }
  return ids;
}

void PeerTable::refreshAbove(std::size_t k) const {
  const PeerView& p = peers_[k];
  const bool above = p.priority < self_priority_;
  // above_ is in the order of the keys its robots were placed with.
  const auto placed_before = [this](const PeerView* a, const PriorityKey& key) {
    return *placed_at_[static_cast<std::size_t>(a - peers_.data())] < key;
  };
  std::optional<PriorityKey>& placed = placed_at_[k];
  if (placed && (!above || *placed != p.priority)) {
    // Found by the key it was placed with (its priority may have changed since).
    auto it = std::lower_bound(above_.begin(), above_.end(), *placed, placed_before);
    while (*it != &p)
      ++it;
    above_.erase(it);
    placed.reset();
  }
  if (above && !placed) {
    above_.insert(std::lower_bound(above_.begin(), above_.end(), p.priority, placed_before), &p);
    placed = p.priority;
  }
  const bool counts = above && p.alive && !p.plans.empty();
  const auto it = higher_versions_.find(p.id);
  if (!counts) {
    if (it == higher_versions_.end()) return;
    higher_versions_.erase(it);
  } else if (it == higher_versions_.end()) {
    higher_versions_.emplace(p.id, p.latestVersion());
  } else if (it->second != p.latestVersion()) {
    it->second = p.latestVersion();
  } else {
    return;
  }
  ++higher_stamp_;
}

void PeerTable::refreshHigherView() const {
  if (dirty_.empty()) return;
  for (const std::size_t k : dirty_) {
    is_dirty_[k] = 0;
    refreshAbove(k);
  }
  dirty_.clear();
  final_dirty_ = true;
}

const std::map<RobotId, std::uint32_t>& PeerTable::higherPriorityVersions() const {
  refreshHigherView();
  return higher_versions_;
}

bool PeerTable::higherPrioritySettled() const {
  refreshHigherView();
  if (final_dirty_) {
    higher_final_ = plansAboveAreFinalInOrder(above_);
    final_dirty_ = false;
  }
  return higher_final_;
}

std::vector<Cell> PeerTable::deadCells(Cell except) const {
  std::vector<Cell> dead;
  for (const PeerView& p : peers_) {
    if (p.alive) continue;
    for (const Cell c : p.deadCells())
      if (c != except) dead.push_back(c);
  }
  return dead;
}

}  // namespace mrp::agent
