#include "mrp/corpus/hard_instances.hpp"

#include <algorithm>
#include <array>
#include <set>
#include <stdexcept>

#include "mrp/distance_table.hpp"
#include "sketch.hpp"

namespace mrp::corpus {

using detail::addRobots;
using detail::blankScenario;
using detail::Random;
using detail::Sketch;

namespace {

constexpr std::array kNames = {"corridor-ring", "dead-ends",    "doors",         "warehouse-aisles",
                               "head-on-swap",  "late-joiners", "released-tasks"};

/// Cells of `cells` that are not in `taken`.
std::vector<Point> without(const std::vector<Point>& cells, const std::vector<Point>& taken) {
  std::vector<Point> out;
  for (const Point p : cells)
    if (std::find(taken.begin(), taken.end(), p) == taken.end()) out.push_back(p);
  return out;
}

/// Some cells of `cells` that are in neither `used` list; they are added to `used`.
std::vector<Point> claim(Random& rng, const std::vector<Point>& cells, std::size_t count,
                         std::vector<Point>& used) {
  std::vector<Point> out = rng.pick(without(cells, used), count);
  used.insert(used.end(), out.begin(), out.end());
  return out;
}

/// Robots 1, 2, ... while cells last: robot i from a cell of zones(i).first to one of
/// zones(i).second, no cell taken twice.
template <class Zones>
void addRobotsBetween(Random& rng, Scenario& s, int robots, Zones zones, std::vector<Point>& used) {
  for (int i = 0; i < robots; ++i) {
    const auto [from, to] = zones(i);
    const auto start = claim(rng, from, 1, used);
    const auto goal = claim(rng, to, 1, used);
    if (start.empty() || goal.empty()) return;  // that part of the map is full: fewer robots
    addRobots(s, start, goal);
  }
}

/// Rows 0, 2, ..., 2c - 2 are corridors joined by the first and the last column.
Sketch ring(int corridors, int width) {
  Sketch map(width, 2 * corridors - 1, '@');
  map.carve(0, 0, 0, map.height() - 1);
  map.carve(width - 1, 0, width - 1, map.height() - 1);
  for (int r = 0; r < corridors; ++r)
    map.carve(0, 2 * r, width - 1, 2 * r);
  return map;
}

/// Blocks up to `count` random free cells but `keep`, one at a time, each only if the free cells
/// stay connected, so every start and goal remains reachable.
void scatterObstacles(Random& rng, Sketch& map, int count, const std::vector<Point>& keep = {}) {
  for (int i = 0; i < count; ++i) {
    const std::vector<Point> free = without(map.freeCells(), keep);
    if (free.empty()) return;
    const Point p =
        free[static_cast<std::size_t>(rng.between(0, static_cast<int>(free.size()) - 1))];
    map.set(p.x, p.y, '@');
    const Grid grid = map.grid();
    const DistanceTable from(grid, grid.cellOf(map.freeCells().front()));
    for (const Point q : map.freeCells()) {
      if (!from.reachable(grid.cellOf(q))) {
        map.set(p.x, p.y, '.');
        break;
      }
    }
  }
}

Scenario corridorRingExample() {
  Scenario s = blankScenario("corridor-ring", 0, ring(3, 10).grid());
  addRobots(s, {{1, 0}, {8, 0}, {1, 2}, {8, 2}}, {{8, 0}, {1, 0}, {8, 2}, {1, 2}});
  s.robots[2].launch_tick = 6;
  s.robots[3].launch_tick = 8;
  return s;
}

Scenario corridorRing(std::uint64_t seed) {
  if (seed == 0) return corridorRingExample();
  Random rng(seed * 0x100 + 1);
  const int corridors = rng.between(3, 4);  // two would make a cycle, where no robot passes another
  const int width = rng.between(8, 14);
  const Sketch map = ring(corridors, width);
  Scenario s = blankScenario("corridor-ring", seed, map.grid());
  const int robots = rng.between(3, std::min(8, 2 * corridors + 1));
  std::vector<Point> used;
  // Corridor cells left and right of the middle: robots of a pair cross the middle head-on.
  auto zone = [&](int row, bool left) {
    std::vector<Point> cells;
    for (int x = left ? 1 : width / 2; x <= (left ? width / 2 - 1 : width - 2); ++x)
      cells.push_back({x, row});
    return cells;
  };
  addRobotsBetween(
      rng, s, robots,
      [&](int i) {
        const int row = 2 * rng.between(0, corridors - 1);
        // The odd robot out goes to another corridor.
        const int goal_row = i + 1 == robots && robots % 2 == 1
                                 ? 2 * ((row / 2 + rng.between(1, corridors - 1)) % corridors)
                                 : row;
        return std::pair(zone(row, i % 2 == 0), zone(goal_row, i % 2 != 0));
      },
      used);
  const int late = rng.between(0, 2);
  for (int i = 0; i < late && s.robots.size() > 2; ++i)
    s.robots[static_cast<std::size_t>(rng.between(0, static_cast<int>(s.robots.size()) - 1))]
        .launch_tick = rng.between(3, 12);
  return s;
}

Scenario deadEnds(std::uint64_t seed) {
  Random rng(seed * 0x100 + 2);
  const int width = rng.between(8, 16);
  const int depth = rng.between(1, 3);
  Sketch map(width, 2 * depth + 1, '@');
  map.carve(0, depth, width - 1, depth);
  std::vector<Point> tips;
  std::vector<Point> stub_cells{{0, depth}, {width - 1, depth}};  // the corridor's own ends
  for (int x = 1; x < width - 1; x += 2) {
    for (const int dir : {-1, 1}) {
      if (!rng.chance(60)) continue;
      const int length = rng.between(1, depth);
      map.carve(x, depth + dir, x, depth + dir * length);
      for (int d = 1; d <= length; ++d)
        stub_cells.push_back({x, depth + dir * d});
      tips.push_back({x, depth + dir * length});
    }
  }
  if (tips.size() < 2) {  // too few stubs drawn: one up and one down at the first column
    map.carve(1, 0, 1, 2 * depth);
    tips = {{1, 0}, {1, 2 * depth}};
    for (int y = 0; y <= 2 * depth; ++y)
      if (y != depth) stub_cells.push_back({1, y});
  }
  Scenario s = blankScenario("dead-ends", seed, map.grid());
  const int robots = rng.between(2, std::min(6, static_cast<int>(tips.size())));
  std::vector<Point> used;
  const auto starts = claim(rng, tips, static_cast<std::size_t>(robots), used);
  const auto goals = claim(rng, stub_cells, starts.size(), used);
  addRobots(s, std::vector<Point>(starts.begin(), starts.begin() + goals.size()), goals);
  return s;
}

Scenario doors(std::uint64_t seed) {
  Random rng(seed * 0x100 + 3);
  const int width = rng.between(9, 16);
  const int height = rng.between(5, 10);
  Sketch map(width, height, '.');
  std::vector<int> walls;
  if (width >= 13 && rng.chance(50)) {
    walls.push_back(rng.between(3, width / 2 - 1));
    walls.push_back(rng.between(walls[0] + 3, width - 4));
  } else {
    walls.push_back(rng.between(width / 2 - 1, width / 2 + 1));
  }
  std::vector<Point> doorways;  // a door and the cells either side: never blocked
  for (const int x : walls) {
    for (int y = 0; y < height; ++y)
      map.set(x, y, '@');
    const int doors = rng.chance(75) ? 1 : 2;
    for (const int y : rng.pick(std::vector<int>{0, 1, 2, 3, 4}, static_cast<std::size_t>(doors))) {
      const int row = y * (height - 1) / 4;
      map.set(x, row, '.');
      doorways.insert(doorways.end(), {{x - 1, row}, {x, row}, {x + 1, row}});
    }
  }
  scatterObstacles(rng, map, rng.between(0, width * height / 12), doorways);
  Scenario s = blankScenario("doors", seed, map.grid());
  std::vector<Point> left;
  std::vector<Point> right;
  for (const Point p : map.freeCells()) {
    if (p.x < walls.front()) left.push_back(p);
    if (p.x > walls.back()) right.push_back(p);
  }
  const int robots = rng.between(4, 8);
  std::vector<Point> used;
  addRobotsBetween(
      rng, s, robots,
      [&](int i) { return i % 2 == 0 ? std::pair(left, right) : std::pair(right, left); }, used);
  return s;
}

Scenario warehouseAisles(std::uint64_t seed) {
  Random rng(seed * 0x100 + 4);
  const int aisles = rng.between(4, 7);
  const int width = 2 * aisles + 1;
  const int height = rng.between(6, 12);
  Sketch map(width, height, '@');
  map.carve(0, 0, width - 1, 0);
  map.carve(0, height - 1, width - 1, height - 1);
  if (height >= 9 && rng.chance(50)) map.carve(0, height / 2, width - 1, height / 2);
  std::vector<Point> ends;
  std::vector<Point> inside;
  for (int i = 0; i < aisles; ++i) {
    const int x = 2 * i + 1;
    map.carve(x, 1, x, height - 2);
    ends.insert(ends.end(), {{x, 1}, {x, height - 2}});
    for (int y = 2; y < height - 2; ++y)
      if (map.isFree(x, y) && !map.isFree(x - 1, y)) inside.push_back({x, y});
  }
  Scenario s = blankScenario("warehouse-aisles", seed, map.grid());
  const auto robots = static_cast<std::size_t>(rng.between(3, std::min(8, aisles + 2)));
  std::vector<Point> used;
  const auto starts = claim(rng, ends, robots, used);
  // Goals at aisle ends where they are left, else inside the aisles: a robot parked there
  // stands in the way of whoever needs that aisle.
  auto goals = claim(rng, ends, robots, used);
  const auto more = claim(rng, inside, robots - goals.size(), used);
  goals.insert(goals.end(), more.begin(), more.end());
  rng.shuffle(goals);
  addRobots(s, starts, goals);
  return s;
}

Scenario headOnSwap(std::uint64_t seed) {
  Random rng(seed * 0x100 + 5);
  const int length = rng.between(7, 15);
  const int depth = rng.between(1, 2);
  Sketch map(length, 2 * depth + 1, '@');
  map.carve(0, depth, length - 1, depth);
  std::vector<int> columns;
  for (int x = 2; x <= length - 3; x += 2)
    columns.push_back(x + rng.between(0, 1) * (x + 1 <= length - 3 ? 1 : 0));
  for (const int x : rng.pick(columns, static_cast<std::size_t>(rng.between(1, 2)))) {
    const int dir = rng.chance(50) ? 1 : -1;
    map.carve(x, depth + dir, x, depth + dir * rng.between(1, depth));
  }
  Scenario s = blankScenario("head-on-swap", seed, map.grid());
  const int robots = rng.between(2, 4);
  const int from_left = (robots + rng.between(0, 1)) / 2;
  const bool reversed = rng.chance(30);  // a group must also change its order
  std::vector<Point> starts;
  std::vector<Point> goals;
  for (int i = 0; i < robots; ++i) {
    const bool left = i < from_left;
    const int j = left ? i : i - from_left;
    const int group = left ? from_left : robots - from_left;
    const int rank = reversed ? group - 1 - j : j;
    starts.push_back({left ? j : length - 1 - j, depth});
    goals.push_back({left ? length - group + rank : group - 1 - rank, depth});
  }
  addRobots(s, starts, goals);
  return s;
}

Scenario lateJoiners(std::uint64_t seed) {
  Random rng(seed * 0x100 + 6);
  Sketch map(rng.between(8, 12), rng.between(5, 8), '.');
  scatterObstacles(rng, map, map.width() * map.height() * 15 / 100);
  Scenario s = blankScenario("late-joiners", seed, map.grid());
  const auto robots = static_cast<std::size_t>(rng.between(3, 6));
  std::vector<Point> used;
  const auto starts = claim(rng, map.freeCells(), robots, used);
  const auto goals = claim(rng, map.freeCells(), robots, used);
  addRobots(s, starts, goals);
  const int late = rng.between(1, std::max(1, static_cast<int>(robots) / 2));
  // The last robots are the late ones; robot 1 is always on time.
  for (int i = 0; i < late; ++i)
    s.robots[robots - 1 - static_cast<std::size_t>(i)].launch_tick = rng.between(3, 15);
  if (seed % 3 == 0) s.robots.back().start = s.robots.front().goal;  // it enters onto a goal
  return s;
}

Scenario releasedTasks(std::uint64_t seed) {
  Random rng(seed * 0x100 + 7);
  const int corridors = rng.between(3, 4);
  const int width = rng.between(8, 14);
  const Sketch map = ring(corridors, width);
  Scenario s = blankScenario("released-tasks", seed, map.grid());
  std::vector<Point> corridor_ends;
  for (int r = 0; r < corridors; ++r)
    corridor_ends.insert(corridor_ends.end(), {{1, 2 * r}, {width - 2, 2 * r}});
  const auto robots = static_cast<std::size_t>(rng.between(3, std::min(6, 2 * corridors)));
  std::vector<Point> used;
  const auto parking = claim(rng, corridor_ends, robots, used);
  // Robots without a goal park at their start; the others drive there from elsewhere.
  const bool park_at_start = rng.chance(50);
  const auto starts = park_at_start ? parking : claim(rng, map.freeCells(), robots, used);
  addRobots(s, starts, parking);
  const int tasks = rng.between(6, 16);
  for (int t = 0; t < tasks; ++t) {
    TaskSpec task;
    task.id = static_cast<std::uint32_t>(t);
    const bool pickup = rng.chance(30);
    const auto cells = claim(rng, map.freeCells(), pickup ? 2 : 1, used);
    if (cells.size() < (pickup ? 2u : 1u)) break;  // no free cell left for more tasks
    if (pickup) task.pickup = cells[0];
    task.goal = cells.back();
    task.release_tick = rng.chance(40) ? 0 : rng.between(5, 60);
    s.tasks.push_back(task);
  }
  return s;
}

}  // namespace

const std::vector<CorpusFamily>& allFamilies() {
  static const std::vector<CorpusFamily> families = {
      CorpusFamily::CorridorRing,    CorpusFamily::DeadEnds,   CorpusFamily::Doors,
      CorpusFamily::WarehouseAisles, CorpusFamily::HeadOnSwap, CorpusFamily::LateJoiners,
      CorpusFamily::ReleasedTasks};
  return families;
}

const char* toString(CorpusFamily family) {
  return kNames[static_cast<std::size_t>(family)];
}

std::optional<CorpusFamily> parseFamily(std::string_view name) {
  for (const CorpusFamily f : allFamilies())
    if (name == toString(f)) return f;
  return std::nullopt;
}

Scenario generateHard(CorpusFamily family, std::uint64_t seed) {
  switch (family) {
    case CorpusFamily::CorridorRing:
      return corridorRing(seed);
    case CorpusFamily::DeadEnds:
      return deadEnds(seed);
    case CorpusFamily::Doors:
      return doors(seed);
    case CorpusFamily::WarehouseAisles:
      return warehouseAisles(seed);
    case CorpusFamily::HeadOnSwap:
      return headOnSwap(seed);
    case CorpusFamily::LateJoiners:
      return lateJoiners(seed);
    case CorpusFamily::ReleasedTasks:
      return releasedTasks(seed);
  }
  throw std::invalid_argument("generateHard: unknown family");
}

}  // namespace mrp::corpus
