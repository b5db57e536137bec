// The executed-trajectory log each agent writes, one line per tick, flushed (docs/design.md
// section 4): the ground truth from which the runner checks collisions and costs.
#pragma once

#include <filesystem>
#include <vector>

#include "mrp/instance.hpp"
#include "mrp/path.hpp"

namespace mrp {

struct TrajectoryEntry {
  int tick = 0;
  Cell cell = kNoCell;  // kNoCell: not on the map yet (a late robot before it enters)
  std::uint32_t plan_version = 0;
  int step = 0;
};

struct TrajectoryLog {
  RobotId robot = 0;
  Cell start = kNoCell;
  Cell goal = kNoCell;
  std::vector<TrajectoryEntry> entries;  // increasing ticks
};

/// Throws InputError naming the file and line on a missing or malformed log.
TrajectoryLog readTrajectoryLog(const std::filesystem::path& file);

/// The robot's cell at every tick 0..horizon: kNoCell before its first entry, and the cell of
/// its last entry for every tick after it (a stalled or killed robot stays where it was).
Path executedPath(const TrajectoryLog& log, int horizon);

}  // namespace mrp
