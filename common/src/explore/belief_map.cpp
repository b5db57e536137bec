#include "mrp/explore/belief_map.hpp"

#include <algorithm>
#include <stdexcept>

namespace mrp::explore {

BeliefMap::BeliefMap(int width, int height)
    : width_(width),
      height_(height),
      cells_(static_cast<std::size_t>(width * height), 0),
      viewpoints_(cells_.size(), 0) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("belief map without cells");
}

bool BeliefMap::observe(Cell c, Belief b) {
  if (!inBounds(c) || b == Belief::Unknown) return false;
  std::uint8_t& held = cells_[static_cast<std::size_t>(c)];
  const auto joined = std::max(held, static_cast<std::uint8_t>(b));
  if (joined == held) return false;
  if (held == 0) ++known_;
  held = joined;
  return true;
}

std::vector<Cell> BeliefMap::observe(const Observation& o) {
  std::vector<Cell> changed;
  markViewpoint(o.from);
  for (const Cell c : o.free)
    if (observe(c, Belief::Free)) changed.push_back(c);
  for (const Cell c : o.blocked)
    if (observe(c, Belief::Blocked)) changed.push_back(c);
  return changed;
}

bool BeliefMap::markViewpoint(Cell c) {
  if (!inBounds(c) || viewpoints_[static_cast<std::size_t>(c)]) return false;
  viewpoints_[static_cast<std::size_t>(c)] = 1;
  return true;
}

bool BeliefMap::merge(const BeliefMap& other) {
  if (other.width_ != width_ || other.height_ != height_)
    throw std::invalid_argument("belief maps of different sizes");
  bool changed = false;
  for (Cell c = 0; c < size(); ++c) {
    changed |= observe(c, other.at(c));
    if (other.viewpoint(c)) changed |= markViewpoint(c);
  }
  return changed;
}

Grid BeliefMap::knownFreeGrid() const {
  std::vector<std::uint8_t> passable(cells_.size());
  std::transform(cells_.begin(), cells_.end(), passable.begin(), [](std::uint8_t b) {
    return static_cast<std::uint8_t>(b == static_cast<std::uint8_t>(Belief::Free));
  });
  return Grid(width_, height_, std::move(passable));
}

}  // namespace mrp::explore
