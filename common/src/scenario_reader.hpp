// Reading the scenario YAML (docs/scenario-format.md): values with their lines and key paths,
// and one-line errors "FILE:LINE: what is wrong". Internal to common/src/scenario*.cpp.
#pragma once

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "mrp/grid.hpp"
#include "mrp/input_error.hpp"

namespace mrp::scenario_yaml {

inline constexpr long long kIntMax = std::numeric_limits<int>::max();
inline constexpr long long kRobotIdMax = std::numeric_limits<RobotId>::max();
inline constexpr long long kMaxScenAgents = 1'000'000;
// Same bound as for .map files: planners keep per-cell arrays per robot.
inline constexpr long long kMaxCells = 1LL << 26;

inline std::string cellText(Point p) {
  return "[" + std::to_string(p.x) + ", " + std::to_string(p.y) + "]";
}

// A value in the document, with its 1-based line (0 if unknown) and its key path for messages,
// e.g. "robots[2].start".
struct Value {
  YAML::Node node;
  int line = 0;
  std::string path;
};

inline int lineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

inline std::string indexed(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  std::string where(int line) const {
    return line > 0 ? file_ + ":" + std::to_string(line) + ": " : file_ + ": ";
  }
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw InputError(where(line) + message);
  }
  [[noreturn]] void fail(const Value& v, const std::string& message) const {
    fail(v.line, v.path + ": " + message);
  }

  /// The entries of a mapping by key; an unknown or repeated key is an error at that key's line.
  std::map<std::string, Value> fields(const Value& v,
                                      std::initializer_list<std::string_view> allowed) const {
    if (!v.node.IsMap()) fail(v, "expected a mapping with keys " + join(allowed));
    std::map<std::string, Value> out;
    for (auto it = v.node.begin(); it != v.node.end(); ++it) {
      const int key_line = lineOf(it->first);
      if (!it->first.IsScalar()) fail(key_line, v.path + ": keys must be plain words");
      const std::string key = it->first.Scalar();
      const std::string path = v.path.empty() ? key : v.path + "." + key;
      bool known = false;
      for (std::string_view a : allowed)
        known = known || a == key;
      if (!known) {
        fail(key_line, "unknown key '" + path + "' (expected one of " + join(allowed) + ")");
      }
      // yaml-cpp keeps both entries of a repeated key; the user meant only one of them.
      if (out.count(key) != 0) {
        fail(key_line, "key '" + path + "' given twice (first at line " +
                           std::to_string(out[key].line) + ")");
      }
      // A null value's mark points at the next token; the key's line is the useful one.
      const int value_line = it->second.IsNull() ? key_line : lineOf(it->second);
      out[key] = Value{it->second, value_line, path};
    }
    return out;
  }

  /// The items of a sequence; a null value (key with nothing after it) is an empty list.
  std::vector<Value> list(const Value& v) const {
    std::vector<Value> items;
    if (v.node.IsNull()) return items;
    if (!v.node.IsSequence()) fail(v, "expected a list");
    for (std::size_t i = 0; i < v.node.size(); ++i) {
      const YAML::Node item = v.node[i];
      items.push_back(Value{item, item.IsNull() ? v.line : lineOf(item), indexed(v.path, i)});
    }
    return items;
  }

  long long integer(const Value& v, long long min, long long max) const {
    const std::string text = plainScalar(v, "an integer");
    long long value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec == std::errc::result_out_of_range) fail(v, "integer " + text + " is out of range");
    if (ec != std::errc() || end != text.data() + text.size()) {
      fail(v, "expected an integer, found '" + text + "'");
    }
    if (value < min || value > max) {
      const std::string range =
          min == 1 && max == kIntMax ? "a positive integer"
          : min == 0 && max == kIntMax
              ? "a non-negative integer"
              : "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
      fail(v, "must be " + range + ", found " + text);
    }
    return value;
  }

  std::uint64_t unsignedInteger(const Value& v) const {
    const std::string text = plainScalar(v, "a non-negative integer");
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) {
      fail(v, "expected a non-negative integer, found '" + text + "'");
    }
    return value;
  }

  double number(const Value& v) const {
    const std::string text = plainScalar(v, "a number");
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
      fail(v, "expected a number, found '" + text + "'");
    }
    return value;
  }

  bool boolean(const Value& v) const {
    const std::string text = plainScalar(v, "true or false");
    if (text == "true" || text == "True" || text == "TRUE") return true;
    if (text == "false" || text == "False" || text == "FALSE") return false;
    fail(v, "expected true or false, found '" + text + "'");
  }

  std::string string(const Value& v) const {
    if (!v.node.IsScalar()) fail(v, "expected a string");
    return v.node.Scalar();
  }

  /// A cell written [x, y]: x is the column, y the row.
  Point point(const Value& v) const {
    if (!v.node.IsSequence() || v.node.size() != 2) fail(v, "expected a cell [x, y]");
    const auto items = list(v);
    return {static_cast<int>(integer(items[0], 0, kIntMax)),
            static_cast<int>(integer(items[1], 0, kIntMax))};
  }

  /// A point that lies on a free cell of the grid.
  Point freeCell(const Value& v, const Grid& grid) const {
    const Point p = point(v);
    if (!grid.inBounds(p)) {
      fail(v, cellText(p) + " is outside the " + std::to_string(grid.width()) + "x" +
                  std::to_string(grid.height()) + " map");
    }
    if (!grid.passable(p)) fail(v, cellText(p) + " is on an obstacle");
    return p;
  }

  /// The value of a key that must be present in `entries`, parsed from the mapping `parent`.
  const Value& required(const std::map<std::string, Value>& entries, const Value& parent,
                        const std::string& key) const {
    const auto it = entries.find(key);
    if (it == entries.end()) {
      fail(parent.line,
           (parent.path.empty() ? "" : parent.path + ": ") + "missing key '" + key + "'");
    }
    return it->second;
  }

 private:
  // Numbers, booleans: quoted scalars are strings in YAML, so "200" is a type error too.
  std::string plainScalar(const Value& v, const std::string& expected) const {
    if (!v.node.IsScalar()) fail(v, "expected " + expected);
    if (v.node.Tag() == "!") {
      fail(v, "expected " + expected + ", found the string \"" + v.node.Scalar() + "\"");
    }
    return v.node.Scalar();
  }

  static std::string join(std::initializer_list<std::string_view> names) {
    std::string out;
    for (std::string_view n : names) {
      if (!out.empty()) out += ", ";
      out += n;
    }
    return out;
  }

  std::string file_;
};

inline const Value* find(const std::map<std::string, Value>& entries, const std::string& key) {
  const auto it = entries.find(key);
  return it == entries.end() ? nullptr : &it->second;
}

}  // namespace mrp::scenario_yaml
