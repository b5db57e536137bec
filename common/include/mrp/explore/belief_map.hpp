// What a robot believes of a map it explores (docs/design.md section 11): each cell unknown,
// free or blocked. Beliefs only grow and merging is a join (unknown < free, unknown < blocked;
// free and blocked, which a true static map never gives, join to blocked, the safe side), so
// the same observations give the same belief in any order and any number of times. It also
// marks the viewpoints, cells some sensor has looked from (a union, merged the same way): what
// a viewpoint still has unknown in range is hidden from it, so it is no target any more.
#pragma once

#include <cstdint>
#include <vector>

#include "mrp/explore/line_of_sight.hpp"
#include "mrp/grid.hpp"

namespace mrp::explore {

enum class Belief : std::uint8_t { Unknown = 0, Free = 1, Blocked = 2 };

class BeliefMap {
 public:
  BeliefMap(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  int size() const { return width_ * height_; }
  bool inBounds(Cell c) const { return c >= 0 && c < size(); }
  Point pointOf(Cell c) const { return {c % width_, c / width_}; }

  /// Unknown for cells outside the map too.
  Belief at(Cell c) const {
    return inBounds(c) ? static_cast<Belief>(cells_[static_cast<std::size_t>(c)]) : Belief::Unknown;
  }
  bool known(Cell c) const { return at(c) != Belief::Unknown; }
  bool knownFree(Cell c) const { return at(c) == Belief::Free; }

  /// Joins one cell's belief; true if it changed. Cells outside the map are ignored.
  bool observe(Cell c, Belief b);
  /// Joins an observation and marks its viewpoint; the cells whose belief changed, in the
  /// observation's order.
  std::vector<Cell> observe(const Observation& o);
  /// A sensor looked from `c`; true if that is new.
  bool markViewpoint(Cell c);
  bool viewpoint(Cell c) const {
    return inBounds(c) && viewpoints_[static_cast<std::size_t>(c)] != 0;
  }
  /// Joins another robot's belief; true if ours changed.
  bool merge(const BeliefMap& other);

  int knownCount() const { return known_; }
  /// The known-free cells as a grid to plan on (unknown and blocked cells are not passable).
  Grid knownFreeGrid() const;

  bool operator==(const BeliefMap& o) const {
    return width_ == o.width_ && height_ == o.height_ && cells_ == o.cells_ &&
           viewpoints_ == o.viewpoints_;
  }

 private:
  int width_;
  int height_;
  int known_ = 0;
  std::vector<std::uint8_t> cells_;
  std::vector<std::uint8_t> viewpoints_;
};

}  // namespace mrp::explore
