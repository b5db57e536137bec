#include "team_watch.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <thread>

#include "mrp/run_verdict.hpp"
#include "mrp/team/team_sim.hpp"
#include "mrp/trajectory_log.hpp"

namespace mrp::runner {

namespace {

constexpr auto kPoll = std::chrono::milliseconds(20);
constexpr int kIdleTicks = 80;  // as in the one-process simulation

/// The team run's state from one poll to the next.
class TeamWatch {
 public:
  TeamWatch(const ResolvedRun& run, Monitor& monitor, Launcher& launcher, const Progress& progress)
      : run_(run), monitor_(monitor), launcher_(launcher), progress_(progress) {}

  ExecutionOutcome run(const TickClock& clock, int limit) {
    const int n = static_cast<int>(run_.scenario.robots.size());
    int all_done_since = -1;
    int last_shown = -2;
    for (;; std::this_thread::sleep_for(kPoll)) {
      const int tick = clock.tickAt(wallClock());
      killDue(tick);
      monitor_.servePerceptions();
      const FleetPeers peers = monitor_.peers();
      const int done = countDone(peers);
      if (done + static_cast<int>(out_.killed.size()) == n) {
        if (all_done_since < 0) all_done_since = tick;
      } else {
        all_done_since = -1;
      }
      if (tick != last_shown) {
        last_shown = tick;
        noteMoves(peers, tick);
        progress_.show("tick " + std::to_string(tick) + " | arrived " + std::to_string(done) + "/" +
                       std::to_string(n) + " | killed " + std::to_string(out_.killed.size()));
      }
      launcher_.reap();
      out_.final_tick = tick;
      if (all_done_since >= 0 && tick >= all_done_since + 2) break;
      if (tick > limit || tick - last_move_ > kIdleTicks) {
        out_.failure = tick > limit ? "tick limit " + std::to_string(limit) + " reached"
                                    : "no robot moved for " + std::to_string(kIdleTicks) + " ticks";
        out_.tick_limit_reached = true;
        break;
      }
      if (interrupted()) {
        out_.failure = "interrupted";
        break;
      }
    }
    return out_;
  }

 private:
  /// SIGKILLs the robots due; the world model puts each body where its log ends.
  void killDue(int tick) {
    launcher_.networkFaultsAt(tick);
    for (const auto& [id, at] : run_.kills) {
      if (tick < at || out_.killed.count(id) || !launcher_.kill(id)) continue;
      out_.killed[id] = tick;
      const Cell body = bodyOf(run_, id);
      dead_.push_back(body);
      cut_off_.clear();
      monitor_.died(id, body);
      spdlog::info("robot {} killed at tick {} in cell {}", id, tick, body);
    }
  }

  /// Live robots where they end, or cut off from it by the dead.
  int countDone(const FleetPeers& peers) {
    int done = 0;
    for (const RobotSpec& r : run_.scenario.robots) {
      const PeerView& p = peers.at(r.id);
      if (out_.killed.count(r.id) || !p.has_state) continue;
      done += p.status == PeerStatus::Arrived || (p.cell != kNoCell && cutOff(r, p.cell));
    }
    return done;
  }

  /// Robot `r` in `cell` cannot reach its goal past the dead. Kept per robot and cell until
  /// the next death: the loop polls every 20 ms, and a search per robot each time is waste.
  bool cutOff(const RobotSpec& r, Cell cell) {
    if (dead_.empty()) return false;
    auto& [at, cut] = cut_off_.try_emplace(r.id, kNoCell, false).first->second;
    if (at != cell) {
      at = cell;
      cut = cutOffByDead(run_.scenario.grid, dead_, run_.scenario.grid.cellOf(r.goal), cell);
    }
    return cut;
  }

  void noteMoves(const FleetPeers& peers, int tick) {
    std::vector<Cell> cells;
    for (const RobotSpec& r : run_.scenario.robots)
      cells.push_back(peers.at(r.id).cell);
    if (cells != cells_) last_move_ = tick;
    cells_ = std::move(cells);
  }

  const ResolvedRun& run_;
  Monitor& monitor_;
  Launcher& launcher_;
  const Progress& progress_;
  ExecutionOutcome out_;
  std::vector<Cell> dead_;
  std::map<RobotId, std::pair<Cell, bool>> cut_off_;  // robot -> (its cell, cut off there)
  std::vector<Cell> cells_;
  int last_move_ = 0;
};

}  // namespace

Cell bodyOf(const ResolvedRun& run, RobotId id) {
  // Its own log only: the others are still being written.
  const TrajectoryLog log =
      readTrajectoryLog(run.settings.log_dir / ("robot-" + std::to_string(id) + ".log"));
  if (!log.entries.empty() && log.entries.back().cell != kNoCell) return log.entries.back().cell;
  const RobotSpec& r = run.scenario.robots.at(static_cast<std::size_t>(run.scenario.indexOf(id)));
  return run.scenario.grid.cellOf(r.start);
}

bool everyRobotHeard(const FleetPeers& peers, const std::vector<RobotId>& robots) {
  return std::all_of(robots.begin(), robots.end(), [&](RobotId id) {
    const auto it = peers.find(id);
    return it != peers.end() && it->second.has_state;
  });
}

bool teamsReadyToStart(const FleetPeers& peers, const std::vector<RobotId>& robots) {
  // A leader that may still plan reports Planning (its plan, or its failure to find one, ends
  // that).
  return everyRobotHeard(peers, robots) &&
         std::none_of(robots.begin(), robots.end(),
                      [&](RobotId id) { return peers.at(id).status == PeerStatus::Planning; });
}

ExecutionOutcome executeTeams(const ResolvedRun& run, Monitor& monitor, Launcher& launcher,
                              const Progress& progress) {
  const int limit =
      run.settings.max_ticks > 0 ? run.settings.max_ticks : team::teamTickLimit(run.scenario);
  const auto lead = std::chrono::milliseconds(std::max(500, 2 * run.settings.step_ms));
  const TickClock clock(fromUnixMs(unixMs(wallClock() + lead)),
                        std::chrono::milliseconds(run.settings.step_ms));
  spdlog::debug("GO: tick 0 at {} ms since the Unix epoch, tick limit {}", unixMs(clock.epoch()),
                limit);
  monitor.go(clock.epoch());
  return TeamWatch(run, monitor, launcher, progress).run(clock, limit);
}

std::vector<team::TeamTrace> teamTracesOf(const ResolvedRun& run, const std::vector<Path>& executed,
                                          const ExecutionOutcome& execution,
                                          const Summaries& summaries) {
  std::vector<team::TeamTrace> traces;
  for (std::size_t i = 0; i < run.scenario.robots.size(); ++i) {
    const RobotId id = run.scenario.robots[i].id;
    if (run.scenario.teamOf(id) == nullptr) continue;
    team::TeamTrace t;
    t.id = id;
    t.path = executed[i];
    if (const auto k = execution.killed.find(id); k != execution.killed.end())
      t.died_at = k->second;
    const auto s = summaries.find(id);
    if (s != summaries.end() && s->second.is_object()) {
      t.arrived = s->second.value("arrived", false);
      t.settled = s->second.value("settled_beside_goal", false);
      t.paced_ticks = s->second.value("paced_ticks", 0);
    }
    traces.push_back(std::move(t));
  }
  return traces;
}

void judgeTeams(const std::vector<team::TeamFigures>& figures,
                const std::vector<team::TeamTrace>& traces, const StartOutcome& start,
                const ExecutionOutcome& execution, RunVerdict& verdict) {
  for (RobotVerdict& r : verdict.robots) {
    const auto t = std::find_if(traces.begin(), traces.end(),
                                [&](const team::TeamTrace& x) { return x.id == r.id; });
    if (t == traces.end()) continue;
    r.outcome = t->died_at >= 0 ? RobotOutcome::Killed
                : t->arrived    ? RobotOutcome::Arrived
                                : RobotOutcome::NotArrived;
    r.arrival_tick = -1;
    verdict.killed += r.outcome == RobotOutcome::Killed;
  }
  const bool planners_ok = verdict.success;
  const std::string planners_failure = verdict.failure;
  std::string missing;
  for (std::size_t t = 0; t < figures.size(); ++t) {
    const team::TeamFigures& f = figures[t];
    verdict.arrived += static_cast<int>(f.arrived);
    if (f.arrived + f.cut_off < f.alive && missing.empty())
      missing = "team " + std::to_string(t + 1) + " (leader " + std::to_string(f.leader) +
                "): " + std::to_string(f.arrived) + " of " + std::to_string(f.alive) +
                " live robots where they end";
  }
  verdict.success = planners_ok && start.failure.empty() && execution.failure.empty() &&
                    verdict.conflicts.empty() && missing.empty();
  if (verdict.success) {
    verdict.failure.clear();
  } else if (!start.failure.empty()) {
    verdict.failure = start.failure;
  } else if (!verdict.conflicts.empty()) {
    verdict.failure = std::to_string(verdict.conflicts.size()) + " collisions";
  } else {
    std::string out = planners_failure.empty() ? execution.failure : planners_failure;
    if (!missing.empty()) out += (out.empty() ? "" : "; ") + missing;
    verdict.failure = out;
  }
}

}  // namespace mrp::runner
