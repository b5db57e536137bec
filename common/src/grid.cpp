#include "mrp/grid.hpp"

#include <algorithm>
#include <stdexcept>

namespace mrp {

Grid::Grid(int width, int height, std::vector<std::uint8_t> cells)
    : width_(width), height_(height), passable_(std::move(cells)) {
  if (width <= 0 || height <= 0 ||
      passable_.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw std::invalid_argument("grid: size does not match width * height");
  }
  const auto n = static_cast<std::size_t>(size());
  adjacency_.assign(4 * n, kNoCell);
  degree_.assign(n, 0);
  for (Cell c = 0; c < size(); ++c) {
    if (!passable_[static_cast<std::size_t>(c)]) continue;
    ++passable_count_;
    const Point p = pointOf(c);
    // Fixed order (left, right, up, down) keeps every search deterministic.
    const Point candidates[4] = {{p.x - 1, p.y}, {p.x + 1, p.y}, {p.x, p.y - 1}, {p.x, p.y + 1}};
    auto& deg = degree_[static_cast<std::size_t>(c)];
    for (const Point& q : candidates) {
      if (passable(q)) adjacency_[4 * static_cast<std::size_t>(c) + deg++] = cellOf(q);
    }
  }
}

bool Grid::adjacent(Cell a, Cell b) const {
  if (!passable(a)) return false;
  const auto n = neighbours(a);
  return std::find(n.begin(), n.end(), b) != n.end();
}

std::vector<std::string> Grid::toRows() const {
  std::vector<std::string> rows(static_cast<std::size_t>(height_), std::string(width_, '@'));
  for (Cell c = 0; c < size(); ++c) {
    if (passable(c)) {
      const Point p = pointOf(c);
      rows[static_cast<std::size_t>(p.y)][static_cast<std::size_t>(p.x)] = '.';
    }
  }
  return rows;
}

std::string toString(Point p) {
  return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
}

Grid Grid::withBlocked(const std::vector<Cell>& cells) const {
  std::vector<std::uint8_t> open = passable_;
  for (const Cell c : cells) {
    if (inBounds(c)) open[static_cast<std::size_t>(c)] = 0;
  }
  return Grid(width_, height_, std::move(open));
}

}  // namespace mrp
