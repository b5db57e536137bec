// Space utilization optimization, SUO (Han and Yu, "Optimizing Space Utilization for More
// Effective Multi-Robot Path Planning", ICRA 2022), as lacam3 uses it to guide PIBT (Okumura,
// "Engineering LaCAM*", AAMAS 2024): each agent gets a path of length at most its distance plus
// a margin that collides as little as possible with the others' (planned one agent at a time,
// in random order, against all the others' paths, for as long as the collisions drop). PIBT
// then prefers, from a cell of that path, the path's next cell: agents spread over the map
// instead of all taking the same shortest corridor.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "mrp/deadline.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/instance.hpp"

namespace mrp {

class SpaceUtilization {
 public:
  /// `to_goal[i]` holds agent i's distances to its goal.
  SpaceUtilization(const Instance& instance, const std::vector<const DistanceTable*>& to_goal,
                   int margin, std::uint64_t seed, const Deadline& deadline);

  /// The cell after `at` on the agent's path; kNoCell if `at` is not on it.
  Cell next(int agent, Cell at) const {
    const auto& m = next_[static_cast<std::size_t>(agent)];
    const auto it = m.find(at);
    return it == m.end() ? kNoCell : it->second;
  }
  /// Collisions left between the paths (vertex, swap, and passing a parked agent).
  std::int64_t collisions() const { return collisions_; }
  int rounds() const { return rounds_; }

 private:
  std::vector<std::unordered_map<Cell, Cell>> next_;
  std::int64_t collisions_ = 0;
  int rounds_ = 0;
};

}  // namespace mrp
