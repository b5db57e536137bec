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

int teamTickLimit(const Scenario& s) {
  int longest = 0;
  for (const TeamSpec& t : s.teams) {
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

namespace {

struct Running {
  std::unique_ptr<TeamMember> member;
  int died_at = -1;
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
        teams_(s.teams),
        rng_(options.seed),
        lost_(options.perception_loss) {
    for (std::size_t i = 0; i < s.robots.size(); ++i)
      start(i);
  }

  TeamSimResult result() && {
    const int limit = options_.max_ticks > 0 ? options_.max_ticks : teamTickLimit(s_);
    int tick = 1;
    for (int idle = 0; tick <= limit && idle < 80; ++tick) {
      // Done robots may still move into a slot that a neighbour freed: the run ends once all
      // are done and none moved.
      const bool moved = step(tick);
      idle = moved ? 0 : idle + 1;
      if (!moved && everyTeamDone()) break;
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
    Running x;
    x.member = std::make_unique<TeamMember>(g_, memberSetupOf(s_, teamOf(teams_, r.id), r.id),
                                            g_.cellOf(r.start));
    run_.push_back(std::move(x));
    bodies_.push_back({r.id, {g_.cellOf(r.start)}, true});
    out_.robots.push_back(r.id);
    out_.paths.push_back({g_.cellOf(r.start)});
  }

  /// Kills, then every robot decides on what it saw of tick - 1, then all move at once. True
  /// if one moved.
  bool step(int tick) {
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const auto k = options_.kills.find(bodies_[i].id);
      if (k == options_.kills.end() || k->second > tick || !bodies_[i].alive) continue;
      bodies_[i].alive = false;
      run_[i].died_at = tick;
    }
    std::vector<Cell> next(run_.size());
    for (std::size_t i = 0; i < run_.size(); ++i) {
      next[i] = bodies_[i].cells.front();
      if (!bodies_[i].alive) continue;
      Perception seen = perceive(g_, bodies_, i, run_[i].member->setup().sensor_range, tick - 1);
      if (lost_(rng_)) seen.tick = -2;  // lost on its way: the robot stays
      next[i] = run_[i].member->step(tick, seen);
    }
    bool moved = false;
    for (std::size_t i = 0; i < run_.size(); ++i) {
      moved = moved || next[i] != bodies_[i].cells.front();
      bodies_[i].cells = {next[i]};
      out_.paths[i].push_back(next[i]);
    }
    return moved;
  }

  /// Every live robot is where it ends, or cut off.
  bool everyTeamDone() const {
    const std::vector<bool> cut_off = cutOff(g_, bodies_, run_);
    for (std::size_t i = 0; i < run_.size(); ++i)
      if (bodies_[i].alive && !run_[i].member->done() && !cut_off[i]) return false;
    return true;
  }

  void finish() {
    std::vector<TeamTrace> traces;
    for (std::size_t i = 0; i < run_.size(); ++i) {
      const TeamMember& m = *run_[i].member;
      traces.push_back(
          {out_.robots[i], out_.paths[i], run_[i].died_at, m.done(), m.settled(), m.pacedTicks()});
    }
    out_.teams = teamFigures(s_, traces);
    out_.traces = std::move(traces);
    out_.all_arrived = everyoneArrived(out_.teams);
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
  TeamSimResult out_;
};

}  // namespace

TeamSimResult simulateTeams(const Scenario& s, const TeamSimOptions& options) {
  if (const auto planners = s.planningRobotIds(); !planners.empty())
    throw std::invalid_argument("robot " + std::to_string(planners.front()) +
                                " is in no team: planning robots run as processes only (mrp-run)");
  return TeamRun(s, options).result();
}

}  // namespace mrp::team
