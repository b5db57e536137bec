#include "random_instances.hpp"

#include <algorithm>
#include <stdexcept>

#include "mrp/distance_table.hpp"

namespace mrp::test {
namespace {

Grid keepLargestComponent(int width, int height, std::vector<std::uint8_t> cells) {
  const Grid raw(width, height, cells);
  std::vector<int> component(static_cast<std::size_t>(raw.size()), -1);
  int best = -1;
  int best_size = 0;
  for (Cell c = 0, id = 0; c < raw.size(); ++c) {
    if (!raw.passable(c) || component[static_cast<std::size_t>(c)] >= 0) continue;
    std::vector<Cell> stack{c};
    component[static_cast<std::size_t>(c)] = id;
    int size = 0;
    while (!stack.empty()) {
      const Cell x = stack.back();
      stack.pop_back();
      ++size;
      for (const Cell n : raw.neighbours(x)) {
        if (component[static_cast<std::size_t>(n)] < 0) {
          component[static_cast<std::size_t>(n)] = id;
          stack.push_back(n);
        }
      }
    }
    if (size > best_size) {
      best_size = size;
      best = id;
    }
    ++id;
  }
  for (std::size_t i = 0; i < cells.size(); ++i)
    cells[i] = component[i] == best ? 1 : 0;
  return Grid(width, height, std::move(cells));
}

}  // namespace

Grid randomGrid(int width, int height, double obstacle_density, std::mt19937_64& rng) {
  std::bernoulli_distribution blocked(obstacle_density);
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(width * height));
  for (auto& c : cells)
    c = blocked(rng) ? 0 : 1;
  return keepLargestComponent(width, height, std::move(cells));
}

Grid warehouseGrid(int shelves_x, int shelves_y, int shelf_length) {
  const int width = shelves_x * (shelf_length + 1) + 1;
  const int height = shelves_y * 2 + 1;
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(width * height), 1);
  for (int sy = 0; sy < shelves_y; ++sy) {
    for (int sx = 0; sx < shelves_x; ++sx) {
      for (int i = 0; i < shelf_length; ++i) {
        cells[static_cast<std::size_t>((2 * sy + 1) * width + sx * (shelf_length + 1) + 1 + i)] = 0;
      }
    }
  }
  return Grid(width, height, std::move(cells));
}

Grid roomsGrid(int rooms_x, int rooms_y, int room_size, std::mt19937_64& rng) {
  const int width = rooms_x * (room_size + 1) - 1;
  const int height = rooms_y * (room_size + 1) - 1;
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(width * height), 1);
  std::uniform_int_distribution<int> door(0, room_size - 1);
  for (int x = room_size; x < width; x += room_size + 1) {
    for (int y = 0; y < height; ++y)
      cells[static_cast<std::size_t>(y * width + x)] = 0;
    for (int ry = 0; ry < rooms_y; ++ry) {
      cells[static_cast<std::size_t>((ry * (room_size + 1) + door(rng)) * width + x)] = 1;
    }
  }
  for (int y = room_size; y < height; y += room_size + 1) {
    for (int x = 0; x < width; ++x)
      cells[static_cast<std::size_t>(y * width + x)] = 0;
    for (int rx = 0; rx < rooms_x; ++rx) {
      cells[static_cast<std::size_t>(y * width + rx * (room_size + 1) + door(rng))] = 1;
    }
  }
  return keepLargestComponent(width, height, std::move(cells));
}

Instance randomInstance(const Grid& grid, std::size_t k, std::mt19937_64& rng) {
  std::vector<Cell> free_cells;
  for (Cell c = 0; c < grid.size(); ++c) {
    if (grid.passable(c)) free_cells.push_back(c);
  }
  if (free_cells.size() < k) throw std::invalid_argument("grid too small for k agents");
  std::vector<Cell> starts = free_cells;
  std::vector<Cell> goals = free_cells;
  std::shuffle(starts.begin(), starts.end(), rng);
  std::shuffle(goals.begin(), goals.end(), rng);
  Instance instance{grid, {}};
  for (std::size_t i = 0; i < k; ++i) {
    instance.agents.push_back({static_cast<RobotId>(i), starts[i], goals[i]});
  }
  return instance;
}

std::vector<Cell> randomWalk(const Grid& grid, int length, std::mt19937_64& rng) {
  std::vector<Cell> free_cells;
  for (Cell c = 0; c < grid.size(); ++c) {
    if (grid.passable(c)) free_cells.push_back(c);
  }
  std::uniform_int_distribution<std::size_t> pick(0, free_cells.size() - 1);
  std::vector<Cell> walk{free_cells[pick(rng)]};
  for (int t = 1; t < length; ++t) {
    const auto n = grid.neighbours(walk.back());
    std::uniform_int_distribution<std::size_t> step(0, n.size());  // n.size() means wait
    const std::size_t s = step(rng);
    walk.push_back(s == n.size() ? walk.back() : n[s]);
  }
  return walk;
}

}  // namespace mrp::test
