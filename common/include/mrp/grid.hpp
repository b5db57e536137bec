// 4-connected occupancy grid: the map model of docs/design.md section 1.
#pragma once

#include <array>
#include <compare>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mrp {

/// A cell is indexed y * width + x.
using Cell = std::int32_t;
inline constexpr Cell kNoCell = -1;

/// x is the column and y the row, both 0-based from the top-left corner.
struct Point {
  int x = 0;
  int y = 0;
  auto operator<=>(const Point&) const = default;
};

class Grid {
 public:
  Grid() = default;
  /// passable[y * width + x] != 0 for free cells. Throws std::invalid_argument on a size mismatch.
  Grid(int width, int height, std::vector<std::uint8_t> passable);

  int width() const { return width_; }
  int height() const { return height_; }
  int size() const { return width_ * height_; }
  int passableCount() const { return passable_count_; }

  bool inBounds(Point p) const { return p.x >= 0 && p.y >= 0 && p.x < width_ && p.y < height_; }
  bool inBounds(Cell c) const { return c >= 0 && c < size(); }
  /// False for cells outside the map too.
  bool passable(Cell c) const { return inBounds(c) && passable_[static_cast<std::size_t>(c)] != 0; }
  bool passable(Point p) const { return inBounds(p) && passable(cellOf(p)); }
  /// This map with the given cells blocked too (kNoCell and cells outside are ignored).
  Grid withBlocked(const std::vector<Cell>& cells) const;

  Cell cellOf(Point p) const { return p.y * width_ + p.x; }
  Point pointOf(Cell c) const { return {c % width_, c / width_}; }

  /// Passable 4-neighbours of a passable cell (empty for blocked cells).
  std::span<const Cell> neighbours(Cell c) const {
    const auto i = static_cast<std::size_t>(c);
    return {adjacency_.data() + 4 * i, degree_[i]};
  }
  bool adjacent(Cell a, Cell b) const;

  /// MovingAI convention: '.', 'G' and 'S' are passable, every other character is blocked.
  static bool isPassableChar(char ch) { return ch == '.' || ch == 'G' || ch == 'S'; }

  /// One string per row, top row first, using the MovingAI characters.
  std::vector<std::string> toRows() const;

 private:
  int width_ = 0;
  int height_ = 0;
  int passable_count_ = 0;
  std::vector<std::uint8_t> passable_;
  std::vector<Cell> adjacency_;  // 4 slots per cell, the first degree_[c] are used
  std::vector<std::uint8_t> degree_;
};

std::string toString(Point p);

}  // namespace mrp
