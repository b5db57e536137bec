#include "mrp/cbs_conflicts.hpp"

#include <algorithm>

namespace mrp::cbs {

const char* toString(ConflictKind k) {
  switch (k) {
    case ConflictKind::Vertex:
      return "vertex";
    case ConflictKind::Edge:
      return "edge";
    case ConflictKind::Target:
      return "target";
    case ConflictKind::Rectangle:
      return "rectangle";
    case ConflictKind::Corridor:
      return "corridor";
  }
  return "?";
}

void findConflicts(int a, int b, const Path& pa, const Path& pb, std::vector<AgentConflict>& out) {
  const int la = static_cast<int>(pa.size()) - 1;  // a sits at pa.back() from tick la on
  const int lb = static_cast<int>(pb.size()) - 1;
  const int end = std::max(la, lb);
  for (int t = 0; t <= end; ++t) {
    const Cell ca = cellAt(pa, t);
    const Cell cb = cellAt(pb, t);
    if (ca == cb) {
      AgentConflict c;
      c.cell = ca;
      c.t = t;
      if (t >= la) {
        c.kind = ConflictKind::Target;
        c.a = a;
        c.b = b;
      } else if (t >= lb) {
        c.kind = ConflictKind::Target;
        c.a = b;
        c.b = a;
      } else {
        c.kind = ConflictKind::Vertex;
        c.a = a;
        c.b = b;
      }
      out.push_back(c);
      if (t >= la && t >= lb) return;  // both parked: the same conflict for ever
      continue;
    }
    if (t < end) {
      const Cell na = cellAt(pa, t + 1);
      const Cell nb = cellAt(pb, t + 1);
      if (na == cb && nb == ca) {
        AgentConflict c;
        c.kind = ConflictKind::Edge;
        c.a = a;
        c.b = b;
        c.cell = ca;
        c.cell2 = na;
        c.t = t;
        out.push_back(c);
      }
    }
  }
}

}  // namespace mrp::cbs
