// Formation geometry (docs/teams.md, "Formations"): each member of a follow_leader team keeps a
// slot, an offset from its leader in the leader's frame (cells forward and to the left), which
// turns with the leader's heading. Where the slot is blocked or cut off from the leader (a
// narrow passage), the member falls in line on the leader's trail instead, and takes its slot
// again once the slot is open.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <string>
#include <vector>

#include "mrp/grid.hpp"
#include "mrp/team/local_rule.hpp"

namespace mrp::team {

/// An offset in the leader's frame: x cells forward, y cells to its left.
using Offset = Eigen::Vector2i;

/// The preset shapes; `Custom` takes the scenario's offsets.
enum class FormationShape { Line, Column, Wedge, Box, Custom };
FormationShape formationShapeOf(const std::string& name);  // throws std::invalid_argument
std::string toString(FormationShape shape);

/// The slots of `members` members of a preset shape, `spacing` cells apart: line abreast
/// (alternately left and right), column (behind), wedge (a V opening backwards), box (rows of
/// three behind the leader's row).
std::vector<Offset> presetOffsets(FormationShape shape, std::size_t members, int spacing);

/// The map vector of a unit move in `heading` (x right, y down).
Eigen::Vector2i headingVector(Direction heading);
/// The matrix whose columns are the leader's forward and left in map coordinates.
Eigen::Matrix2i frameOf(Direction heading);

/// The map point of `offset` from a leader at `leader` heading `heading` (may be off the map).
Point slotPoint(Point leader, Direction heading, const Offset& offset);

/// The cell a member aims for: its slot, if that is free and reachable from the leader within
/// a few more steps than the offset's length; else the cell `rank` x `spacing` steps back on
/// the leader's trail (`trail`: the leader's cells as the member saw them, newest last; the
/// oldest when the trail is shorter); kNoCell without a trail.
Cell slotTarget(const Grid& grid, Cell leader, Direction heading, const Offset& offset,
                const std::deque<Cell>& trail, std::size_t rank, int spacing);

}  // namespace mrp::team
