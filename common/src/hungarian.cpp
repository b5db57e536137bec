#include "mrp/hungarian.hpp"

#include <limits>
#include <stdexcept>

namespace mrp {
namespace {

// rows <= cols. Classic potentials formulation (1-based with a virtual column 0): for each row,
// grow a shortest-path tree over columns with reduced costs until a free column is reached, then
// augment. Reduced costs stay >= 0, which is what makes the result optimal.
std::vector<std::size_t> assignRows(const std::vector<std::vector<std::int64_t>>& a,
                                    std::size_t rows, std::size_t cols) {
  constexpr std::int64_t kInf = std::numeric_limits<std::int64_t>::max() / 4;
  std::vector<std::int64_t> u(rows + 1, 0);
  std::vector<std::int64_t> v(cols + 1, 0);
  std::vector<std::size_t> row_at(cols + 1, 0);  // row_at[j]: row matched to column j (0: none)
  std::vector<std::size_t> way(cols + 1, 0);
  for (std::size_t i = 1; i <= rows; ++i) {
    row_at[0] = i;
    std::size_t j0 = 0;
    std::vector<std::int64_t> minv(cols + 1, kInf);
    std::vector<bool> used(cols + 1, false);
    do {
      used[j0] = true;
      const std::size_t i0 = row_at[j0];
      std::int64_t delta = kInf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= cols; ++j) {
        if (used[j]) continue;
        const std::int64_t reduced = a[i0 - 1][j - 1] - u[i0] - v[j];
        if (reduced < minv[j]) {
          minv[j] = reduced;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= cols; ++j) {
        if (used[j]) {
          u[row_at[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (row_at[j0] != 0);
    do {  // augment along the alternating path back to the virtual column
      const std::size_t j1 = way[j0];
      row_at[j0] = row_at[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<std::size_t> column_of_row(rows, kUnassigned);
  for (std::size_t j = 1; j <= cols; ++j) {
    if (row_at[j] != 0) column_of_row[row_at[j] - 1] = j - 1;
  }
  return column_of_row;
}

}  // namespace

AssignmentResult solveAssignment(const std::vector<std::vector<std::int64_t>>& cost) {
  const std::size_t rows = cost.size();
  const std::size_t cols = rows == 0 ? 0 : cost[0].size();
  for (const auto& row : cost) {
    if (row.size() != cols) throw std::invalid_argument("solveAssignment: ragged cost matrix");
  }
  AssignmentResult result;
  result.column_of_row.assign(rows, kUnassigned);
  result.row_of_column.assign(cols, kUnassigned);
  if (rows == 0 || cols == 0) return result;
  if (rows <= cols) {
    result.column_of_row = assignRows(cost, rows, cols);
  } else {
    // More rows than columns: assign the columns to rows on the transpose.
    std::vector<std::vector<std::int64_t>> t(cols, std::vector<std::int64_t>(rows));
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < cols; ++c)
        t[c][r] = cost[r][c];
    }
    const std::vector<std::size_t> row_of_column = assignRows(t, cols, rows);
    for (std::size_t c = 0; c < cols; ++c)
      result.column_of_row[row_of_column[c]] = c;
  }
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t c = result.column_of_row[r];
    if (c == kUnassigned) continue;
    result.row_of_column[c] = r;
    result.total_cost += cost[r][c];
  }
  return result;
}

}  // namespace mrp
