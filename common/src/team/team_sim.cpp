#include "mrp/team/team_sim.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <set>

#include "mrp/distance_table.hpp"
#include "mrp/team/member.hpp"
#include "mrp/team/world_model.hpp"
#include "mrp/validator.hpp"

namespace mrp::team {

namespace {

/// The scenario's teams, then a team of one for each robot in none.
std::vector<TeamSpec> allTeams(const Scenario& s) {
  std::vector<TeamSpec> teams = s.teams;
  for (const RobotSpec& r : s.robots) {
    if (s.teamOf(r.id) != nullptr) continue;
    TeamSpec solo;
    solo.leader = r.id;
    teams.push_back(solo);
  }
  return teams;
}

MemberSetup setupOf(const Scenario& s, const TeamSpec& team, RobotId id) {
  const Grid& g = s.grid;
  MemberSetup m;
  m.self = id;
  m.line.push_back(team.leader);
  m.line.insert(m.line.end(), team.members.begin(), team.members.end());
  for (const RobotId r : m.line)
    m.line_goals.push_back(g.cellOf(s.robots[static_cast<std::size_t>(s.indexOf(r))].goal));
  m.line_offsets.push_back(Offset(0, 0));
  for (const auto& [forward, left] : team.offsets)
    m.line_offsets.push_back(Offset(forward, left));
  for (const Point p : team.route)
    m.route.push_back(g.cellOf(p));
  m.route.push_back(g.cellOf(s.robots[static_cast<std::size_t>(s.indexOf(team.leader))].goal));
  m.goal = g.cellOf(s.robots[static_cast<std::size_t>(s.indexOf(id))].goal);
  const auto k = std::find(team.members.begin(), team.members.end(), id);
  if (k != team.members.end()) {
    const auto i = static_cast<std::size_t>(k - team.members.begin());
    m.offset = Offset(team.offsets[i].first, team.offsets[i].second);
    m.rank = i + 1;
  }
  m.follow_neighbours = team.follow_neighbours;
  m.spacing = team.spacing;
  m.sensor_range = team.sensor_range;
  return m;
}

int derivedTickLimit(const Scenario& s) {
  int longest = 0;
  for (const TeamSpec& t : allTeams(s)) {
    Point at = s.robots[static_cast<std::size_t>(s.indexOf(t.leader))].start;
    int length = 0;
    std::vector<Point> legs = t.route;
    legs.push_back(s.robots[static_cast<std::size_t>(s.indexOf(t.leader))].goal);
    for (const Point p : legs) {
      length += std::abs(p.x - at.x) + std::abs(p.y - at.y);
      at = p;
    }
    longest = std::max(longest, length);
  }
  return 200 + 8 * longest + 10 * static_cast<int>(s.robots.size());
}

struct Running {
  std::size_t index = 0;  // into the scenario's robots
  std::unique_ptr<TeamMember> member;
  std::size_t team = 0;
  Direction heading = Direction::East;
  bool lost_sight = false;
};

/// Per robot: alive, not where it ends, and its goal out of reach behind the dead for good.
std::vector<bool> cutOff(const Grid& g, const std::vector<Body>& bodies,
                         const std::vector<Running>& run) {
  std::vector<Cell> dead;
  for (const Body& b : bodies)
    if (!b.alive) dead.push_back(b.cells.front());
  std::vector<bool> out(bodies.size(), false);
  if (dead.empty()) return out;
  const Grid open = g.withBlocked(dead);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (!bodies[i].alive || run[i].member->done()) continue;
    out[i] = !DistanceTable(open, run[i].member->setup().goal).reachable(bodies[i].cells.front());
  }
  return out;
}

}  // namespace

TeamSimResult simulateTeams(const Scenario& s, const TeamSimOptions& options) {
  const Grid& g = s.grid;
  const std::vector<TeamSpec> teams = allTeams(s);
  TeamSimResult out;
  std::vector<Running> run;
  std::vector<Body> bodies;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotSpec& r = s.robots[i];
    if (!options.only.empty() &&
        std::find(options.only.begin(), options.only.end(), r.id) == options.only.end())
      continue;
    std::size_t t = 0;
    while (teams[t].leader != r.id && std::find(teams[t].members.begin(), teams[t].members.end(),
                                                r.id) == teams[t].members.end())
      ++t;
    Running x;
    x.index = i;
    x.team = t;
    x.member = std::make_unique<TeamMember>(g, setupOf(s, teams[t], r.id), g.cellOf(r.start));
    run.push_back(std::move(x));
    bodies.push_back({r.id, {g.cellOf(r.start)}, true});
    out.robots.push_back(r.id);
    out.paths.push_back({g.cellOf(r.start)});
  }
  out.teams.resize(teams.size());
  std::vector<std::vector<double>> errors(teams.size());
  for (std::size_t t = 0; t < teams.size(); ++t) {
    out.teams[t].leader = teams[t].leader;
    out.teams[t].members = teams[t].members.size();
  }
  const int limit = options.max_ticks > 0 ? options.max_ticks : derivedTickLimit(s);
  std::mt19937_64 rng(options.seed);
  std::bernoulli_distribution lost(options.perception_loss);
  int idle = 0;
  int tick = 0;
  for (tick = 1; tick <= limit && idle < 80; ++tick) {
    for (std::size_t i = 0; i < run.size(); ++i) {
      const auto k = options.kills.find(bodies[i].id);
      if (k != options.kills.end() && k->second == tick) bodies[i].alive = false;
    }
    // Every robot decides on what it saw of tick - 1, then all move at once.
    std::vector<Cell> next(run.size());
    for (std::size_t i = 0; i < run.size(); ++i) {
      next[i] = bodies[i].cells.front();
      if (!bodies[i].alive) continue;
      Perception seen = perceive(g, bodies, i, run[i].member->setup().sensor_range, tick - 1);
      const auto& line = run[i].member->setup().line;
      const bool sees_team = std::any_of(seen.robots.begin(), seen.robots.end(), [&](auto& r) {
        return r.alive && std::find(line.begin(), line.end(), r.id) != line.end();
      });
      if (!sees_team && line.size() > 1) run[i].lost_sight = true;
      if (lost(rng)) seen.tick = -2;  // lost on its way: the robot stays
      next[i] = run[i].member->step(tick, seen);
    }
    bool moved = false;
    for (std::size_t i = 0; i < run.size(); ++i) {
      const Cell before = bodies[i].cells.front();
      if (next[i] != before) {
        moved = true;
        run[i].heading = directionOf(g, before, next[i]);
      }
      bodies[i].cells = {next[i]};
      out.paths[i].push_back(next[i]);
    }
    idle = moved ? 0 : idle + 1;
    // Figures: slot errors against the true first live robot of the line, and arrivals.
    const std::vector<bool> cut_off = cutOff(g, bodies, run);
    std::vector<bool> team_done(teams.size(), true);
    std::vector<bool> team_whole(teams.size(), true);  // none cut off
    for (std::size_t i = 0; i < run.size(); ++i) {
      if (!bodies[i].alive) continue;
      const std::size_t t = run[i].team;
      team_done[t] = team_done[t] && (run[i].member->done() || cut_off[i]);
      team_whole[t] = team_whole[t] && !cut_off[i];
      const MemberSetup& m = run[i].member->setup();
      if (m.rank == 0 || m.follow_neighbours || out.teams[t].arrival_tick >= 0) continue;
      for (const RobotId id : m.line) {
        const auto j = static_cast<std::size_t>(
            std::find(out.robots.begin(), out.robots.end(), id) - out.robots.begin());
        if (j >= run.size() || !bodies[j].alive) continue;
        if (j == i) break;  // it leads
        const Point slot = slotPoint(g.pointOf(next[j]), run[j].heading, m.offset);
        const Point at = g.pointOf(next[i]);
        errors[t].push_back(std::hypot(at.x - slot.x, at.y - slot.y));
        break;
      }
    }
    bool all = true;
    for (std::size_t t = 0; t < teams.size(); ++t) {
      if (team_done[t] && team_whole[t] && out.teams[t].arrival_tick < 0)
        out.teams[t].arrival_tick = tick;
      all = all && team_done[t];
    }
    if (all) break;
  }
  out.ticks = std::min(tick, limit);
  const std::vector<bool> cut_off = cutOff(g, bodies, run);
  for (std::size_t i = 0; i < run.size(); ++i) {
    TeamFigures& f = out.teams[run[i].team];
    if (run[i].lost_sight) ++f.lost_sight;
    if (bodies[i].alive && cut_off[i]) ++f.cut_off;
    f.paced_ticks += run[i].member->pacedTicks();
    if (!bodies[i].alive) continue;
    ++f.alive;
    if (run[i].member->done()) ++f.arrived;
    if (run[i].member->settled()) ++f.settled;
    if (f.final_leader == 0 || run[i].member->leading()) {
      // The first live robot of the line.
      for (const RobotId id : run[i].member->setup().line) {
        const auto j = static_cast<std::size_t>(
            std::find(out.robots.begin(), out.robots.end(), id) - out.robots.begin());
        if (j < run.size() && bodies[j].alive) {
          f.final_leader = id;
          break;
        }
      }
    }
  }
  out.all_arrived = true;
  for (std::size_t t = 0; t < teams.size(); ++t) {
    TeamFigures& f = out.teams[t];
    if (!errors[t].empty()) {
      double sum = 0.0;
      for (const double e : errors[t]) {
        sum += e;
        f.slot_error_max = std::max(f.slot_error_max, e);
      }
      f.slot_error_mean = sum / static_cast<double>(errors[t].size());
    }
    out.all_arrived = out.all_arrived && f.arrived + f.cut_off == f.alive;
  }
  // The executed paths through the one checker: legal moves, no collision.
  Instance instance{g, {}};
  for (std::size_t i = 0; i < run.size(); ++i)
    instance.agents.push_back({out.robots[i], out.paths[i].front(), out.paths[i].back()});
  const ValidationReport report = validateSolution(instance, out.paths);
  out.errors = report.errors;
  out.collisions = report.conflicts.size();
  return out;
}

}  // namespace mrp::team
