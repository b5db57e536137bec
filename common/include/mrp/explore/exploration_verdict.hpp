// The verdict of an exploration run (docs/design.md section 11), the same in mrp-run and in the
// simulator: every surviving robot's own belief must be the true map on every cell it knows,
// and know every free cell the survivors can reach past the cells where they believe dead
// robots may be (they must not enter those, so what lies only behind them is not theirs).
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mrp/explore/belief_check.hpp"
#include "mrp/explore/belief_map.hpp"
#include "mrp/grid.hpp"
#include "mrp/instance.hpp"
#include "mrp/path.hpp"

namespace mrp::explore {

struct ExplorationEvidence {
  std::map<RobotId, BeliefMap> beliefs;  // the survivors', at the end
  std::vector<Cell> survivor_cells;      // where they ended
  std::vector<Cell> believed_dead;       // any survivor's dead cells
  /// Per cell the first tick any robot knew it (-1: never; addSummary() fills it): the verdict
  /// derives the exploration tick and the coverage per tick from it (none if it is empty).
  std::vector<int> known_since;
  int final_tick = 0;
  /// Redundancy and traffic, from the robots' summaries (addSummary): per robot the cells its
  /// own sensor saw, its moves into cells it had been in, its observation deltas and their bytes.
  std::vector<std::vector<std::uint8_t>> sensed;
  int repeated_visits = 0;
  std::int64_t observations = 0;
  std::int64_t observation_bytes = 0;
  /// Per robot the moves it made (addDistances).
  std::map<RobotId, int> distance;
};

struct SurvivorBelief {
  RobotId id = 0;
  int cells_known = 0;
  BeliefCheck check;
};

struct ExplorationVerdict {
  std::vector<Cell> reachable;
  std::vector<SurvivorBelief> survivors;
  int explored_tick = -1;
  std::vector<int> coverage;  // the fleet's known cells per tick from 0
  int cells_seen_by_several = 0;
  int repeated_visits = 0;
  std::int64_t observations = 0;
  std::int64_t observation_bytes = 0;
  std::map<RobotId, int> distance;  // moves per robot
  bool ok = false;                  // every survivor's belief correct and complete
  nlohmann::json toJson() const;
};

ExplorationVerdict judgeExploration(const Grid& truth, const ExplorationEvidence& evidence);

/// The console lines of a verdict (its toJson()) that mrp-run and mrp-sim print: reach,
/// beliefs (`ok`: the run's judgement), redundancy, traffic and distance.
std::string explorationConsoleLines(const nlohmann::json& verdict, bool ok);

/// Each robot's moves from its executed cells per tick (`ids[i]` walked `executed[i]`; kNoCell
/// off the map).
void addDistances(ExplorationEvidence& evidence, const std::vector<RobotId>& ids,
                  const std::vector<Path>& executed);

/// Per cell the earliest tick any of these robots' summaries knew it (-1: none did), for the
/// fog of war of the picture.
std::vector<int> revealedAt(const std::vector<nlohmann::json>& summaries, int width, int height);

/// Takes a robot's first-known ticks (the earliest of all robots' per cell), redundancy and
/// traffic counters from its summary (any robot, dead or not).
void addSummary(ExplorationEvidence& evidence, const nlohmann::json& summary, int width,
                int height);
/// Marks as rows of '0' and '1', `width` cells each (the `sensed` cells of a summary).
std::vector<std::string> markRows(const std::vector<std::uint8_t>& marks, int width);

/// A belief as text rows, top row first: '?' unknown, '.' free, '@' blocked (robots' summaries).
std::vector<std::string> beliefRows(const BeliefMap& belief);
/// The belief of `rows`; throws InputError for rows of the wrong size or characters.
BeliefMap beliefFromRows(const std::vector<std::string>& rows, int width, int height);

}  // namespace mrp::explore
