#include "mrp/team/team_figures.hpp"

#include <algorithm>
#include <cmath>

#include "mrp/run_verdict.hpp"
#include "mrp/team/formation.hpp"
#include "mrp/team/team_setup.hpp"
#include "mrp/team/world_model.hpp"

namespace mrp::team {

namespace {

/// The traces of a run in one place, tick by tick.
class Traces {
 public:
  Traces(const Scenario& s, const std::vector<TeamTrace>& traces) : s_(s), traces_(traces) {
    for (const TeamTrace& t : traces)
      last_tick_ = std::max(last_tick_, static_cast<int>(t.path.size()) - 1);
  }

  int lastTick() const { return last_tick_; }
  const TeamTrace* of(RobotId id) const {
    const auto it = std::find_if(traces_.begin(), traces_.end(),
                                 [&](const TeamTrace& t) { return t.id == id; });
    return it == traces_.end() ? nullptr : &*it;
  }
  static Cell at(const TeamTrace& t, int tick) {
    if (t.path.empty()) return kNoCell;
    return t
        .path[static_cast<std::size_t>(std::clamp(tick, 0, static_cast<int>(t.path.size()) - 1))];
  }
  static bool aliveAt(const TeamTrace& t, int tick) { return t.died_at < 0 || tick < t.died_at; }
  static bool aliveAtEnd(const TeamTrace& t) { return t.died_at < 0; }
  /// The first tick from which it never moved again.
  static int lastMove(const TeamTrace& t) {
    int tick = static_cast<int>(t.path.size()) - 1;
    while (tick > 0 && t.path[static_cast<std::size_t>(tick - 1)] == t.path.back())
      --tick;
    return std::max(tick, 0);
  }
  /// Where it faces at `tick`: the direction of its last move until then (east before any).
  Direction headingAt(const TeamTrace& t, int tick) const {
    for (int k = std::min(tick, static_cast<int>(t.path.size()) - 1); k > 0; --k) {
      const Cell from = t.path[static_cast<std::size_t>(k - 1)];
      const Cell to = t.path[static_cast<std::size_t>(k)];
      if (from != to) return directionOf(s_.grid, from, to);
    }
    return Direction::East;
  }
  /// Every robot as the world knew it when `tick` was decided (cells of tick - 1, the dead of
  /// `tick`), as the simulator hands it to the sensors.
  std::vector<Body> bodiesFor(int tick) const {
    std::vector<Body> out;
    for (const TeamTrace& t : traces_)
      out.push_back({t.id, {at(t, tick - 1)}, aliveAt(t, tick)});
    return out;
  }
  const std::vector<TeamTrace>& all() const { return traces_; }

 private:
  const Scenario& s_;
  const std::vector<TeamTrace>& traces_;
  int last_tick_ = 0;
};

/// Members that at some tick saw no live robot of their line.
std::vector<bool> lostSight(const Scenario& s, const Traces& traces,
                            const std::vector<MemberSetup>& setups) {
  std::vector<bool> lost(traces.all().size(), false);
  for (int tick = 1; tick <= traces.lastTick(); ++tick) {
    const std::vector<Body> bodies = traces.bodiesFor(tick);
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const MemberSetup& m = setups[i];
      if (lost[i] || !bodies[i].alive || m.line.size() < 2 || bodies[i].cells[0] == kNoCell)
        continue;
      const Perception seen = perceive(s.grid, bodies, i, m.sensor_range, tick - 1);
      lost[i] = std::none_of(seen.robots.begin(), seen.robots.end(), [&](const auto& r) {
        return r.alive && std::find(m.line.begin(), m.line.end(), r.id) != m.line.end();
      });
    }
  }
  return lost;
}

/// The first robot of `line` alive at `tick` (nullptr: none).
const TeamTrace* firstAlive(const Traces& traces, const std::vector<RobotId>& line, int tick) {
  for (const RobotId id : line)
    if (const TeamTrace* t = traces.of(id); t != nullptr && Traces::aliveAt(*t, tick)) return t;
  return nullptr;
}

/// Where member `t` (of `m`) should be at `tick`, if it follows a live leader's slot then.
std::optional<Point> slotAt(const Scenario& s, const Traces& traces, const TeamTrace& t,
                            const MemberSetup& m, int tick) {
  if (m.rank == 0 || m.follow_neighbours || !Traces::aliveAt(t, tick)) return std::nullopt;
  const TeamTrace* lead = firstAlive(traces, m.line, tick);
  if (lead == nullptr || lead == &t) return std::nullopt;  // it leads
  return slotPoint(s.grid.pointOf(Traces::at(*lead, tick)), traces.headingAt(*lead, tick),
                   m.offset);
}

/// The slot errors of a follow_leader team's members until `until`.
void slotErrors(const Scenario& s, const Traces& traces, const std::vector<const TeamTrace*>& team,
                const std::vector<MemberSetup>& setups, int until, TeamFigures& f) {
  std::vector<double> errors;
  for (int tick = 1; tick <= until; ++tick) {
    for (std::size_t k = 0; k < team.size(); ++k) {
      const TeamTrace& t = *team[k];
      const std::optional<Point> slot = slotAt(s, traces, t, setups[k], tick);
      if (!slot) continue;
      const Point here = s.grid.pointOf(Traces::at(t, tick));
      errors.push_back(std::hypot(here.x - slot->x, here.y - slot->y));
    }
  }
  for (const double e : errors) {
    f.slot_error_mean += e / static_cast<double>(errors.size());
    f.slot_error_max = std::max(f.slot_error_max, e);
  }
}

}  // namespace

std::vector<TeamFigures> teamFigures(const Scenario& s, const std::vector<TeamTrace>& traces) {
  const Traces all(s, traces);
  const std::vector<TeamSpec>& teams = s.teams;
  std::vector<MemberSetup> setups;
  std::vector<Cell> dead;
  for (const TeamTrace& t : traces) {
    setups.push_back(memberSetupOf(s, teamOf(teams, t.id), t.id));
    if (!Traces::aliveAtEnd(t) && !t.path.empty()) dead.push_back(t.path.back());
  }
  const std::vector<bool> lost = lostSight(s, all, setups);
  std::vector<TeamFigures> out;
  for (const TeamSpec& team : teams) {
    TeamFigures f;
    f.leader = team.leader;
    f.members = team.members.size();
    std::vector<const TeamTrace*> run;
    std::vector<MemberSetup> run_setups;
    int last_move = 0;
    for (std::size_t i = 0; i < traces.size(); ++i) {
      const TeamTrace& t = traces[i];
      if (&teamOf(teams, t.id) != &team) continue;
      run.push_back(&t);
      run_setups.push_back(setups[i]);
      f.lost_sight += lost[i];
      f.paced_ticks += t.paced_ticks;
      if (!Traces::aliveAtEnd(t)) continue;
      ++f.alive;
      f.arrived += t.arrived;
      f.settled += t.settled;
      f.cut_off += !t.arrived && !t.path.empty() &&
                   cutOffByDead(s.grid, dead, setups[i].goal, t.path.back());
      last_move = std::max(last_move, Traces::lastMove(t));
    }
    if (!run.empty() && f.arrived == f.alive) f.arrival_tick = last_move;
    if (const TeamTrace* lead =
            firstAlive(all, run_setups.empty() ? std::vector<RobotId>{} : run_setups[0].line,
                       all.lastTick() + 1))
      f.final_leader = lead->id;
    if (!team.follow_neighbours && !run.empty())
      slotErrors(s, all, run, run_setups, f.arrival_tick >= 0 ? f.arrival_tick : all.lastTick(), f);
    out.push_back(f);
  }
  return out;
}

std::vector<std::vector<std::optional<Point>>> slotTracks(const Scenario& s,
                                                          const std::vector<TeamTrace>& traces) {
  const Traces all(s, traces);
  const std::vector<TeamSpec>& teams = s.teams;
  std::vector<std::vector<std::optional<Point>>> out;
  for (const TeamTrace& t : traces) {
    const MemberSetup m = memberSetupOf(s, teamOf(teams, t.id), t.id);
    std::vector<std::optional<Point>> track;
    for (int tick = 0; tick <= all.lastTick(); ++tick)
      track.push_back(slotAt(s, all, t, m, tick));
    out.push_back(std::move(track));
  }
  return out;
}

bool everyoneArrived(const std::vector<TeamFigures>& figures) {
  return std::all_of(figures.begin(), figures.end(),
                     [](const TeamFigures& f) { return f.arrived + f.cut_off == f.alive; });
}

nlohmann::json toJson(const Scenario& s, std::size_t team, const TeamFigures& f) {
  const bool in_scenario = team < s.teams.size();
  return {{"team", team + 1},
          {"leader", f.leader},
          {"members", f.members},
          {"follow", in_scenario && s.teams[team].follow_neighbours ? "neighbours" : "leader"},
          {"formation", in_scenario ? s.teams[team].formation : "none"},
          {"arrival_tick", f.arrival_tick},
          {"arrived", f.arrived},
          {"alive", f.alive},
          {"cut_off", f.cut_off},
          {"settled", f.settled},
          {"final_leader", f.final_leader},
          {"slot_error_mean", f.slot_error_mean},
          {"slot_error_max", f.slot_error_max},
          {"lost_sight", f.lost_sight},
          {"paced_ticks", f.paced_ticks}};
}

}  // namespace mrp::team
