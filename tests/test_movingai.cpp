// MovingAI .map / .scen readers: x is the column and y the row, and every malformed input gives
// one InputError line naming the file and the line.
#include "mrp/movingai.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <sstream>
#include <string>

#include "mrp/input_error.hpp"

namespace mrp {
namespace {

namespace fs = std::filesystem;

// Passes when f throws InputError whose one-line message contains every part.
::testing::AssertionResult failsWith(const std::function<void()>& f,
                                     std::initializer_list<std::string> parts) {
  std::string message;
  try {
    f();
    return ::testing::AssertionFailure() << "no InputError thrown";
  } catch (const InputError& e) {
    message = e.what();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "wrong exception type: " << e.what();
  }
  if (message.find('\n') != std::string::npos) {
    return ::testing::AssertionFailure() << "message is not one line: " << message;
  }
  for (const std::string& part : parts) {
    if (message.find(part) == std::string::npos) {
      return ::testing::AssertionFailure() << "message '" << message << "' lacks '" << part << "'";
    }
  }
  return ::testing::AssertionSuccess() << message;
}

// Each test gets its own directory, so tests never depend on the working directory or each other.
class MovingAiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("mrp-movingai-" + std::string(info->name()) + "-" +
            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()) + "-" +
            std::to_string(counter++));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }

  fs::path dir_;
};

// 5 wide, 3 high, deliberately not symmetric: (4, 0) is free but (0, 4) does not exist.
constexpr const char* kMap =
    "type octile\n"
    "height 3\n"
    "width 5\n"
    "map\n"
    "..@.G\n"
    ".@@.T\n"
    "S....\n";

TEST_F(MovingAiTest, LoadsMapWithColumnsAsX) {
  const Grid grid = loadMovingAiMap(write("a.map", kMap));
  EXPECT_EQ(grid.width(), 5);
  EXPECT_EQ(grid.height(), 3);
  EXPECT_TRUE(grid.passable(Point{4, 0}));   // 'G'
  EXPECT_FALSE(grid.passable(Point{2, 0}));  // '@'
  EXPECT_FALSE(grid.passable(Point{4, 1}));  // 'T'
  EXPECT_TRUE(grid.passable(Point{0, 2}));   // 'S'
  EXPECT_FALSE(grid.passable(Point{1, 1}));
  EXPECT_EQ(grid.passableCount(), 11);
}

TEST_F(MovingAiTest, AcceptsWindowsLineEndingsAndTrailingBlankLines) {
  std::string text = kMap;
  std::string crlf;
  for (char ch : text) {
    if (ch == '\n') crlf += '\r';
    crlf += ch;
  }
  const Grid grid = loadMovingAiMap(write("crlf.map", crlf + "\r\n\n"));
  EXPECT_EQ(grid.width(), 5);
  EXPECT_EQ(grid.height(), 3);
}

TEST_F(MovingAiTest, ParsesFromStreamNamingTheSource) {
  std::istringstream in(kMap);
  EXPECT_EQ(parseMovingAiMap(in, "mem").width(), 5);
  std::istringstream bad("type octile\nheight 3\nwidth 5\nmap\n.....\n");
  EXPECT_TRUE(failsWith([&] { parseMovingAiMap(bad, "mem.map"); }, {"mem.map:6:", "height 3"}));
}

TEST_F(MovingAiTest, MissingMapFile) {
  EXPECT_TRUE(failsWith([&] { loadMovingAiMap(dir_ / "absent.map"); }, {"absent.map"}));
}

TEST_F(MovingAiTest, WrongFirstLine) {
  const auto path = write("h.map", "height 3\nwidth 5\nmap\n.....\n");
  EXPECT_TRUE(failsWith([&] { loadMovingAiMap(path); }, {"h.map:1:", "type"}));
}

TEST_F(MovingAiTest, BadHeightValue) {
  const auto path = write("h.map", "type octile\nheight three\nwidth 5\nmap\n.....\n");
  EXPECT_TRUE(failsWith([&] { loadMovingAiMap(path); }, {"h.map:2:", "height"}));
}

TEST_F(MovingAiTest, ZeroWidth) {
  const auto path = write("h.map", "type octile\nheight 1\nwidth 0\nmap\n\n");
  EXPECT_TRUE(failsWith([&] { loadMovingAiMap(path); }, {"h.map:3:", "width"}));
}

TEST_F(MovingAiTest, MissingMapKeyword) {
  const auto path = write("h.map", "type octile\nheight 1\nwidth 5\n.....\n");
  EXPECT_TRUE(failsWith([&] { loadMovingAiMap(path); }, {"h.map:4:", "'map'"}));
}

TEST_F(MovingAiTest, TruncatedHeader) {
  const auto path = write("h.map", "type octile\nheight 1\n");
  EXPECT_TRUE(failsWith([&] { loadMovingAiMap(path); }, {"h.map:3:"}));
}

TEST_F(MovingAiTest, FewerRowsThanHeight) {
  const auto path = write("h.map", "type octile\nheight 3\nwidth 5\nmap\n.....\n.....\n");
  EXPECT_TRUE(failsWith([&] { loadMovingAiMap(path); }, {"h.map:7:", "height 3", "only 2 rows"}));
}

TEST_F(MovingAiTest, MoreRowsThanHeight) {
  const auto path = write("h.map", "type octile\nheight 1\nwidth 5\nmap\n.....\n.....\n");
  EXPECT_TRUE(failsWith([&] { loadMovingAiMap(path); }, {"h.map:6:", "height 1"}));
}

TEST_F(MovingAiTest, RaggedRow) {
  const auto path = write("r.map", "type octile\nheight 3\nwidth 5\nmap\n.....\n....\n.....\n");
  EXPECT_TRUE(failsWith([&] { loadMovingAiMap(path); }, {"r.map:6:", "width 5"}));
}

// Tab-separated lines: bucket map width height start_x start_y goal_x goal_y optimal_length.
std::string scenLine(int sx, int sy, int gx, int gy, int width = 5, int height = 3) {
  return "0\ta.map\t" + std::to_string(width) + "\t" + std::to_string(height) + "\t" +
         std::to_string(sx) + "\t" + std::to_string(sy) + "\t" + std::to_string(gx) + "\t" +
         std::to_string(gy) + "\t3.5\n";
}

TEST_F(MovingAiTest, LoadsFirstKAgentsWithColumnsAsX) {
  const Grid grid = loadMovingAiMap(write("a.map", kMap));
  // The third line would be out of bounds; it is beyond K and must not be read.
  const auto scen = write(
      "a.scen", "version 1\n" + scenLine(4, 0, 0, 2) + scenLine(3, 1, 0, 0) + scenLine(9, 9, 9, 9));
  const auto entries = loadMovingAiScen(scen, 2, grid);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].start, (Point{4, 0}));
  EXPECT_EQ(entries[0].goal, (Point{0, 2}));
  EXPECT_EQ(entries[0].map_file, "a.map");
  EXPECT_EQ(entries[0].line, 2);
  EXPECT_EQ(entries[1].start, (Point{3, 1}));
  EXPECT_EQ(entries[1].goal, (Point{0, 0}));
  EXPECT_EQ(entries[1].line, 3);
}

TEST_F(MovingAiTest, ScenSpaceSeparatedIsAccepted) {
  const Grid grid = loadMovingAiMap(write("a.map", kMap));
  const auto scen = write("a.scen", "version 1\n0 a.map 5 3 4 0 0 2 3.5\n");
  EXPECT_EQ(loadMovingAiScen(scen, 1, grid).at(0).start, (Point{4, 0}));
}

TEST_F(MovingAiTest, ScenWithTooFewAgents) {
  const Grid grid = loadMovingAiMap(write("a.map", kMap));
  const auto scen = write("few.scen", "version 1\n" + scenLine(4, 0, 0, 2));
  EXPECT_TRUE(failsWith([&] { loadMovingAiScen(scen, 3, grid); }, {"few.scen", "3", "only 1"}));
}

TEST_F(MovingAiTest, MissingScenFile) {
  const Grid grid = loadMovingAiMap(write("a.map", kMap));
  EXPECT_TRUE(failsWith([&] { loadMovingAiScen(dir_ / "none.scen", 1, grid); }, {"none.scen"}));
}

TEST_F(MovingAiTest, ScenWrongVersionLine) {
  const Grid grid = loadMovingAiMap(write("a.map", kMap));
  const auto scen = write("v.scen", "hello\n" + scenLine(4, 0, 0, 2));
  EXPECT_TRUE(failsWith([&] { loadMovingAiScen(scen, 1, grid); }, {"v.scen:1:", "version"}));
}

TEST_F(MovingAiTest, ScenMapSizeMismatch) {
  const Grid grid = loadMovingAiMap(write("a.map", kMap));
  // A transposed 3x5 map is the typical mix-up.
  const auto scen = write("s.scen", "version 1\n" + scenLine(0, 0, 0, 2, 3, 5));
  EXPECT_TRUE(failsWith([&] { loadMovingAiScen(scen, 1, grid); }, {"s.scen:2:", "3x5", "5x3"}));
}

TEST_F(MovingAiTest, ScenStartOutOfBounds) {
  const Grid grid = loadMovingAiMap(write("a.map", kMap));
  const auto scen = write("s.scen", "version 1\n" + scenLine(0, 0, 0, 2) + scenLine(0, 4, 0, 0));
  EXPECT_TRUE(
      failsWith([&] { loadMovingAiScen(scen, 2, grid); }, {"s.scen:3:", "start", "[0, 4]"}));
}

TEST_F(MovingAiTest, ScenGoalOnObstacle) {
  const Grid grid = loadMovingAiMap(write("a.map", kMap));
  const auto scen = write("s.scen", "version 1\n" + scenLine(0, 0, 2, 0));
  EXPECT_TRUE(
      failsWith([&] { loadMovingAiScen(scen, 1, grid); }, {"s.scen:2:", "goal", "obstacle"}));
}

TEST_F(MovingAiTest, ScenMalformedLine) {
  const Grid grid = loadMovingAiMap(write("a.map", kMap));
  const auto few = write("f.scen", "version 1\n0\ta.map\t5\t3\t0\t0\n");
  EXPECT_TRUE(failsWith([&] { loadMovingAiScen(few, 1, grid); }, {"f.scen:2:", "9 fields"}));
  const auto text = write("t.scen", "version 1\n0\ta.map\t5\t3\tx\t0\t0\t2\t1\n");
  EXPECT_TRUE(failsWith([&] { loadMovingAiScen(text, 1, grid); }, {"t.scen:2:", "start_x"}));
}

}  // namespace
}  // namespace mrp
