#include "mrp/team/formation.hpp"

#include <stdexcept>

#include "mrp/distance_table.hpp"

namespace mrp::team {

FormationShape formationShapeOf(const std::string& name) {
  if (name == "line") return FormationShape::Line;
  if (name == "column") return FormationShape::Column;
  if (name == "wedge") return FormationShape::Wedge;
  if (name == "box") return FormationShape::Box;
  throw std::invalid_argument("unknown formation '" + name +
                              "' (expected line, column, wedge, box or a list of offsets)");
}

std::string toString(FormationShape shape) {
  switch (shape) {
    case FormationShape::Line:
      return "line";
    case FormationShape::Column:
      return "column";
    case FormationShape::Wedge:
      return "wedge";
    case FormationShape::Box:
      return "box";
    case FormationShape::Custom:
      break;
  }
  return "custom";
}

std::vector<Offset> presetOffsets(FormationShape shape, std::size_t members, int spacing) {
  std::vector<Offset> out;
  for (std::size_t i = 0; i < members; ++i) {
    const int k = static_cast<int>(i);
    const int side = k % 2 == 0 ? 1 : -1;  // left, then right
    const int pair = k / 2 + 1;            // how far out the pair is
    switch (shape) {
      case FormationShape::Line:
        out.emplace_back(0, side * pair * spacing);
        break;
      case FormationShape::Column:
        out.emplace_back(-(k + 1) * spacing, 0);
        break;
      case FormationShape::Wedge:
        out.emplace_back(-pair * spacing, side * pair * spacing);
        break;
      case FormationShape::Box: {
        // The leader's row holds two (left, right), each row behind it three.
        if (k < 2) {
          out.emplace_back(0, side * spacing);
        } else {
          const int row = (k - 2) / 3 + 1;
          const int column = (k - 2) % 3 - 1;  // -1, 0, 1: right, centre, left
          out.emplace_back(-row * spacing, -column * spacing);
        }
        break;
      }
      case FormationShape::Custom:
        throw std::invalid_argument("a custom formation has no preset offsets");
    }
  }
  return out;
}

Eigen::Vector2i headingVector(Direction heading) {
  switch (heading) {
    case Direction::East:
      return {1, 0};
    case Direction::North:
      return {0, -1};
    case Direction::West:
      return {-1, 0};
    case Direction::South:
      break;
  }
  return {0, 1};
}

Eigen::Matrix2i frameOf(Direction heading) {
  const Eigen::Vector2i forward = headingVector(heading);
  // With y pointing down, the left of (x, y) is (y, -x): east's left is north.
  const Eigen::Vector2i left(forward.y(), -forward.x());
  Eigen::Matrix2i m;
  m.col(0) = forward;
  m.col(1) = left;
  return m;
}

Point slotPoint(Point leader, Direction heading, const Offset& offset) {
  const Eigen::Vector2i v = frameOf(heading) * offset;
  return {leader.x + v.x(), leader.y + v.y()};
}

Cell slotTarget(const Grid& grid, Cell leader, Direction heading, const Offset& offset,
                const std::deque<Cell>& trail, std::size_t rank, int spacing) {
  const Point slot = slotPoint(grid.pointOf(leader), heading, offset);
  if (grid.passable(slot)) {
    const int direct = std::abs(offset.x()) + std::abs(offset.y());
    if (cellsWithin(grid, leader, direct + 2).count(grid.cellOf(slot))) return grid.cellOf(slot);
  }
  if (trail.empty()) return kNoCell;
  const std::size_t back = rank * static_cast<std::size_t>(std::max(1, spacing));
  return back < trail.size() ? trail[trail.size() - 1 - back] : trail.front();
}

}  // namespace mrp::team
