// A picture of a plan or of executed trajectories: the map, each robot's path, start and goal,
// and (animated) robots moving one cell per tick.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mrp/grid.hpp"
#include "mrp/instance.hpp"
#include "mrp/path.hpp"

namespace mrp {

struct SvgOptions {
  std::string title;
  int tick_ms = 400;  // animation speed: wall-clock length of one tick
  bool animate = true;
  int max_width_px = 1600;
  /// Exploration's fog of war: per cell the tick the fleet first knew it (-1: never). Fogged
  /// cells clear at that tick (animated), and stay fogged if never known. Empty: no fog.
  std::vector<int> revealed_at;
  /// Per robot (index into the instance's agents): its colour's group, so that a team shares
  /// one colour. Empty: a colour per robot.
  std::vector<std::size_t> colour_group;
  /// Per robot: drawn with a dark ring (a team's leader). Empty: none.
  std::vector<bool> ringed;
  /// Per robot, per tick: where its formation slot is (a hollow dot in its colour, animated;
  /// nullopt: no slot then, the dot hidden). Empty: none drawn.
  std::vector<std::vector<std::optional<Point>>> slots;
};

/// paths[i] belongs to instance.agents[i]; an empty path draws only the start and goal.
std::string renderSvg(const Instance& instance, const std::vector<Path>& paths,
                      const SvgOptions& options = {});

}  // namespace mrp
