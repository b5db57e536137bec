#include "mrp/explore/greedy_mapping.hpp"

#include <algorithm>

namespace mrp::explore {

namespace {

bool marked(const std::vector<std::uint8_t>& marks, Cell c) {
  return !marks.empty() && marks[static_cast<std::size_t>(c)] != 0;
}

int gainAt(const BeliefMap& belief, Cell c, const SensorModel& sensor,
           const std::vector<std::uint8_t>& claimed) {
  int gain = 0;
  forEachPredictedUnknown(belief, c, sensor, [&](Cell u) { gain += marked(claimed, u) ? 0 : 1; });
  return gain;
}

}  // namespace

void claimSightings(const BeliefMap& belief, const std::vector<Cell>& path,
                    const SensorModel& sensor, std::vector<std::uint8_t>& claimed) {
  claimed.resize(static_cast<std::size_t>(belief.size()), 0);
  Cell previous = kNoCell;
  for (const Cell c : path) {
    if (c == previous) continue;  // a wait sees nothing new
    previous = c;
    forEachPredictedUnknown(belief, c, sensor,
                            [&](Cell u) { claimed[static_cast<std::size_t>(u)] = 1; });
  }
}

std::optional<GreedyTarget> closestInformativeCell(const BeliefMap& belief, Cell from,
                                                   const SensorModel& sensor,
                                                   const std::vector<std::uint8_t>& claimed,
                                                   const std::vector<std::uint8_t>& avoid,
                                                   const std::vector<std::uint8_t>& impassable) {
  if (!belief.knownFree(from)) return std::nullopt;
  const Grid free = belief.knownFreeGrid();
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(belief.size()), 0);
  std::vector<Cell> layer{from};
  seen[static_cast<std::size_t>(from)] = 1;
  // Breadth first, one distance at a time, each layer in cell order: the closest, then smallest.
  for (int distance = 0; !layer.empty(); ++distance) {
    std::sort(layer.begin(), layer.end());
    for (const Cell c : layer) {
      if (marked(avoid, c) || belief.viewpoint(c)) continue;
      if (const int gain = gainAt(belief, c, sensor, claimed); gain > 0)
        return GreedyTarget{c, distance, gain};
    }
    std::vector<Cell> next;
    for (const Cell c : layer) {
      for (const Cell n : free.neighbours(c)) {
        if (seen[static_cast<std::size_t>(n)] || marked(impassable, n)) continue;
        seen[static_cast<std::size_t>(n)] = 1;
        next.push_back(n);
      }
    }
    layer = std::move(next);
  }
  return std::nullopt;
}

bool explorationLeft(const BeliefMap& belief, Cell from, const SensorModel& sensor) {
  return closestInformativeCell(belief, from, sensor, {}).has_value();
}

}  // namespace mrp::explore
