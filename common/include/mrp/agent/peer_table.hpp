// What one robot knows of the others (one mrp::PeerView each, for every robot of the fleet but
// itself; a robot never heard of has an empty view, which every rule ignores), which writer
// speaks for whom, and what changed since the planner last looked. Derived views (the plans
// above us and whether they are final; who enters a cell next) are kept up to date or cached:
// they are asked several times per decision.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "mrp/agent/fleet_ids.hpp"
#include "mrp/fleet_view.hpp"

namespace mrp::agent {

class PeerTable {
 public:
  PeerTable(RobotId self, const FleetIds& fleet, PriorityKey self_priority);

  /// The view of peer `id` (a robot of the fleet, not us), or nullptr.
  PeerView* find(RobotId id);
  const PeerView* find(RobotId id) const;
  /// Same for an id known to be a peer's.
  PeerView& peer(RobotId id) { return *find(id); }
  /// Every peer, in id order.
  const std::vector<PeerView>& all() const { return peers_; }
  std::vector<PeerView>& all() { return peers_; }
  /// Every peer, for the execution rule (mrp/fleet_view.hpp).
  const std::vector<const PeerView*>& view() const { return view_; }

  /// The transport told us which robot a writer speaks for (a valid sample of it).
  void noteWriter(std::uint64_t writer, RobotId id);
  std::optional<RobotId> robotOfWriter(std::uint64_t writer) const;

  /// Robot `id`'s plans or liveness changed: the planner checks it again.
  void markChanged(RobotId id);
  /// Something the view of the robots above us may depend on changed at robot `id`.
  void markHigherDirty(RobotId id);
  const std::set<RobotId>& changed() const { return changed_; }
  void clearChanged() { changed_.clear(); }

  /// The plan versions of the live robots above us that have a plan.
  const std::map<RobotId, std::uint32_t>& higherPriorityVersions() const;
  /// True when those plans are final (mrp::plansAboveAreFinal).
  bool higherPrioritySettled() const;
  /// Changes whenever higherPriorityVersions() does.
  std::uint64_t higherVersionsStamp() const {
    refreshHigherView();
    return higher_stamp_;
  }

  /// Robot `id`'s plans or progress changed: where its executed plan goes next is looked up
  /// again when next asked.
  void reindex(RobotId id) {
    next_cell_stale_[static_cast<std::size_t>(find(id) - peers_.data())] = 1;
  }
  /// The robots whose executed plan's next step enters `cell` (sorted by id). Only a parked
  /// robot asks, so the lookups wait for it: done on every state received, they cost the
  /// simulator of a large fleet a fifth of its time (each reads the peer's plan).
  std::vector<RobotId> enteringNext(Cell cell) const;

  /// Every cell a dead robot may hold, less `except` (the cell we stand in: not theirs).
  std::vector<Cell> deadCells(Cell except) const;

 private:
  void refreshHigherView() const;
  /// Brings peer k's place in above_ and its entry in higher_versions_ up to date.
  void refreshAbove(std::size_t k) const;

  const FleetIds* fleet_;
  int self_index_;
  PriorityKey self_priority_;
  std::vector<PeerView> peers_;
  std::vector<const PeerView*> view_;
  // Writer identities are small numbers (the transports number them): robot by writer, and
  // the rare large one in a map.
  std::vector<RobotId> writer_robot_;
  std::vector<bool> writer_known_;
  std::map<std::uint64_t, RobotId> other_writers_;
  std::set<RobotId> changed_;
  // By position in peers_: the next cell of each one's executed plan, and whether it is stale.
  mutable std::vector<Cell> next_cell_;
  mutable std::vector<char> next_cell_stale_;
  // The view of the robots above us, brought up to date robot by robot: refreshing it whole
  // on every change was cubic in the fleet (each robot, each change of each robot above it).
  mutable std::map<RobotId, std::uint32_t> higher_versions_;
  mutable std::vector<const PeerView*> above_;                 // priority < ours, by priority
  mutable std::vector<std::optional<PriorityKey>> placed_at_;  // by position: where in above_
  mutable std::vector<std::size_t> dirty_;                     // positions in peers_
  mutable std::vector<char> is_dirty_;
  mutable bool higher_final_ = false;
  mutable bool final_dirty_ = true;
  mutable std::uint64_t higher_stamp_ = 0;
};

}  // namespace mrp::agent
