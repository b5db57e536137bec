// The one solution checker every test and the runner use: obstacles, 4-neighbour moves, vertex
// and swap conflicts (robots stay in their last cell for ever), starts and goals, and costs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mrp/instance.hpp"
#include "mrp/path.hpp"

namespace mrp {

enum class ConflictType { Vertex, Swap };

struct Conflict {
  ConflictType type = ConflictType::Vertex;
  std::size_t robot_a = 0;  // indices into the path list
  std::size_t robot_b = 0;
  int tick =
      0;  // vertex: both in cell_a at tick; swap: they exchange cells between tick and tick+1
  Cell cell_a = kNoCell;
  Cell cell_b = kNoCell;
};

/// All vertex and swap conflicts between paths that start at tick 0 and stay at their last cell.
std::vector<Conflict> findConflicts(const std::vector<Path>& paths, int grid_size);

struct ValidationReport {
  std::vector<std::string> errors;  // one line each: what is wrong, which robot, which tick
  std::vector<Conflict> conflicts;
  std::vector<int> costs;  // per robot, as in docs/design.md section 1
  std::int64_t sum_of_costs = 0;
  int makespan = 0;
  bool valid() const { return errors.empty() && conflicts.empty(); }
};

ValidationReport validateSolution(const Instance& instance, const std::vector<Path>& paths);

std::string describe(const Conflict& c, const Instance& instance);

}  // namespace mrp
