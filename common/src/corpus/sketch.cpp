#include "sketch.hpp"

#include <algorithm>

namespace mrp::corpus::detail {

std::uint64_t Random::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

int Random::between(int lo, int hi) {
  const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
  return lo + static_cast<int>(next() % span);
}

bool Sketch::isFree(int x, int y) const {
  return x >= 0 && y >= 0 && x < width() && y < height() &&
         rows_[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] == '.';
}

void Sketch::carve(int x0, int y0, int x1, int y1) {
  for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y)
    for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x)
      set(x, y, '.');
}

std::vector<Point> Sketch::freeCells() const {
  std::vector<Point> out;
  for (int y = 0; y < height(); ++y)
    for (int x = 0; x < width(); ++x)
      if (isFree(x, y)) out.push_back({x, y});
  return out;
}

Grid Sketch::grid() const {
  std::vector<std::uint8_t> passable;
  for (const std::string& row : rows_)
    for (const char c : row)
      passable.push_back(c == '.' ? 1 : 0);
  return Grid(width(), height(), std::move(passable));
}

Scenario blankScenario(const std::string& family, std::uint64_t seed, Grid grid) {
  Scenario s;
  s.name = family + "-" + std::to_string(seed);
  s.map_source = "inline";
  s.grid = std::move(grid);
  s.step_ms = 200;
  s.seed = seed;
  return s;
}

void addRobots(Scenario& s, const std::vector<Point>& starts, const std::vector<Point>& goals) {
  for (std::size_t i = 0; i < starts.size(); ++i)
    s.robots.push_back({static_cast<RobotId>(s.robots.size() + 1), starts[i], goals[i]});
}

}  // namespace mrp::corpus::detail
