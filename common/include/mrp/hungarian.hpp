// Optimal one-task-per-robot assignment: the Hungarian algorithm (Kuhn 1955, Munkres 1957) in
// its O(n^2 m) shortest-augmenting-path form with row and column potentials (Jonker-Volgenant
// style). The optimal reference for the task market's tests and benchmarks (docs/design.md
// section 2).
//
// Debian offers no C++ Hungarian library (python3-munkres and a Perl module only; liblemon-dev
// solves it as min-cost flow but would add a dependency to every build for 80 lines).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mrp {

inline constexpr std::size_t kUnassigned = static_cast<std::size_t>(-1);

struct AssignmentResult {
  /// column assigned to each row; kUnassigned for the rows left over when rows > columns.
  std::vector<std::size_t> column_of_row;
  /// row assigned to each column; kUnassigned for the columns left over when columns > rows.
  std::vector<std::size_t> row_of_column;
  std::int64_t total_cost = 0;
};

/// Minimum-cost assignment on a rectangular matrix cost[row][column] (all rows of one length):
/// min(rows, columns) pairs, each row and each column used at most once. Costs must be finite
/// and small enough that their sum does not overflow. Throws std::invalid_argument on a ragged
/// matrix.
AssignmentResult solveAssignment(const std::vector<std::vector<std::int64_t>>& cost);

}  // namespace mrp
