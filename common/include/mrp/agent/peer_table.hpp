// What one robot knows of the others (one mrp::PeerView each), which writer speaks for whom, and
// what changed since the planner last looked. Derived views (the plans above us and whether they
// are final) are cached: they are asked several times per decision, and the finality check sorts
// the robots above us.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "mrp/fleet_view.hpp"

namespace mrp::agent {

class PeerTable {
 public:
  explicit PeerTable(PriorityKey self_priority) : self_priority_(self_priority) {}

  /// The view of robot `id`, created empty on first use.
  PeerView& peer(RobotId id);
  const PeerView* find(RobotId id) const;
  const std::map<RobotId, PeerView>& all() const { return peers_; }
  std::map<RobotId, PeerView>& all() { return peers_; }
  /// Every peer, for the execution rule (mrp/fleet_view.hpp).
  std::vector<const PeerView*> view() const;

  /// The transport told us which robot a writer speaks for (its first valid sample).
  void noteWriter(std::uint64_t writer, RobotId id) { writers_[writer] = id; }
  std::optional<RobotId> robotOfWriter(std::uint64_t writer) const;

  /// Robot `id`'s plans or liveness changed: the planner checks it again.
  void markChanged(RobotId id) {
    changed_.insert(id);
    higher_dirty_ = true;
  }
  /// Something the view of the robots above us depends on changed.
  void markHigherDirty() { higher_dirty_ = true; }
  const std::set<RobotId>& changed() const { return changed_; }
  void clearChanged() { changed_.clear(); }

  /// The plan versions of the live robots above us that have a plan.
  const std::map<RobotId, std::uint32_t>& higherPriorityVersions() const;
  /// True when those plans are final (mrp::plansAboveAreFinal).
  bool higherPrioritySettled() const;

  /// Every cell a dead robot may hold, less `except` (the cell we stand in: not theirs).
  std::vector<Cell> deadCells(Cell except) const;

 private:
  void refreshHigherView() const;

  PriorityKey self_priority_;
  std::map<RobotId, PeerView> peers_;
  std::map<std::uint64_t, RobotId> writers_;
  std::set<RobotId> changed_;
  mutable std::map<RobotId, std::uint32_t> higher_versions_;
  mutable bool higher_final_ = false;
  mutable bool higher_dirty_ = true;
};

}  // namespace mrp::agent
