// A corpus of small, hard instances for a decentralized fleet (issue 17): maps of about 8 x 5 to
// 16 x 16 cells and 2 to 8 robots, built so that prioritized planning and execution meet what
// it handles worst: one-cell corridors entered from both ends, dead ends, doors, parked robots
// at aisle ends, head-on swaps, robots that join late and tasks released over time.
// Prioritized planning is incomplete (Ma, Harabor, Stuckey, Li and Koenig, AAAI 2019, show
// instances that no priority order solves); mrp/corpus/solvability.hpp tells which instances a
// complete solver (CBS) solves, so a fleet can be judged on those. docs/corpus.md describes the
// families and how to generate them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mrp/scenario.hpp"

namespace mrp::corpus {

enum class CorpusFamily {
  /// Rings: three or four one-cell corridors joined at both ends (two would make a cycle, where
  /// no robot can pass another); robots meet head-on in them, some launched late. Seed 0 is
  /// issue 17's example (10 x 5, three corridors, four robots, two launched at ticks 6 and 8).
  CorridorRing,
  /// A one-cell corridor with dead-end stubs; robots start and end deep in the stubs.
  DeadEnds,
  /// Rooms split by walls with one-cell gaps; robots on either side swap rooms.
  Doors,
  /// Shelf rows and one-cell aisles between two cross aisles; starts and goals at aisle ends.
  WarehouseAisles,
  /// Robots at the two ends of a corridor with one or two bays swap ends.
  HeadOnSwap,
  /// Robots launched after the start (launch_tick > 0); in every third seed a late robot's
  /// start cell is an early robot's goal.
  LateJoiners,
  /// The task market on rings of three or four corridors: robots park at corridor ends, and
  /// tasks are released over time.
  ReleasedTasks,
};

/// Every family, in the order above.
const std::vector<CorpusFamily>& allFamilies();
/// "corridor-ring", "dead-ends", "doors", "warehouse-aisles", "head-on-swap", "late-joiners",
/// "released-tasks".
const char* toString(CorpusFamily family);
/// The family of that name, or nullopt.
std::optional<CorpusFamily> parseFamily(std::string_view name);

/// The instance of `family` for `seed`: the same scenario for the same pair on every platform
/// (its own generator, no std distributions). Named "<family>-<seed>", with the grid inline
/// (map_source "inline", no file), step_ms 200, the seed as the scenario's seed, and the
/// invariants the loader checks: starts and goals on free cells, distinct starts, distinct
/// goals, every goal and task cell reachable.
Scenario generateHard(CorpusFamily family, std::uint64_t seed);

}  // namespace mrp::corpus
