#include "mrp/team/world_view.hpp"

#include <algorithm>
#include <iterator>

#include "mrp/distance_table.hpp"

namespace mrp::team {

namespace {

constexpr std::size_t kKeptReports = 64;  // per robot: far more than a report is ever late

}  // namespace

WorldView::WorldView(const Grid& grid, const std::map<RobotId, Cell>& starts,
                     std::set<RobotId> planners)
    : grid_(grid), planners_(std::move(planners)) {
  for (const auto& [id, cell] : starts)
    reports_[id][0] = cell;
}

void WorldView::report(RobotId id, int tick, Cell cell) {
  if (dead_.count(id) || !reports_.count(id) || !grid_.passable(cell)) return;
  std::map<int, Cell>& r = reports_[id];
  r[tick] = cell;
  while (r.size() > kKeptReports)
    r.erase(r.begin());
}

void WorldView::died(RobotId id, Cell cell) {
  dead_[id] = cell;
}

std::vector<Cell> WorldView::ball(Cell from, int steps) const {
  std::vector<Cell> out;
  for (const auto& [c, d] : cellsWithin(grid_, from, steps))
    out.push_back(c);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Cell> WorldView::cellsAt(RobotId id, int tick) const {
  if (const auto d = dead_.find(id); d != dead_.end()) return {d->second};
  const auto it = reports_.find(id);
  if (it == reports_.end()) return {};
  const std::map<int, Cell>& r = it->second;
  if (const auto at = r.find(tick); at != r.end()) return {at->second};
  // The reports on either side bound where it may be.
  const auto after = r.upper_bound(tick);
  std::vector<Cell> cells;
  if (after != r.begin()) {
    const auto before = std::prev(after);
    cells = ball(before->second, tick - before->first);
  }
  if (after != r.end()) {
    const std::vector<Cell> later = ball(after->second, after->first - tick);
    if (cells.empty()) return later;
    std::vector<Cell> both;
    std::set_intersection(cells.begin(), cells.end(), later.begin(), later.end(),
                          std::back_inserter(both));
    return both;
  }
  return cells;
}

std::vector<Body> WorldView::bodiesAt(int tick) const {
  std::vector<Body> out;
  for (const auto& [id, r] : reports_)
    out.push_back({id, cellsAt(id, tick), dead_.count(id) == 0, planners_.count(id) == 0});
  return out;
}

std::optional<Perception> WorldView::perceptionOf(RobotId observer, int tick, int range) const {
  const std::vector<Cell> own = cellsAt(observer, tick);
  if (own.size() != 1 || dead_.count(observer)) return std::nullopt;
  std::vector<Body> bodies = bodiesAt(tick);
  const auto self =
      std::find_if(bodies.begin(), bodies.end(), [&](const Body& b) { return b.id == observer; });
  std::iter_swap(bodies.begin(), self);  // perceive() looks from the first cell of its own body
  return perceive(grid_, bodies, 0, range, tick);
}

}  // namespace mrp::team
