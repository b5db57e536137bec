// Conflicts between two agents' paths as CBS sees them, and how they are split.
#pragma once

#include <vector>

#include "mrp/cbs_constraints.hpp"
#include "mrp/path.hpp"

namespace mrp::cbs {

enum class ConflictKind : std::uint8_t { Vertex, Edge, Target, Rectangle, Corridor };
inline constexpr int kConflictKinds = 5;
const char* toString(ConflictKind k);

/// Cardinal: both children cost more; semi-cardinal: one does; non-cardinal: neither.
enum class Cardinality : std::uint8_t { Cardinal, SemiCardinal, NonCardinal, Unknown };

struct AgentConflict {
  ConflictKind kind = ConflictKind::Vertex;
  int a = 0;  // for Target, the agent that sits at its goal
  int b = 0;
  Cell cell = kNoCell;   // vertex/target cell; edge: a's origin
  Cell cell2 = kNoCell;  // edge: a's destination
  int t = 0;             // vertex/target: the tick; edge: the departure tick
  Cardinality cardinality = Cardinality::Unknown;
  /// Rectangle: some agent enters the rectangle after leaving its start (the generalised rule).
  bool inner_entry = false;
  /// Corridor: a pseudo-corridor (one edge), not a chain of degree-2 cells.
  bool pseudo_corridor = false;
  /// The constraints of the two children (filled when the conflict is chosen).
  std::vector<Constraint> first;
  std::vector<Constraint> second;
};

/// Appends every vertex, swap and target conflict between the paths of agents a and b (paths
/// start at tick 0 and stay at their last cell for ever).
void findConflicts(int a, int b, const Path& pa, const Path& pb, std::vector<AgentConflict>& out);

}  // namespace mrp::cbs
