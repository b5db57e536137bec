// The figures of a team run (docs/teams.md, "Figures"), from what its robots did: the executed
// paths, who died when, and what each robot said of itself at the end. One definition for the
// simulator (mrp-bench teams) and for runs with processes (mrp-run), so their figures compare.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "mrp/path.hpp"
#include "mrp/scenario.hpp"

namespace mrp::team {

/// What one robot of a team run left.
struct TeamTrace {
  RobotId id = 0;
  Path path;             // executed, one cell per tick from tick 0; a dead robot's body stays put
  int died_at = -1;      // the tick at whose start it died (-1: alive at the end)
  bool arrived = false;  // where it ends at the end (mrp::team::TeamMember::done)
  bool settled = false;  // beside its slot, which robots parked for good held or walled in
  int paced_ticks = 0;   // ticks it waited, leading, for members out of its view
};

struct TeamFigures {
  RobotId leader = 0;  // the scenario's
  std::size_t members = 0;
  /// The team's last move, when every live robot of it ends where it should; -1: not (or a
  /// member cut off).
  int arrival_tick = -1;
  std::size_t arrived = 0;  // live robots of the team where they end, at the end
  std::size_t alive = 0;
  /// Live robots whose goal the dead cut off for good (a dead robot in a corridor one wide).
  std::size_t cut_off = 0;
  std::size_t settled = 0;
  RobotId final_leader = 0;  // the first live robot of the line at the end
  /// follow_leader members, each tick until arrival, against the first live robot of their
  /// line and its heading: distance from the slot, in cells (Euclidean).
  double slot_error_mean = 0.0;
  double slot_error_max = 0.0;
  /// Members that at some tick saw no live robot of their team.
  std::size_t lost_sight = 0;
  int paced_ticks = 0;
};

/// The figures of every team of `s`, in its order, from the traces of the team robots run
/// (planning robots have none here); robots without a trace are left out.
std::vector<TeamFigures> teamFigures(const Scenario& s, const std::vector<TeamTrace>& traces);

/// Per trace, per tick: the cell-space point of its formation slot around the first live
/// robot of its line and that robot's heading (empty for leaders, follow_neighbours members,
/// and ticks it leads or is dead). Points may lie off the map or on walls.
std::vector<std::vector<std::optional<Point>>> slotTracks(const Scenario& s,
                                                          const std::vector<TeamTrace>& traces);

/// Every live robot of every team arrived, or is cut off by the dead.
bool everyoneArrived(const std::vector<TeamFigures>& figures);

/// One team's figures as a report line: its scenario fields and the figures.
nlohmann::json toJson(const Scenario& s, std::size_t team, const TeamFigures& f);

}  // namespace mrp::team
