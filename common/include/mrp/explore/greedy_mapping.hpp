// Greedy Mapping and its distributed form (the lecture's exploration technique; Butzke and
// Likhachev 2011; docs/design.md section 11). One robot always moves on a shortest path to the
// closest cell from which an unobserved cell becomes visible: every move gains information, so
// it maps everything reachable. In Distributed Greedy Mapping, robot R_i chooses after
// R_1..R_{i-1} and leaves out what their paths will see, so robots spread over the unknown.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "mrp/explore/belief_map.hpp"
#include "mrp/explore/line_of_sight.hpp"

namespace mrp::explore {

/// Calls `visit(cell)` for each unknown cell a sensor at `from` would see, predicted on the
/// belief: known blocked cells hide what is behind them, unknown ones are taken as transparent.
template <class Visit>
void forEachPredictedUnknown(const BeliefMap& belief, Cell from, const SensorModel& sensor,
                             Visit&& visit) {
  forEachVisible(
      belief.width(), belief.height(), belief.pointOf(from), sensor,
      [&](Point p) { return belief.at(p.y * belief.width() + p.x) == Belief::Blocked; },
      [&](Cell c) {
        if (!belief.known(c)) visit(c);
      });
}

/// One mark per cell: the unknown cells a robot walking `path` would see on the way (its claim).
void claimSightings(const BeliefMap& belief, const std::vector<Cell>& path,
                    const SensorModel& sensor, std::vector<std::uint8_t>& claimed);

struct GreedyTarget {
  Cell cell = kNoCell;
  int distance = 0;  // moves through known-free cells
  int gain = 0;      // unknown, unclaimed cells visible from it (predicted)
};

/// The closest known-free cell, by moves through known-free cells from `from`, from which an
/// unknown cell not marked in `claimed` (empty: none is) would become visible; ties go to the
/// smaller cell. Viewpoints are not chosen (what they still have unknown in range they cannot
/// see), nor cells marked in `avoid` (another robot ends there). Nullopt if there is none: what
/// `from` reaches is mapped, or everything left is claimed. Every free cell next to an unknown
/// one and not a viewpoint qualifies, so a robot that keeps going to these maps all it reaches.
/// Cells marked in `impassable` (dead robots' cells) are neither passed nor chosen.
std::optional<GreedyTarget> closestInformativeCell(
    const BeliefMap& belief, Cell from, const SensorModel& sensor,
    const std::vector<std::uint8_t>& claimed, const std::vector<std::uint8_t>& avoid = {},
    const std::vector<std::uint8_t>& impassable = {});

/// True if some known-free cell that `from` reaches sees an unknown cell: exploration from
/// `from` is not over.
bool explorationLeft(const BeliefMap& belief, Cell from, const SensorModel& sensor);

}  // namespace mrp::explore
