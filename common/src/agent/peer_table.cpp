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
  // Only robots above us count in the view; a robot's first plan may place it above us.
  if (const PeerView* p = find(id); p != nullptr && p->priority < self_priority_)
    higher_dirty_ = true;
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

void PeerTable::refreshHigherView() const {
  if (!higher_dirty_) return;
  std::map<RobotId, std::uint32_t> versions;
  for (const PeerView& p : peers_) {
    if (p.alive && p.priority < self_priority_ && !p.plans.empty())
      versions.emplace_hint(versions.end(), p.id, p.latestVersion());
  }
  if (versions != higher_versions_) {
    higher_versions_ = std::move(versions);
    ++higher_stamp_;
  }
  higher_final_ = plansAboveAreFinal(view_, self_priority_);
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
  for (const PeerView& p : peers_) {
    if (p.alive) continue;
    for (const Cell c : p.deadCells())
      if (c != except) dead.push_back(c);
  }
  return dead;
}

}  // namespace mrp::agent
