#include "mrp/rotation.hpp"

#include <algorithm>
#include <unordered_map>

namespace mrp {

namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

/// Each robot follows at most one other (the one in the cell it enters): a functional graph.
std::vector<std::size_t> followers(const std::vector<Cell>& from, const std::vector<Cell>& to) {
  const std::size_t n = from.size();
  std::unordered_map<Cell, std::size_t> at;
  at.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (from[i] != kNoCell) at[from[i]] = i;
  std::vector<std::size_t> follows(n, kNone);
  for (std::size_t i = 0; i < n; ++i) {
    if (to[i] == from[i] || to[i] == kNoCell) continue;
    if (const auto it = at.find(to[i]); it != at.end() && it->second != i) follows[i] = it->second;
  }
  return follows;
}

/// Calls `cycle(i)` for the first robot found on each cycle (walking from each robot not yet
/// visited); stops when it returns false.
template <class OnCycle>
void forEachCycle(const std::vector<std::size_t>& follows, OnCycle cycle) {
  std::vector<int> mark(follows.size(), 0);  // 0 unvisited, 1 on the current walk, 2 done
  for (std::size_t s = 0; s < follows.size(); ++s) {
    std::size_t i = s;
    while (i != kNone && mark[i] == 0) {
      mark[i] = 1;
      i = follows[i];
    }
    const bool found = i != kNone && mark[i] == 1;
    for (std::size_t k = s; k != kNone && mark[k] == 1; k = follows[k])
      mark[k] = 2;
    if (found && !cycle(i)) return;
  }
}

}  // namespace

bool hasRotation(const std::vector<Cell>& from, const std::vector<Cell>& to) {
  bool found = false;
  forEachCycle(followers(from, to), [&](std::size_t) {
    found = true;
    return false;  // one is enough
  });
  return found;
}

std::vector<std::size_t> rotatingRobots(const std::vector<Cell>& from,
                                        const std::vector<Cell>& to) {
  const std::vector<std::size_t> follows = followers(from, to);
  std::vector<std::size_t> out;
  forEachCycle(follows, [&](std::size_t first) {
    std::size_t i = first;
    do {
      out.push_back(i);
      i = follows[i];
    } while (i != first);
    return true;
  });
  std::sort(out.begin(), out.end());
  return out;
}

int firstRotation(const std::vector<Path>& paths) {
  std::size_t horizon = 0;
  for (const Path& p : paths)
    horizon = std::max(horizon, p.size());
  const auto cellAt = [](const Path& p, std::size_t t) {
    return p.empty() ? kNoCell : p[std::min(t, p.size() - 1)];
  };
  std::vector<Cell> from(paths.size()), to(paths.size());
  for (std::size_t t = 0; t + 1 < horizon; ++t) {
    for (std::size_t i = 0; i < paths.size(); ++i) {
      from[i] = cellAt(paths[i], t);
      to[i] = cellAt(paths[i], t + 1);
    }
    if (hasRotation(from, to)) return static_cast<int>(t);
  }
  return -1;
}

}  // namespace mrp
