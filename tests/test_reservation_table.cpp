#include <gtest/gtest.h>

#include <random>

#include "mrp/reservation_table.hpp"

namespace mrp {
namespace {

Grid openGrid(int w, int h) {
  return Grid(w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w * h), 1));
}

TEST(ReservationTable, MergesTouchingAndOverlappingIntervals) {
  const Grid grid = openGrid(3, 3);
  ReservationTable table(grid);
  table.reserveVertex(4, 5);
  table.reserveVertex(4, 7);
  EXPECT_EQ(table.reserved(4), (std::vector<Interval>{{5, 5}, {7, 7}}));
  table.reserveVertex(4, 6);
  EXPECT_EQ(table.reserved(4), (std::vector<Interval>{{5, 7}}));
  table.reserveVertexRange(4, 1, 2);
  table.reserveVertexRange(4, 10, 12);
  table.reserveVertexRange(4, 2, 10);
  EXPECT_EQ(table.reserved(4), (std::vector<Interval>{{1, 12}}));
  table.reserveForever(4, 20);
  table.reserveVertexRange(4, 25, 30);
  EXPECT_EQ(table.reserved(4), (std::vector<Interval>{{1, 12}, {20, kForever}}));
  EXPECT_FALSE(table.vertexFree(4, 1));
  EXPECT_FALSE(table.vertexFree(4, 12));
  EXPECT_TRUE(table.vertexFree(4, 13));
  EXPECT_TRUE(table.vertexFree(4, 0));
  EXPECT_FALSE(table.vertexFree(4, 1000000));
  EXPECT_TRUE(table.blockedForever(4));
  EXPECT_FALSE(table.freeFrom(4, 13));
}

TEST(ReservationTable, SafeIntervalsAreTheComplement) {
  const std::vector<Interval> reserved{{0, 2}, {5, 5}, {9, kForever}};
  EXPECT_GT(safeInterval(reserved, 0).lo, safeInterval(reserved, 0).hi);  // empty: taken at 0
  EXPECT_EQ(safeInterval(reserved, 1), (Interval{3, 4}));
  EXPECT_EQ(safeInterval(reserved, 2), (Interval{6, 8}));
  EXPECT_EQ(safeInterval(reserved, 3).lo, kForever);  // nothing after a forever reservation
  const std::vector<Interval> finite{{4, 6}};
  EXPECT_EQ(safeInterval(finite, 0), (Interval{0, 3}));
  EXPECT_EQ(safeInterval(finite, 1), (Interval{7, kForever}));
}

TEST(ReservationTable, PathReservesCellsMovesAndGoalForEver) {
  const Grid grid = openGrid(4, 1);
  ReservationTable table(grid);
  // 0 -> 1, wait, -> 2 starting at tick 3.
  table.reservePath({0, 1, 1, 2}, 3);
  EXPECT_FALSE(table.vertexFree(0, 3));
  EXPECT_TRUE(table.vertexFree(0, 4));
  EXPECT_FALSE(table.vertexFree(1, 4));
  EXPECT_FALSE(table.vertexFree(1, 5));
  EXPECT_TRUE(table.vertexFree(2, 5));
  EXPECT_FALSE(table.vertexFree(2, 6));
  EXPECT_FALSE(table.vertexFree(2, 1000));
  // The robot moves 0 -> 1 between ticks 3 and 4: nobody may move 1 -> 0 then.
  EXPECT_FALSE(table.moveFree(1, 0, 3));
  EXPECT_TRUE(table.moveFree(1, 0, 4));
  EXPECT_TRUE(table.moveFree(0, 1, 3));  // following is not a swap
  EXPECT_FALSE(table.moveFree(2, 1, 5));
  EXPECT_EQ(table.lastFiniteTick(), 6);
  table.releaseCell(2);
  EXPECT_TRUE(table.vertexFree(2, 1000));
  table.clear();
  EXPECT_TRUE(table.vertexFree(1, 4));
  EXPECT_TRUE(table.moveFree(1, 0, 3));
}

}  // namespace
}  // namespace mrp

namespace mrp {
namespace {

TEST(ReservationTable, APathReservedFromATickAnswersAsTheWholePathFromThen) {
  // Random walks with waits on a 4 x 4 grid: from `from` on, every vertex and move query gets
  // the same answer from the path reserved whole and from the part of it from `from` on.
  const Grid grid(4, 4, std::vector<std::uint8_t>(16, 1));
  std::mt19937 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    Path path{static_cast<Cell>(rng() % 16)};
    for (int k = 0; k < 12; ++k) {
      const auto next = grid.neighbours(path.back());
      path.push_back(rng() % 3 == 0 ? path.back() : next[rng() % next.size()]);
    }
    const int first = static_cast<int>(rng() % 6);
    const int from = static_cast<int>(rng() % 22) - 2;
    ReservationTable whole(grid);
    ReservationTable part(grid);
    whole.reservePath(path, first);
    part.reservePath(path, first, from);
    for (int t = std::max(from, 0); t < 25; ++t) {
      for (Cell c = 0; c < 16; ++c) {
        ASSERT_EQ(whole.vertexFree(c, t), part.vertexFree(c, t)) << trial << " " << c << " " << t;
        for (const Cell to : grid.neighbours(c))
          ASSERT_EQ(whole.moveFree(c, to, t), part.moveFree(c, to, t)) << trial;
      }
    }
  }
}

}  // namespace
}  // namespace mrp
