#include "mrp/team/team_sim.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <set>

#include "mrp/distance_table.hpp"
#include "mrp/team/member.hpp"
#include "mrp/team/team_setup.hpp"
#include "mrp/team/world_model.hpp"
#include "mrp/validator.hpp"

namespace mrp::team {

namespace {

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

/// One run: the robots, their bodies in the world, and the figures as they accrue.
class TeamRun {
 public:
  TeamRun(const Scenario& s, const TeamSimOptions& options)
      : s_(s),
        g_(s.grid),
        options_(options),
        teams_(allTeams(s)),
        rng_(options.seed),
        lost_(options.perception_loss) {
    for (std::size_t i = 0; i < s.robots.size(); ++i)
      start(i);
    out_.teams.resize(teams_.size());
    errors_.resize(teams_.size());
    for (std::size_t t = 0; t < teams_.size(); ++t) {
      out_.teams[t].leader = teams_[t].leader;
      out_.teams[t].members = teams_[t].members.size();
    }
  }

  TeamSimResult result() && {
    const int limit = options_.max_ticks > 0 ? options_.max_ticks : derivedTickLimit(s_);
    int tick = 1;
    for (int idle = 0; tick <= limit && idle < 80; ++tick) {
      idle = step(tick) ? 0 : idle + 1;
      if (recordTick(tick)) break;
    }
    out_.ticks = std::min(tick, limit);
    finish();
    return std::move(out_);
  }

 private:
  void start(std::size_t i) {
    const RobotSpec& r = s_.robots[i];
    const auto& only = options_.only;
    if (!only.empty() && std::find(only.begin(), only.end(), r.id) == only.end()) return;
    const auto t = static_cast<std::size_t>(&teamOf(teams_, r.id) - teams_.data());
    Running x;
    x.team = t;
    x.member =
        std::make_unique<TeamMember>(g_, memberSetupOf(s_, teams_[t], r.id), g_.cellOf(r.start));
    run_.push_back(std::move(x));
    bodies_.push_back({r.id, {g_.cellOf(r.start)}, true});
    out_.robots.push_back(r.id);
    out_.paths.push_back({g_.cellOf(r.start)});
  }

  /// Kills, then every robot decides on what it saw of tick - 1, then all move at once. True
  /// if one moved.
  bool step(int tick) {
    for (Body& b : bodies_) {
      const auto k = options_.kills.find(b.id);
      if (k != options_.kills.end() && k->second <= tick) b.alive = false;
    }
    std::vector<Cell> next(run_.size());
    for (std::size_t i = 0; i < run_.size(); ++i) {
      next[i] = bodies_[i].cells.front();
      if (!bodies_[i].alive) continue;
      Perception seen = perceive(g_, bodies_, i, run_[i].member->setup().sensor_range, tick - 1);
      const auto& line = run_[i].member->setup().line;
      const bool sees_team = std::any_of(seen.robots.begin(), seen.robots.end(), [&](auto& r) {
        return r.alive && std::find(line.begin(), line.end(), r.id) != line.end();
      });
      if (!sees_team && line.size() > 1) run_[i].lost_sight = true;
      if (lost_(rng_)) seen.tick = -2;  // lost on its way: the robot stays
      next[i] = run_[i].member->step(tick, seen);
    }
    bool moved = false;
    for (std::size_t i = 0; i < run_.size(); ++i) {
      const Cell before = bodies_[i].cells.front();
      if (next[i] != before) {
        moved = true;
        run_[i].heading = directionOf(g_, before, next[i]);
      }
      bodies_[i].cells = {next[i]};
      out_.paths[i].push_back(next[i]);
    }
    return moved;
  }

  /// The index of the first live robot of `line` (run_.size(): none).
  std::size_t firstAlive(const std::vector<RobotId>& line) const {
    for (const RobotId id : line) {
      const auto j = static_cast<std::size_t>(
          std::find(out_.robots.begin(), out_.robots.end(), id) - out_.robots.begin());
      if (j < run_.size() && bodies_[j].alive) return j;
    }
    return run_.size();
  }

  /// Slot errors against the true first live robot of the line, and arrivals. True once every
  /// team is where it ends (or cut off).
  bool recordTick(int tick) {
    const std::vector<bool> cut_off = cutOff(g_, bodies_, run_);
    std::vector<bool> done(teams_.size(), true);
    std::vector<bool> whole(teams_.size(), true);  // none cut off
    for (std::size_t i = 0; i < run_.size(); ++i) {
      if (!bodies_[i].alive) continue;
      const std::size_t t = run_[i].team;
      done[t] = done[t] && (run_[i].member->done() || cut_off[i]);
      whole[t] = whole[t] && !cut_off[i];
      const MemberSetup& m = run_[i].member->setup();
      if (m.rank == 0 || m.follow_neighbours || out_.teams[t].arrival_tick >= 0) continue;
      const std::size_t j = firstAlive(m.line);
      if (j == i || j == run_.size()) continue;  // it leads
      const Point slot = slotPoint(g_.pointOf(bodies_[j].cells.front()), run_[j].heading, m.offset);
      const Point at = g_.pointOf(bodies_[i].cells.front());
      errors_[t].push_back(std::hypot(at.x - slot.x, at.y - slot.y));
    }
    bool all = true;
    for (std::size_t t = 0; t < teams_.size(); ++t) {
      if (done[t] && whole[t] && out_.teams[t].arrival_tick < 0) out_.teams[t].arrival_tick = tick;
      all = all && done[t];
    }
    return all;
  }

  void finish() {
    const std::vector<bool> cut_off = cutOff(g_, bodies_, run_);
    for (std::size_t i = 0; i < run_.size(); ++i) {
      TeamFigures& f = out_.teams[run_[i].team];
      if (run_[i].lost_sight) ++f.lost_sight;
      f.paced_ticks += run_[i].member->pacedTicks();
      if (!bodies_[i].alive) continue;
      ++f.alive;
      if (cut_off[i]) ++f.cut_off;
      if (run_[i].member->done()) ++f.arrived;
      if (run_[i].member->settled()) ++f.settled;
      const std::size_t j = firstAlive(run_[i].member->setup().line);
      if (j < run_.size()) f.final_leader = out_.robots[j];
    }
    out_.all_arrived = true;
    for (std::size_t t = 0; t < teams_.size(); ++t) {
      TeamFigures& f = out_.teams[t];
      for (const double e : errors_[t]) {
        f.slot_error_mean += e / static_cast<double>(errors_[t].size());
        f.slot_error_max = std::max(f.slot_error_max, e);
      }
      out_.all_arrived = out_.all_arrived && f.arrived + f.cut_off == f.alive;
    }
    // The executed paths through the one checker: legal moves, no collision.
    Instance instance{g_, {}};
    for (std::size_t i = 0; i < run_.size(); ++i)
      instance.agents.push_back({out_.robots[i], out_.paths[i].front(), out_.paths[i].back()});
    const ValidationReport report = validateSolution(instance, out_.paths);
    out_.errors = report.errors;
    out_.collisions = report.conflicts.size();
  }

  const Scenario& s_;
  const Grid& g_;
  const TeamSimOptions& options_;
  std::vector<TeamSpec> teams_;
  std::mt19937_64 rng_;
  std::bernoulli_distribution lost_;
  std::vector<Running> run_;
  std::vector<Body> bodies_;
  std::vector<std::vector<double>> errors_;
  TeamSimResult out_;
};

}  // namespace

TeamSimResult simulateTeams(const Scenario& s, const TeamSimOptions& options) {
  return TeamRun(s, options).result();
}

}  // namespace mrp::team
