#include "scenario_teams.hpp"

#include <algorithm>
#include <map>
#include <queue>
#include <set>
#include <stdexcept>

#include "mrp/team/formation.hpp"

namespace mrp::scenario_yaml {

namespace {

std::vector<std::pair<int, int>> readOffsets(const Reader& r, const Value& v, std::size_t members,
                                             int spacing, std::string& name) {
  if (v.node.IsScalar()) {
    name = r.string(v);
    team::FormationShape shape{};
    try {
      shape = team::formationShapeOf(name);
    } catch (const std::invalid_argument& e) {
      r.fail(v, e.what());
    }
    std::vector<std::pair<int, int>> out;
    for (const team::Offset& o : team::presetOffsets(shape, members, spacing))
      out.emplace_back(o.x(), o.y());
    return out;
  }
  name = "custom";
  std::vector<std::pair<int, int>> out;
  std::set<std::pair<int, int>> seen;
  for (const Value& item : r.list(v)) {
    const auto xy = r.list(item);
    if (xy.size() != 2) r.fail(item, "expected a slot [forward, left]");
    const std::pair<int, int> o{static_cast<int>(r.integer(xy[0], -64, 64)),
                                static_cast<int>(r.integer(xy[1], -64, 64))};
    if (o == std::pair<int, int>{0, 0}) r.fail(item, "a slot cannot be the leader's own cell");
    if (!seen.insert(o).second) r.fail(item, "two members cannot share a slot");
    out.push_back(o);
  }
  if (out.size() != members) {
    r.fail(v, "gives " + std::to_string(out.size()) + " slots for " + std::to_string(members) +
                  " members");
  }
  return out;
}

/// The direction of the leader's last leg, from `from` to its goal `to`.
team::Direction arrivalHeading(Point from, Point to) {
  const int dx = to.x - from.x;
  const int dy = to.y - from.y;
  if (std::abs(dx) >= std::abs(dy)) return dx >= 0 ? team::Direction::East : team::Direction::West;
  return dy < 0 ? team::Direction::North : team::Direction::South;
}

/// `want` if free and not in `taken`, else the nearest such cell to it (BFS from the leader's
/// goal when `want` is off the free map).
Point freeGoalNear(const Grid& grid, Point want, Point leader_goal, const std::set<Cell>& taken) {
  const Cell first = grid.passable(want) ? grid.cellOf(want) : grid.cellOf(leader_goal);
  std::set<Cell> visited{first};
  std::queue<Cell> open;
  open.push(first);
  while (!open.empty()) {
    const Cell c = open.front();
    open.pop();
    if (!taken.count(c)) return grid.pointOf(c);
    for (const Cell n : grid.neighbours(c))
      if (visited.insert(n).second) open.push(n);
  }
  return want;  // every reachable cell is taken: the goal check reports it
}

TeamSpec readTeam(const Reader& r, const Value& item, const Grid& grid,
                  const std::map<RobotId, std::size_t>& index, std::set<RobotId>& used) {
  const auto entries = r.fields(item, {"leader", "members", "route", "follow", "formation",
                                       "spacing", "sensor_range", "pace_ticks"});
  TeamSpec team;
  const auto robotId = [&](const Value& v) {
    const auto id = static_cast<RobotId>(r.integer(v, 0, std::numeric_limits<RobotId>::max()));
    if (!index.count(id)) r.fail(v, "no robot " + std::to_string(id) + " in 'robots'");
    if (!used.insert(id).second) r.fail(v, "robot " + std::to_string(id) + " is in two teams");
    return id;
  };
  team.leader = robotId(r.required(entries, item, "leader"));
  if (const Value* v = find(entries, "members"))
    for (const Value& m : r.list(*v))
      team.members.push_back(robotId(m));
  if (const Value* v = find(entries, "route"))
    for (const Value& p : r.list(*v))
      team.route.push_back(r.freeCell(p, grid));
  if (const Value* v = find(entries, "follow")) {
    const std::string f = r.string(*v);
    if (f != "leader" && f != "neighbours")
      r.fail(*v, "follow must be 'leader' or 'neighbours', not '" + f + "'");
    team.follow_neighbours = f == "neighbours";
  }
  if (const Value* v = find(entries, "spacing"))
    team.spacing = static_cast<int>(r.integer(*v, 1, 8));
  if (const Value* v = find(entries, "pace_ticks"))
    team.pace_ticks = static_cast<int>(r.integer(*v, 0, 1000));
  if (const Value* v = find(entries, "sensor_range")) {
    team.sensor_range = static_cast<int>(r.integer(*v, 2, 64));
  }
  if (const Value* v = find(entries, "formation")) {
    team.offsets = readOffsets(r, *v, team.members.size(), team.spacing, team.formation);
  } else {
    for (const team::Offset& o :
         team::presetOffsets(team::FormationShape::Wedge, team.members.size(), team.spacing))
      team.offsets.emplace_back(o.x(), o.y());
  }
  return team;
}

}  // namespace

std::vector<TeamSpec> readTeams(const Reader& r, const Value& v, const Grid& grid,
                                std::vector<RobotSpec>& robots, const std::vector<bool>& has_goal,
                                bool planners_may_park) {
  std::map<RobotId, std::size_t> index;
  for (std::size_t i = 0; i < robots.size(); ++i)
    index[robots[i].id] = i;
  std::set<RobotId> used;
  std::vector<TeamSpec> teams;
  std::vector<Value> items = r.list(v);
  for (const Value& item : items)
    teams.push_back(readTeam(r, item, grid, index, used));
  // A robot in no team plans its own way to its goal beside the teams. A robot off the map
  // has no view of the others (docs/teams.md, "Sharing the map with planning robots").
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (!used.count(robots[i].id) && !has_goal[i] && !planners_may_park)
      r.fail(v, "robot " + std::to_string(robots[i].id) + " is in no team and needs a goal");
    if (robots[i].launch_tick > 0)
      r.fail(v, "robot " + std::to_string(robots[i].id) + " joins late, which teams do not allow");
  }
  // Members without a goal end in their slots around the leader's goal.
  std::set<Cell> taken;
  for (std::size_t i = 0; i < robots.size(); ++i)
    if (has_goal[i]) taken.insert(grid.cellOf(robots[i].goal));
  for (std::size_t t = 0; t < teams.size(); ++t) {
    const TeamSpec& team = teams[t];
    const RobotSpec& leader = robots[index.at(team.leader)];
    if (!has_goal[index.at(team.leader)])
      r.fail(items[t], "the leader, robot " + std::to_string(team.leader) + ", needs a goal");
    const Point from = team.route.empty() ? leader.start : team.route.back();
    const team::Direction heading = arrivalHeading(from, leader.goal);
    for (std::size_t k = 0; k < team.members.size(); ++k) {
      const std::size_t i = index.at(team.members[k]);
      if (has_goal[i]) continue;
      const auto [f, l] = team.offsets[k];
      const Point slot = team::slotPoint(leader.goal, heading, team::Offset(f, l));
      robots[i].goal = freeGoalNear(grid, slot, leader.goal, taken);
      taken.insert(grid.cellOf(robots[i].goal));
    }
  }
  return teams;
}

}  // namespace mrp::scenario_yaml
