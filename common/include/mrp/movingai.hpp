// MovingAI benchmark formats (Stern et al., SoCS 2019): `.map` grids and `.scen` agent lists.
#pragma once

#include <cstddef>
#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include "mrp/grid.hpp"
#include "mrp/input_error.hpp"

namespace mrp {

/// Reads a `.map` file (header `type`, `height H`, `width W`, `map`, then H rows of W chars).
/// Throws InputError "FILE:LINE: what is wrong" on a missing file, bad header or ragged rows.
Grid loadMovingAiMap(const std::filesystem::path& file);
/// Same, from a stream; `source` names it in error messages.
Grid parseMovingAiMap(std::istream& in, const std::string& source);
/// The `.map` text of a grid (type octile, as the benchmark files say; mrp moves 4-connected),
/// which parseMovingAiMap reads back as the same grid.
std::string movingAiMapText(const Grid& grid);

/// One agent line of a `.scen` file (x = column, y = row).
struct ScenEntry {
  int bucket = 0;
  std::string map_file;
  Point start;
  Point goal;
  int line = 0;  // 1-based line in the scen file
};

/// A `.scen` file with fewer agents than asked for (callers may name their own K in the message).
class ScenTooShortError : public InputError {
 public:
  using InputError::InputError;
};

/// The first `count` agents of a `.scen` file. Throws InputError if the file is missing or
/// malformed, if it holds fewer than `count` agents, or if an agent's start or goal is outside
/// `grid` or blocked in it.
std::vector<ScenEntry> loadMovingAiScen(const std::filesystem::path& file, std::size_t count,
                                        const Grid& grid);

}  // namespace mrp
