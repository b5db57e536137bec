// The drawing board of the corpus generators: a seeded random source that gives the same numbers
// on every platform (std distributions do not), and a character map to carve corridors, walls
// and bays in before it becomes a Scenario.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mrp/scenario.hpp"

namespace mrp::corpus::detail {

/// SplitMix64 (Steele, Lea and Flood, OOPSLA 2014): tiny, well mixed, fully specified.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  /// Uniform in [lo, hi] (lo <= hi); the modulo bias is far below anything a corpus notices.
  int between(int lo, int hi);
  bool chance(int percent) { return between(0, 99) < percent; }
  /// Fisher-Yates, so the order is the same everywhere.
  template <class T>
  void shuffle(std::vector<T>& items) {
    for (std::size_t i = items.size(); i > 1; --i)
      std::swap(items[i - 1], items[static_cast<std::size_t>(between(0, static_cast<int>(i) - 1))]);
  }
  /// `count` distinct items of `items`, in a random order (all of them if there are fewer).
  template <class T>
  std::vector<T> pick(std::vector<T> items, std::size_t count) {
    shuffle(items);
    if (items.size() > count) items.resize(count);
    return items;
  }

 private:
  std::uint64_t state_;
};

/// A map being drawn: '@' blocked, '.' free.
class Sketch {
 public:
  Sketch(int width, int height, char fill) : rows_(height, std::string(width, fill)) {}
  int width() const { return static_cast<int>(rows_.front().size()); }
  int height() const { return static_cast<int>(rows_.size()); }
  void set(int x, int y, char c) {
    rows_[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] = c;
  }
  bool isFree(int x, int y) const;
  /// Free cells from (x0, y0) to (x1, y1), both included, in any order of the corners.
  void carve(int x0, int y0, int x1, int y1);
  /// Every free cell, row by row.
  std::vector<Point> freeCells() const;
  Grid grid() const;

 private:
  std::vector<std::string> rows_;
};

/// A scenario named "<family>-<seed>" on `grid`, with the defaults every corpus instance shares.
Scenario blankScenario(const std::string& family, std::uint64_t seed, Grid grid);
/// Adds robot ids 1, 2, ... in order: starts[i] -> goals[i].
void addRobots(Scenario& s, const std::vector<Point>& starts, const std::vector<Point>& goals);

}  // namespace mrp::corpus::detail
