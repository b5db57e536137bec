#include "mrp/path.hpp"

namespace mrp {

int pathCost(const Path& path) {
  if (path.empty()) return 0;
  int last = static_cast<int>(path.size()) - 1;
  while (last > 0 && path[static_cast<std::size_t>(last - 1)] == path.back())
    --last;
  return last;
}

void trimTrailingWaits(Path& path) {
  path.resize(static_cast<std::size_t>(pathCost(path)) + (path.empty() ? 0 : 1));
}

bool visitsInOrder(const Path& path, std::size_t from, std::span<const Cell> cells) {
  std::size_t next = 0;
  for (std::size_t k = from; k < path.size() && next < cells.size(); ++k) {
    if (path[k] == cells[next]) ++next;
  }
  return next == cells.size();
}

}  // namespace mrp
