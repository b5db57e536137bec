// MovingAI `.map` and `.scen` readers. Every error is one line "FILE:LINE: what is wrong", so a
// user can jump to the offending line; the benchmark files are large and hand-edited copies of
// them are a common source of mistakes.
#include "mrp/movingai.hpp"

#include <charconv>
#include <cstdint>
#include <fstream>
#include <limits>
#include <string_view>
#include <system_error>

#include "mrp/input_error.hpp"

namespace mrp {
namespace {

// Cells are int32 and planners keep per-cell arrays per robot; this bounds memory on bad headers.
constexpr long long kMaxCells = 1LL << 26;

std::string at(const std::string& source, int line) {
  return source + ":" + std::to_string(line) + ": ";
}

std::string cellText(Point p) {
  return "[" + std::to_string(p.x) + ", " + std::to_string(p.y) + "]";
}

// getline that also drops the '\r' of files written on Windows.
bool readLine(std::istream& in, std::string& line) {
  if (!std::getline(in, line)) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

bool parseInt(std::string_view text, long long& value) {
  text = trim(text);
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

bool parseDouble(std::string_view text) {
  // Only checked for being a number: the optimal length is not used by mrp.
  text = trim(text);
  if (text.empty()) return false;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> fields;
  std::size_t begin = 0;
  while (true) {
    const auto end = line.find(sep, begin);
    fields.push_back(line.substr(begin, end == std::string_view::npos ? end : end - begin));
    if (end == std::string_view::npos) break;
    begin = end + 1;
  }
  return fields;
}

std::vector<std::string_view> splitWhitespace(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
      ++i;
    const std::size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t')
      ++i;
    if (i > begin) fields.push_back(line.substr(begin, i - begin));
  }
  return fields;
}

// Reads "KEYWORD N" with a positive N.
int headerNumber(const std::string& line, std::string_view keyword, const std::string& source,
                 int line_no) {
  const auto fields = splitWhitespace(line);
  long long value = 0;
  if (fields.size() != 2 || fields[0] != keyword || !parseInt(fields[1], value)) {
    throw InputError(at(source, line_no) + "expected '" + std::string(keyword) + " N', found '" +
                     line + "'");
  }
  if (value <= 0 || value > std::numeric_limits<int>::max()) {
    throw InputError(at(source, line_no) + std::string(keyword) +
                     " must be a positive integer, found " + std::to_string(value));
  }
  return static_cast<int>(value);
}

}  // namespace

Grid loadMovingAiMap(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open map file");
  return parseMovingAiMap(in, file.string());
}

Grid parseMovingAiMap(std::istream& in, const std::string& source) {
  std::string line;
  int line_no = 0;
  auto next = [&]() {
    if (!readLine(in, line)) {
      throw InputError(at(source, line_no + 1) + "unexpected end of file in the map header");
    }
    ++line_no;
  };

  next();
  if (splitWhitespace(line).empty() || splitWhitespace(line)[0] != "type") {
    throw InputError(at(source, line_no) +
                     "expected 'type ...' as the first line of a MovingAI map, found '" + line +
                     "'");
  }
  // The format puts height before width, but some tools write them the other way round.
  int height = -1;
  int width = -1;
  for (int i = 0; i < 2; ++i) {
    next();
    const auto fields = splitWhitespace(line);
    if (!fields.empty() && fields[0] == "height" && height < 0) {
      height = headerNumber(line, "height", source, line_no);
    } else if (!fields.empty() && fields[0] == "width" && width < 0) {
      width = headerNumber(line, "width", source, line_no);
    } else {
      throw InputError(at(source, line_no) + "expected '" + (height < 0 ? "height" : "width") +
                       " N', found '" + line + "'");
    }
  }
  if (static_cast<long long>(width) * height > kMaxCells) {
    throw InputError(at(source, line_no) + "map of " + std::to_string(width) + "x" +
                     std::to_string(height) + " cells is too large");
  }
  next();
  if (trim(line) != "map")
    throw InputError(at(source, line_no) + "expected 'map', found '" + line + "'");

  std::vector<std::uint8_t> passable;
  passable.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    if (!readLine(in, line)) {
      throw InputError(at(source, line_no + 1) + "the header says height " +
                       std::to_string(height) + " but the map has only " + std::to_string(y) +
                       " rows");
    }
    ++line_no;
    if (line.size() != static_cast<std::size_t>(width)) {
      throw InputError(at(source, line_no) + "row " + std::to_string(y) + " has " +
                       std::to_string(line.size()) + " characters, the header says width " +
                       std::to_string(width));
    }
    for (char ch : line)
      passable.push_back(Grid::isPassableChar(ch) ? 1 : 0);
  }
  // Trailing blank lines are harmless; another row means the header lies about the height.
  while (readLine(in, line)) {
    ++line_no;
    if (!trim(line).empty()) {
      throw InputError(at(source, line_no) + "more rows than the header's height " +
                       std::to_string(height));
    }
  }
  return Grid(width, height, std::move(passable));
}

std::vector<ScenEntry> loadMovingAiScen(const std::filesystem::path& file, std::size_t count,
                                        const Grid& grid) {
  const std::string source = file.string();
  std::ifstream in(file);
  if (!in) throw InputError(source + ": cannot open scen file");

  std::string line;
  int line_no = 0;
  if (!readLine(in, line)) throw InputError(source + ": empty scen file");
  ++line_no;
  {
    const auto fields = splitWhitespace(line);
    if (fields.size() != 2 || fields[0] != "version") {
      throw InputError(at(source, line_no) + "expected 'version 1', found '" + line + "'");
    }
  }

  std::vector<ScenEntry> entries;
  entries.reserve(count);
  while (entries.size() < count && readLine(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    // Fields are tab-separated; fall back to any whitespace for files re-saved by editors.
    auto fields = split(line, '\t');
    if (fields.size() != 9) fields = splitWhitespace(line);
    if (fields.size() != 9) {
      throw InputError(at(source, line_no) +
                       "expected 9 fields 'bucket map width height start_x start_y goal_x goal_y "
                       "optimal_length', found " +
                       std::to_string(fields.size()));
    }
    long long numbers[7] = {};
    const int number_fields[7] = {0, 2, 3, 4, 5, 6, 7};
    static const char* const kNames[7] = {"bucket",  "width",  "height", "start_x",
                                          "start_y", "goal_x", "goal_y"};
    for (int i = 0; i < 7; ++i) {
      if (!parseInt(fields[static_cast<std::size_t>(number_fields[i])], numbers[i]) ||
          numbers[i] < 0 || numbers[i] > std::numeric_limits<int>::max()) {
        throw InputError(at(source, line_no) + kNames[i] +
                         " must be a non-negative integer, found '" +
                         std::string(fields[static_cast<std::size_t>(number_fields[i])]) + "'");
      }
    }
    if (!parseDouble(fields[8])) {
      throw InputError(at(source, line_no) + "optimal_length must be a number, found '" +
                       std::string(fields[8]) + "'");
    }
    if (numbers[1] != grid.width() || numbers[2] != grid.height()) {
      throw InputError(at(source, line_no) + "the scen is for a " + std::to_string(numbers[1]) +
                       "x" + std::to_string(numbers[2]) + " map but the map is " +
                       std::to_string(grid.width()) + "x" + std::to_string(grid.height()));
    }
    ScenEntry entry;
    entry.bucket = static_cast<int>(numbers[0]);
    entry.map_file = std::string(trim(fields[1]));
    entry.start = {static_cast<int>(numbers[3]), static_cast<int>(numbers[4])};
    entry.goal = {static_cast<int>(numbers[5]), static_cast<int>(numbers[6])};
    entry.line = line_no;
    const std::string agent = "agent " + std::to_string(entries.size());
    for (const auto& [what, p] : {std::pair{"start", entry.start}, std::pair{"goal", entry.goal}}) {
      if (!grid.inBounds(p)) {
        throw InputError(at(source, line_no) + agent + ": " + what + " " + cellText(p) +
                         " is outside the " + std::to_string(grid.width()) + "x" +
                         std::to_string(grid.height()) + " map");
      }
      if (!grid.passable(p)) {
        throw InputError(at(source, line_no) + agent + ": " + what + " " + cellText(p) +
                         " is on an obstacle");
      }
    }
    entries.push_back(std::move(entry));
  }
  if (entries.size() < count) {
    throw ScenTooShortError(source + ": " + std::to_string(count) +
                            " agents asked for but the file holds only " +
                            std::to_string(entries.size()));
  }
  return entries;
}

std::string movingAiMapText(const Grid& grid) {
  std::string text = "type octile\nheight " + std::to_string(grid.height()) + "\nwidth " +
                     std::to_string(grid.width()) + "\nmap\n";
  for (const std::string& row : grid.toRows())
    text += row + "\n";
  return text;
}

}  // namespace mrp
