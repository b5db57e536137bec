// Conflict classification and choice (ICBS with CBSH2-RTC's symmetry reasoning), shared by CBS
// and EECBS. A bounded-suboptimal path is not a shortest one, so its MDD says nothing about
// cardinality: such an agent counts as non-cardinal, and the reasoning that needs MDD
// singletons or shortest paths is not tried for it (as EECBS does).
#include <algorithm>
#include <tuple>

#include "cbs_search.hpp"
#include "mrp/cbs_corridor.hpp"
#include "mrp/cbs_rectangle.hpp"

namespace mrp::cbs {

const Mdd& Search::mdd(HlNode& n, int agent) {
  auto& slot = n.mdds[static_cast<std::size_t>(agent)];
  if (!slot) {
    const AgentInfo& info = agents_[static_cast<std::size_t>(agent)];
    slot = std::make_shared<const Mdd>(grid_, *info.h, info.start, table(n, agent),
                                       pathCost(*n.paths[static_cast<std::size_t>(agent)]));
  }
  return *slot;
}

bool Search::optimalPath(const HlNode& n, int agent) const {
  const auto i = static_cast<std::size_t>(agent);
  return !bounded() || pathCost(*n.paths[i]) == n.lbs[i];
}

const DistanceTable& Search::fromStart(int agent) {
  const DistanceTable*& slot = from_start_[static_cast<std::size_t>(agent)];
  if (slot == nullptr) slot = &distances_.get(agents_[static_cast<std::size_t>(agent)].start);
  return *slot;
}

std::pair<bool, bool> Search::barriersRaiseCost(HlNode& n, const AgentConflict& c) {
  const int a = c.first.front().agent;
  const int b = c.second.front().agent;
  return {optimalPath(n, a) && mdd(n, a).everyPathMeets(grid_, c.first),
          optimalPath(n, b) && mdd(n, b).everyPathMeets(grid_, c.second)};
}

void Search::classify(HlNode& n, AgentConflict& c) {
  if (c.cardinality != Cardinality::Unknown) return;
  if (c.kind == ConflictKind::Corridor) {  // an agent's constraints changed: look again
    c.kind = c.cell2 == kNoCell ? ConflictKind::Vertex : ConflictKind::Edge;
    c.first.clear();
    c.second.clear();
    c.pseudo_corridor = false;
  }
  const bool opt_a = optimalPath(n, c.a);
  const bool opt_b = optimalPath(n, c.b);
  bool card_a = false;
  bool card_b = false;
  switch (c.kind) {
    case ConflictKind::Vertex:
      card_a = opt_a && mdd(n, c.a).singleton(c.t, c.cell);
      card_b = opt_b && mdd(n, c.b).singleton(c.t, c.cell);
      break;
    case ConflictKind::Edge:
      card_a =
          opt_a && mdd(n, c.a).singleton(c.t, c.cell) && mdd(n, c.a).singleton(c.t + 1, c.cell2);
      card_b =
          opt_b && mdd(n, c.b).singleton(c.t, c.cell2) && mdd(n, c.b).singleton(c.t + 1, c.cell);
      break;
    case ConflictKind::Target: {
      // a sits at its goal: keeping it off there at t >= its arrival lengthens its path.
      card_a = opt_a;
      if (opt_b) {
        const Mdd& mb = mdd(n, c.b);
        card_b = c.t <= mb.cost() && mb.singleton(c.t, c.cell);
      }
      break;
    }
    case ConflictKind::Rectangle:
      std::tie(card_a, card_b) = barriersRaiseCost(n, c);
      if (!card_a && !card_b) {  // both barriers can be slipped past now: back to the vertex
        c.kind = ConflictKind::Vertex;
        c.first.clear();
        c.second.clear();
        c.inner_entry = false;
        classify(n, c);
        return;
      }
      break;
    case ConflictKind::Corridor:
      break;
  }
  c.cardinality = card_a && card_b   ? Cardinality::Cardinal
                  : card_a || card_b ? Cardinality::SemiCardinal
                                     : Cardinality::NonCardinal;
  if (options_.corridor_reasoning && toCorridor(n, c)) return;
  if (c.kind == ConflictKind::Vertex && c.cardinality != Cardinality::Cardinal &&
      options_.rectangle_reasoning && opt_a && opt_b) {
    // One rectangle split resolves all the symmetric vertex conflicts inside it.
    AgentConflict rectangle = c;
    if (toRectangle(n, rectangle) && rectangle.cardinality <= c.cardinality)
      c = std::move(rectangle);
  }
}

bool Search::toCorridor(HlNode& n, AgentConflict& c) {
  if (c.kind != ConflictKind::Vertex && c.kind != ConflictKind::Edge) return false;
  const auto ia = static_cast<std::size_t>(c.a);
  const auto ib = static_cast<std::size_t>(c.b);
  const bool chain = mayBeCorridorConflict(grid_, c);
  const bool pseudo = pseudoCorridorWorthIt(n, c);
  if (!chain && !pseudo) return false;
  const ConstraintTable ta = table(n, c.a);
  const ConstraintTable tb = table(n, c.b);
  const CorridorAgent a{c.a, agents_[ia].start, n.paths[ia].get(), &ta};
  const CorridorAgent b{c.b, agents_[ib].start, n.paths[ib].get(), &tb};
  AgentConflict found;
  if (!(chain && findCorridorConflict(grid_, c, distances_, a, b, found)) &&
      !(pseudo && findPseudoCorridorConflict(grid_, c, distances_, a, b, found))) {
    return false;
  }
  found.cardinality = c.cardinality;  // as CBSH2-RTC: the conflict's own
  c = std::move(found);
  return true;
}

bool Search::pseudoCorridorWorthIt(HlNode& n, const AgentConflict& c) {
  Cell exit_a = kNoCell;
  Cell exit_b = kNoCell;
  const auto ia = static_cast<std::size_t>(c.a);
  const auto ib = static_cast<std::size_t>(c.b);
  if (!optimalPath(n, c.a) || !optimalPath(n, c.b)) return false;
  if (!pseudoCorridorPassage(*n.paths[ia], *n.paths[ib], c, exit_a, exit_b)) return false;
  // Only where both agents' every optimal path makes this very pass (CBSH2-RTC's filter).
  const int first = c.kind == ConflictKind::Vertex ? c.t - 1 : c.t;
  for (const int agent : {c.a, c.b}) {
    const Mdd& m = mdd(n, agent);
    const Path& p = *n.paths[static_cast<std::size_t>(agent)];
    for (int t = first; t <= c.t + 1; ++t) {
      if (!m.singleton(t, cellAt(p, t))) return false;
    }
  }
  return true;
}

bool Search::toRectangle(HlNode& n, AgentConflict& c) {
  const auto ia = static_cast<std::size_t>(c.a);
  const auto ib = static_cast<std::size_t>(c.b);
  if (!optimalPath(n, c.a) || !optimalPath(n, c.b)) return false;
  AgentConflict rectangle;
  if (!findRectangleConflict(grid_, c, {c.a, n.paths[ia].get(), &fromStart(c.a), &mdd(n, c.a)},
                             {c.b, n.paths[ib].get(), &fromStart(c.b), &mdd(n, c.b)}, rectangle)) {
    return false;
  }
  // A barrier that some optimal path slips past (a hole, or a route around the rectangle) does
  // not raise that agent's cost; if neither does, the split only multiplies the nodes.
  const auto [raise_first, raise_second] = barriersRaiseCost(n, rectangle);
  if (!raise_first && !raise_second) return false;
  rectangle.cardinality =
      raise_first && raise_second ? Cardinality::Cardinal : Cardinality::SemiCardinal;
  c = std::move(rectangle);
  return true;
}

AgentConflict& Search::choose(HlNode& n) {
  // Cardinal first; among equals the symmetry-breaking kinds, whose one split replaces many
  // (target, corridor, rectangle, then the rest: CBSH2-RTC's order), then the earliest.
  auto kindRank = [](ConflictKind k) {
    switch (k) {
      case ConflictKind::Target:
        return 0;
      case ConflictKind::Corridor:
        return 1;
      case ConflictKind::Rectangle:
        return 2;
      default:
        return 3;
    }
  };
  auto rank = [&](const AgentConflict& c) {
    return std::make_tuple(static_cast<int>(c.cardinality), kindRank(c.kind), c.t, c.a, c.b);
  };
  AgentConflict* best = &n.conflicts.front();
  for (AgentConflict& c : n.conflicts) {
    if (options_.prioritize_conflicts) classify(n, c);
    if (rank(c) < rank(*best)) best = &c;
  }
  return *best;
}

void Search::split(AgentConflict& c) const {
  const auto set = [&c](const Constraint& first, const Constraint& second) {
    c.first = {first};
    c.second = {second};
  };
  switch (c.kind) {
    case ConflictKind::Vertex:
      if (options_.disjoint_splitting) {
        set(Constraint::positive(c.a, c.cell, c.t), Constraint::vertex(c.a, c.cell, c.t));
      } else {
        set(Constraint::vertex(c.a, c.cell, c.t), Constraint::vertex(c.b, c.cell, c.t));
      }
      break;
    case ConflictKind::Edge:
      set(Constraint::edge(c.a, c.cell, c.cell2, c.t), Constraint::edge(c.b, c.cell2, c.cell, c.t));
      break;
    case ConflictKind::Target:
      if (options_.target_reasoning) {
        // Either a reaches its goal for good after t, or by t and then nobody else enters it.
        set(Constraint::lengthAtLeast(c.a, c.cell, c.t + 1),
            Constraint::lengthAtMost(c.a, c.cell, c.t));
      } else {
        set(Constraint::vertex(c.a, c.cell, c.t), Constraint::vertex(c.b, c.cell, c.t));
      }
      break;
    case ConflictKind::Rectangle:
    case ConflictKind::Corridor:
      break;  // constraints were set when the conflict was built
  }
}

AgentConflict Search::chooseAndSplit(HlNode& n) {
  AgentConflict conflict = choose(n);
  split(conflict);
  if (!options_.prioritize_conflicts) {  // with ICBS, classify() has tried these already
    const bool corridor = options_.corridor_reasoning && toCorridor(n, conflict);
    if (!corridor && options_.rectangle_reasoning && conflict.kind == ConflictKind::Vertex)
      toRectangle(n, conflict);
  }
  ++stats_.conflicts_split[static_cast<std::size_t>(conflict.kind)];
  if (conflict.cardinality == Cardinality::Cardinal) ++stats_.cardinal_splits;
  if (conflict.inner_entry) ++stats_.inner_rectangle_splits;
  if (conflict.pseudo_corridor) ++stats_.pseudo_corridor_splits;
  return conflict;
}

}  // namespace mrp::cbs
