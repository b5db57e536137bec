#include "mrp/cbs_rectangle.hpp"

#include <algorithm>
#include <cstdlib>

namespace mrp::cbs {
namespace {

struct Oriented {
  int sx;
  int sy;
  Point to(Point p) const { return {sx * p.x, sy * p.y}; }
  Point from(Point p) const { return {sx * p.x, sy * p.y}; }  // the map is its own inverse
};

bool crosses(const Path& path, const std::vector<Constraint>& barrier) {
  for (const Constraint& c : barrier) {
    if (cellAt(path, c.t) == c.cell) return true;
  }
  return false;
}

}  // namespace

bool findRectangleConflict(const Grid& grid, const AgentConflict& vertex, Cell start_a, Cell goal_a,
                           const Path& path_a, Cell start_b, Cell goal_b, const Path& path_b,
                           AgentConflict& out) {
  if (vertex.kind != ConflictKind::Vertex) return false;
  struct Role {
    int agent;
    Cell start;
    Cell goal;
    const Path* path;
  };
  const Role roles[2] = {{vertex.a, start_a, goal_a, &path_a},
                         {vertex.b, start_b, goal_b, &path_b}};
  const Point conflict_point = grid.pointOf(vertex.cell);
  long best_area = -1;
  for (int pi = 0; pi < 2; ++pi) {
    const Role& p = roles[pi];      // crosses top to bottom
    const Role& q = roles[1 - pi];  // crosses left to right
    for (const int sx : {1, -1}) {
      for (const int sy : {1, -1}) {
        const Oriented o{sx, sy};
        const Point sp = o.to(grid.pointOf(p.start));
        const Point sq = o.to(grid.pointOf(q.start));
        const Point gp = o.to(grid.pointOf(p.goal));
        const Point gq = o.to(grid.pointOf(q.goal));
        const Point v = o.to(conflict_point);
        if (!(sq.x <= sp.x && sp.y <= sq.y && sp.x + sp.y == sq.x + sq.y)) continue;
        const int x0 = sp.x;
        const int y0 = sq.y;
        const int x1 = std::min(gp.x, gq.x);
        const int y1 = std::min(gp.y, gq.y);
        if (x1 < x0 || y1 < y0 || v.x < x0 || v.x > x1 || v.y < y0 || v.y > y1) continue;
        const long area = static_cast<long>(x1 - x0 + 1) * (y1 - y0 + 1);
        if (area <= best_area) continue;
        std::vector<Constraint> barrier_p;
        std::vector<Constraint> barrier_q;
        for (int x = x0; x <= x1; ++x) {
          const Point cell = o.from({x, y1});
          if (!grid.passable(cell)) continue;
          barrier_p.push_back(
              Constraint::vertex(p.agent, grid.cellOf(cell), (x - sp.x) + (y1 - sp.y)));
        }
        for (int y = y0; y <= y1; ++y) {
          const Point cell = o.from({x1, y});
          if (!grid.passable(cell)) continue;
          barrier_q.push_back(
              Constraint::vertex(q.agent, grid.cellOf(cell), (x1 - sq.x) + (y - sq.y)));
        }
        if (!crosses(*p.path, barrier_p) || !crosses(*q.path, barrier_q)) continue;
        best_area = area;
        out = vertex;
        out.kind = ConflictKind::Rectangle;
        out.first = std::move(barrier_p);
        out.second = std::move(barrier_q);
      }
    }
  }
  return best_area >= 0;
}

}  // namespace mrp::cbs
