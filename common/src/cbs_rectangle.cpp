#include "mrp/cbs_rectangle.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>

namespace mrp::cbs {
namespace {

/// Reflects the map so that both agents of a candidate rectangle move right and down.
struct Oriented {
  int sx;
  int sy;
  Point to(Point p) const { return {sx * p.x, sy * p.y}; }
  Point from(Point p) const { return {sx * p.x, sy * p.y}; }  // the map is its own inverse
};

bool monotoneStep(Point from, Point to) {
  const int dx = to.x - from.x;
  const int dy = to.y - from.y;
  return (dx == 1 && dy == 0) || (dx == 0 && dy == 1);
}

/// A path as rectangle reasoning sees it in one orientation: the monotone run through the
/// conflict tick, and the ticks of that run that may serve as its entry.
struct Run {
  const RectangleAgent* agent;
  std::vector<Point> points;  // oriented, points[k] at tick k, up to the run's last tick
  int first_entry = 0;        // entries are the ticks [first_entry, last_entry]
  int last_entry = -1;
  Point exit() const { return points.back(); }  // the run's last cell
};

std::optional<Run> monotoneRun(const Grid& grid, const Oriented& o, const RectangleAgent& agent,
                               int t) {
  const Path& path = *agent.path;
  const int size = static_cast<int>(path.size());
  if (t >= size) return std::nullopt;
  Run run{&agent, {}, t, t};
  auto point = [&](int k) { return o.to(grid.pointOf(path[static_cast<std::size_t>(k)])); };
  while (run.first_entry > 0 && monotoneStep(point(run.first_entry - 1), point(run.first_entry)))
    --run.first_entry;
  int last = t;
  while (last + 1 < size && monotoneStep(point(last), point(last + 1)))
    ++last;
  // An entry must lie on a shortest path from the start (its tick equals its distance); the
  // ticks that do form a prefix of the path, since a path that falls behind never catches up.
  int shortest_until = 0;
  while (shortest_until + 1 <= t &&
         agent.from_start->at(path[static_cast<std::size_t>(shortest_until + 1)]) ==
             shortest_until + 1)
    ++shortest_until;
  // With the MDD, any tick of the run may be the entry (barrier() checks each cell).
  run.last_entry = agent.mdd != nullptr ? t : std::min(t, shortest_until);
  if (run.first_entry > run.last_entry) return std::nullopt;
  for (int k = 0; k <= last; ++k)
    run.points.push_back(point(k));
  return run;
}

/// Cells reachable from the start on shortest paths that avoid `entry`, up to distance max_d:
/// the cells of which `entry` is not a dominator in the shortest-path DAG.
std::vector<std::uint8_t> reachableAvoiding(const Grid& grid, const DistanceTable& from_start,
                                            Cell entry, int max_d) {
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(grid.size()), 0);
  std::vector<Cell> frontier{from_start.goal()};
  seen[static_cast<std::size_t>(from_start.goal())] = 1;
  while (!frontier.empty()) {
    const Cell u = frontier.back();
    frontier.pop_back();
    const int du = from_start.at(u);
    if (du >= max_d) continue;
    for (const Cell w : grid.neighbours(u)) {
      if (w == entry || seen[static_cast<std::size_t>(w)] || from_start.at(w) != du + 1) continue;
      seen[static_cast<std::size_t>(w)] = 1;
      frontier.push_back(w);
    }
  }
  return seen;
}

/// The barrier of one agent: `cells` (oriented) at the ticks a monotone run from the entry
/// reaches them, keeping only the cells every violating path must reach through the entry.
std::vector<Constraint> barrier(const Grid& grid, const Oriented& o, const Run& run, int entry_tick,
                                const std::vector<Point>& cells) {
  const DistanceTable& d = *run.agent->from_start;
  const Point e = run.points[static_cast<std::size_t>(entry_tick)];
  const Cell entry_cell = grid.cellOf(o.from(e));
  int max_t = 0;
  for (const Point c : cells)
    max_t = std::max(max_t, entry_tick + (c.x - e.x) + (c.y - e.y));
  std::vector<std::uint8_t> avoiding;
  if (entry_tick > 0) avoiding = reachableAvoiding(grid, d, entry_cell, max_t);
  const Mdd* mdd = run.agent->mdd;
  std::vector<std::vector<Cell>> mdd_avoiding;
  if (mdd != nullptr && entry_tick > 0)
    mdd_avoiding =
        mdd->reachableAvoiding(grid, entry_cell, entry_tick, std::min(max_t, mdd->cost()));
  std::vector<Constraint> out;
  for (const Point c : cells) {
    const Point map_point = o.from(c);
    if (!grid.passable(map_point)) continue;
    const Cell cell = grid.cellOf(map_point);
    const int t = entry_tick + (c.x - e.x) + (c.y - e.y);
    // Static: a shortest path to the cell (not a detour), through the entry.
    const bool by_distance =
        d.at(cell) == t && (entry_tick == 0 || !avoiding[static_cast<std::size_t>(cell)]);
    // MDD: a node of it that every MDD path reaches through the entry.
    const bool by_mdd =
        mdd != nullptr && t <= mdd->cost() && mdd->contains(t, cell) &&
        (entry_tick == 0 ||
         !std::binary_search(mdd_avoiding[static_cast<std::size_t>(t)].begin(),
                             mdd_avoiding[static_cast<std::size_t>(t)].end(), cell));
    if (by_distance || by_mdd) out.push_back(Constraint::vertex(run.agent->agent, cell, t));
  }
  return out;
}

bool crosses(const Path& path, const std::vector<Constraint>& barrier) {
  for (const Constraint& c : barrier) {
    if (cellAt(path, c.t) == c.cell) return true;
  }
  return false;
}

long area(int x0, int y0, int x1, int y1) {
  return static_cast<long>(x1 - x0 + 1) * static_cast<long>(y1 - y0 + 1);
}

}  // namespace

bool findRectangleConflict(const Grid& grid, const AgentConflict& vertex, const RectangleAgent& a,
                           const RectangleAgent& b, AgentConflict& out) {
  if (vertex.kind != ConflictKind::Vertex) return false;
  long best_area = -1;
  for (const int sx : {1, -1}) {
    for (const int sy : {1, -1}) {
      const Oriented o{sx, sy};
      std::optional<Run> runs[2] = {monotoneRun(grid, o, a, vertex.t),
                                    monotoneRun(grid, o, b, vertex.t)};
      if (!runs[0] || !runs[1]) continue;
      for (int pi = 0; pi < 2; ++pi) {
        const Run& p = *runs[pi];      // crosses top to bottom
        const Run& q = *runs[1 - pi];  // crosses left to right
        const int x1 = std::min(p.exit().x, q.exit().x);
        const int y1 = std::min(p.exit().y, q.exit().y);
        // The largest rectangle: for each entry of p, the earliest entry of q below its row
        // (later entries of q only shrink the rectangle), if q is still left of p.
        int best_kp = -1;
        int best_kq = -1;
        long local_best = best_area;
        for (int kp = p.first_entry; kp <= p.last_entry; ++kp) {
          const Point ep = p.points[static_cast<std::size_t>(kp)];
          int kq = q.first_entry;
          while (kq <= q.last_entry && q.points[static_cast<std::size_t>(kq)].y < ep.y)
            ++kq;
          if (kq > q.last_entry) continue;
          const Point eq = q.points[static_cast<std::size_t>(kq)];
          if (eq.x > ep.x || x1 < ep.x || y1 < eq.y) continue;
          const long candidate = area(ep.x, eq.y, x1, y1);
          if (candidate > local_best) {
            local_best = candidate;
            best_kp = kp;
            best_kq = kq;
          }
        }
        if (best_kp < 0) continue;
        const int x0 = p.points[static_cast<std::size_t>(best_kp)].x;
        const int y0 = q.points[static_cast<std::size_t>(best_kq)].y;
        std::vector<Point> bottom;
        for (int x = x0; x <= x1; ++x)
          bottom.push_back({x, y1});
        std::vector<Point> right;
        for (int y = y0; y <= y1; ++y)
          right.push_back({x1, y});
        std::vector<Constraint> barrier_p = barrier(grid, o, p, best_kp, bottom);
        std::vector<Constraint> barrier_q = barrier(grid, o, q, best_kq, right);
        if (!crosses(*p.agent->path, barrier_p) || !crosses(*q.agent->path, barrier_q)) continue;
        best_area = local_best;
        out = vertex;
        out.kind = ConflictKind::Rectangle;
        out.first = std::move(barrier_p);
        out.second = std::move(barrier_q);
        out.inner_entry = best_kp > 0 || best_kq > 0;
      }
    }
  }
  return best_area >= 0;
}

}  // namespace mrp::cbs
