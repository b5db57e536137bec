// Seeded random maps and instances shared by the planner tests.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "mrp/grid.hpp"
#include "mrp/instance.hpp"

namespace mrp::test {

/// Obstacles with the given density; the largest connected region is kept passable, the rest
/// becomes blocked, so every start/goal pair on the grid is connected.
Grid randomGrid(int width, int height, double obstacle_density, std::mt19937_64& rng);
/// Warehouse-like: shelf blocks separated by one-cell aisles.
Grid warehouseGrid(int shelves_x, int shelves_y, int shelf_length);
/// Rooms connected by doors.
Grid roomsGrid(int rooms_x, int rooms_y, int room_size, std::mt19937_64& rng);
/// k agents with distinct random starts and distinct random goals.
Instance randomInstance(const Grid& grid, std::size_t k, std::mt19937_64& rng);
/// A random walk of `length` ticks from a random passable cell (waits included).
std::vector<Cell> randomWalk(const Grid& grid, int length, std::mt19937_64& rng);

}  // namespace mrp::test
