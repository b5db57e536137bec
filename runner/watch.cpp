#include "watch.hpp"

#include "mrp/input_error.hpp"

#include <unistd.h>

#include <csignal>
#include <iostream>
#include <thread>

#include "mrp/agent/reservation_builder.hpp"
#include "mrp/logging.hpp"
#include "mrp/run_verdict.hpp"
#include "mrp/team/team_sim.hpp"
#include "mrp/tick_limit.hpp"
#include "task_report.hpp"
#include "team_watch.hpp"

namespace mrp::runner {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPoll = std::chrono::milliseconds(20);

volatile std::sig_atomic_t g_interrupted = 0;
void onSignal(int) {
  g_interrupted = 1;
}

/// The run's tick limit and idle limit (mrp/tick_limit.hpp), from the plans at GO.
ProgressWatch progressWatch(const ResolvedRun& run, const FleetPeers& peers) {
  TickLimitInputs in;
  for (const auto& [id, p] : peers) {
    if (const TimedPath* plan = p.latestPlan())
      in.planned_makespan = std::max(in.planned_makespan, plan->arrivalTick());
  }
  in.link_loss = run.settings.link_loss;
  in.patience_ticks = run.settings.patience_ticks;
  in.partitions = run.settings.partitions;
  // A robot whose link is cut is a part of its own for as long.
  for (const LinkCut& c : run.link_cuts) {
    PartitionFault apart{{{c.robot}, {}}, c.from_tick, c.to_tick};
    for (const RobotSpec& r : run.scenario.robots)
      if (r.id != c.robot) apart.groups[1].push_back(r.id);
    in.partitions.push_back(apart);
  }
  in.kills = run.kills;
  TickLimit limit = deriveTickLimit(run.scenario, in, run.settings.max_ticks);
  // Team robots beside the planning ones: as long as a run of the teams alone may take.
  if (!run.scenario.teams.empty() && run.settings.max_ticks <= 0)
    limit.max_ticks = std::max(limit.max_ticks, team::teamTickLimit(run.scenario));
  return ProgressWatch(run.scenario, in, limit);
}

/// The execution phase's state from one poll to the next.
class ExecutionWatch {
 public:
  ExecutionWatch(const ResolvedRun& run, Monitor& monitor, Launcher& launcher,
                 const Progress& progress)
      : run_(run),
        monitor_(monitor),
        launcher_(launcher),
        progress_(progress),
        instance_(run.scenario.instance()),
        launched_(run.scenario.robots.size(), false) {}

  ExecutionOutcome run(const TickClock& clock, ProgressWatch progress);

 private:
  struct Count {
    int done = 0;  // arrived, or never can
    int waiting = 0;
    std::uint32_t versions = 0;
  };
  void launchAndKillDue(int tick);
  Count count(const FleetPeers& peers);
  bool tasksSettled(const FleetPeers& peers) const;
  std::vector<Cell> cells(const FleetPeers& peers) const;
  std::size_t fleetSize() const { return run_.scenario.robots.size(); }

  const ResolvedRun& run_;
  Monitor& monitor_;
  Launcher& launcher_;
  const Progress& progress_;
  const Instance instance_;
  std::vector<bool> launched_;
  ExecutionOutcome out_;
  std::set<Cell> dead_cells_;
  // Cut off or not, per survivor and the cell it was in, for the dead cells of the time: the
  // loop polls every 20 ms, and a BFS per waiting robot each time is waste.
  std::map<RobotId, std::pair<Cell, bool>> cut_off_;
};

void ExecutionWatch::launchAndKillDue(int tick) {
  launcher_.networkFaultsAt(tick);
  for (std::size_t i = 0; i < fleetSize(); ++i) {
    const auto& r = run_.scenario.robots[i];
    if (r.launch_tick > 0 && !launched_[i] && tick >= r.launch_tick) {
      launched_[i] = true;
      launcher_.launchAgent(r.id);
    }
  }
  for (const auto& [id, at] : run_.kills) {
    if (tick < at || out_.killed.count(id)) continue;
    if (launcher_.kill(id)) {
      out_.killed[id] = tick;
      spdlog::info("robot {} killed at tick {}", id, tick);
      // The teams' world model leaves its body where its log ends.
      if (!run_.scenario.teams.empty()) monitor_.died(id, bodyOf(run_, id));
    }
  }
}

ExecutionWatch::Count ExecutionWatch::count(const FleetPeers& peers) {
  // Where the agents believe the dead robots may be, by the same rule they use.
  std::set<Cell> now_dead;
  for (const auto& [id, t] : out_.killed) {
    for (const Cell c : peers.at(id).deadCells())
      now_dead.insert(c);
  }
  if (now_dead != dead_cells_) cut_off_.clear();
  dead_cells_ = std::move(now_dead);
  Count n;
  for (const auto& [id, p] : peers) {
    n.versions += p.latestVersion();
    if (out_.killed.count(id) || !p.has_state) continue;
    // A survivor whose goal is held for ever by a dead robot, or that dead robots cut off
    // from it, can never arrive: it is done once parked (an explorer may still map what it
    // reaches, a market robot do its tasks).
    const Cell goal = instance_.agents[static_cast<std::size_t>(run_.scenario.indexOf(id))].goal;
    bool done = p.status == PeerStatus::Arrived;
    if (!done && !dead_cells_.empty() && p.cell != kNoCell && agent::parkedForGood(p)) {
      auto& [at, cut] = cut_off_.try_emplace(id, kNoCell, false).first->second;
      if (at != p.cell) {
        at = p.cell;
        cut = cutOffByDead(instance_.grid, {dead_cells_.begin(), dead_cells_.end()}, goal, p.cell);
      }
      done = dead_cells_.count(goal) > 0 || cut;
    }
    n.done += done;
    n.waiting += p.status == PeerStatus::Waiting || p.status == PeerStatus::Planning;
  }
  return n;
}

/// Every task is done or made impossible by dead robots.
bool ExecutionWatch::tasksSettled(const FleetPeers& peers) const {
  const auto done = taskCompletions(run_.settings.log_dir);
  std::vector<SurvivorView> survivors;
  for (const auto& [id, p] : peers)
    if (!out_.killed.count(id) && p.cell != kNoCell && !run_.scenario.teamOf(id))
      survivors.push_back({p.cell, {}});  // those that do tasks
  const auto impossible =
      impossibleTasks(run_.scenario, done, {dead_cells_.begin(), dead_cells_.end()}, survivors);
  return done.size() + impossible.size() == run_.scenario.tasks.size();
}

/// Where the runner last heard each robot, in the scenario's order.
std::vector<Cell> ExecutionWatch::cells(const FleetPeers& peers) const {
  std::vector<Cell> out;
  for (const auto& r : run_.scenario.robots) {
    const PeerView& p = peers.at(r.id);
    out.push_back(p.has_state ? p.cell : kNoCell);
  }
  return out;
}

ExecutionOutcome ExecutionWatch::run(const TickClock& clock, ProgressWatch progress) {
  const int n = static_cast<int>(fleetSize());
  const auto& robots = run_.scenario.robots;
  const bool with_tasks = !run_.scenario.tasks.empty();
  int all_done_since = -1;
  bool tasks_settled = false;
  int last_shown = -2;  // the tick of the last progress line
  int tasks_done = 0;
  for (;; std::this_thread::sleep_for(kPoll)) {
    const int tick = clock.tickAt(wallClock());
    launchAndKillDue(tick);
    monitor_.servePerceptions();  // team robots beside us: views at their deadline
    const FleetPeers peers = monitor_.peers();
    const Count c = count(peers);
    const bool all_done = c.done + static_cast<int>(out_.killed.size()) == n;
    const bool everyone_launched = std::all_of(robots.begin(), robots.end(), [&](const auto& r) {
      return r.launch_tick <= std::max(tick, 0);
    });
    // With tasks, arriving at the parking goals is not enough: every task must be done.
    if (with_tasks && tick != last_shown && all_done) tasks_settled = tasksSettled(peers);
    if (all_done && everyone_launched && (!with_tasks || tasks_settled)) {
      if (all_done_since < 0) all_done_since = tick;
    } else {
      all_done_since = -1;
    }
    if (tick != last_shown) {
      last_shown = tick;
      // The task logs are files: read once a tick, and only by a run with tasks.
      if (with_tasks) {
        tasks_done = 0;
        for (const auto& [task, times] : taskCompletions(run_.settings.log_dir))
          tasks_done += times;
      }
      const std::uint32_t versions = c.versions;
      progress_.show("tick " + std::to_string(tick) + " | arrived " + std::to_string(c.done) + "/" +
                     std::to_string(n) + " | replans " +
                     std::to_string(versions >= fleetSize() ? versions - fleetSize() : 0) +
                     " | waiting " + std::to_string(c.waiting));
    }
    launcher_.reap();
    out_.final_tick = tick;
    if (all_done_since >= 0 && tick >= all_done_since + 2) break;
    progress.observe(tick, cells(peers), tasks_done);
    if (const StopCause cause = progress.stopCause(tick); cause != StopCause::None) {
      out_.failure = progress.describe(cause, tick);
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

}  // namespace

void catchInterrupts() {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
}

bool interrupted() {
  return g_interrupted != 0;
}

Progress::Progress(bool quiet) : quiet_(quiet), tty_(::isatty(STDERR_FILENO) != 0) {}

void Progress::show(const std::string& line, bool final_line) const {
  if (quiet_) return;
  if (tty_)
    std::cerr << "\r" << line << "\033[K" << (final_line ? "\n" : "") << std::flush;
  else
    std::cerr << line << "\n";
}

void awaitDiscoveryServers(const ResolvedRun& run, const Monitor& monitor) {
  const NetworkSettings& n = run.settings.network;
  if (n.discovery != Discovery::Server) return;
  constexpr auto kServerWait = std::chrono::seconds(10);
  const auto until = Clock::now() + kServerWait;
  while (monitor.discoveryServersHeard() == 0) {
    if (Clock::now() > until) {
      const std::size_t id = n.firstServerId();
      const std::string& first = n.servers[id];
      const auto colon = first.find(':');
      throw InputError("no Discovery Server answered at " + n.serverList() + " within " +
                       std::to_string(kServerWait.count()) +
                       " s: start one (fastdds discovery -i " + std::to_string(id) + " -l " +
                       first.substr(0, colon) + " -p " + first.substr(colon + 1) + ")" +
                       (n.servers_from.empty() ? "" : " or unset " + n.servers_from));
    }
    std::this_thread::sleep_for(kPoll);
  }
}

StartOutcome awaitStart(const ResolvedRun& run, const RunOptions& options, Monitor& monitor,
                        Launcher& launcher, const Progress& progress) {
  const auto launched_at = Clock::now();
  std::vector<RobotId> initial;
  for (const auto& r : run.scenario.robots) {
    if (r.launch_tick == 0) {
      launcher.launchAgent(r.id);
      initial.push_back(r.id);
    }
  }
  // The coordinator's info lines say what it is doing, and --kill-coordinator solving waits
  // for one.
  if (run.settings.coordinator.enabled)
    launcher.launchCoordinator(logLevelName(std::min(spdlog::get_level(), spdlog::level::info)));
  launcher.killCoordinatorIfDue(options.kill_coordinator);
  const std::size_t n = run.scenario.robots.size();
  const double start_timeout =
      options.start_timeout_s > 0 ? options.start_timeout_s : 30.0 + 0.5 * static_cast<double>(n);
  StartOutcome out;
  // Team robots may start once the runner, their world model, hears them and no leader is
  // still planning its route (runner/team_watch.hpp); planning robots once their plans are
  // acknowledged.
  std::vector<RobotId> team_robots;
  std::vector<RobotId> planners;
  for (const RobotId id : initial)
    (run.scenario.teamOf(id) != nullptr ? team_robots : planners).push_back(id);
  const bool teams = !team_robots.empty();
  for (int polls = 0;; ++polls) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - launched_at).count();
    if (out.discovery_s < 0 && monitor.withPeers([&](const FleetPeers& p) {
          return everyRobotHeard(p, team_robots) && fleetDiscovered(p, planners);
        }))
      out.discovery_s = elapsed;
    if (monitor.withPeers([&](const FleetPeers& p) {
          return teamsReadyToStart(p, team_robots) && fleetReadyToStart(p, planners);
        })) {
      out.planned_s = elapsed;
      return out;
    }
    launcher.reap();
    if (interrupted()) out.failure = "interrupted";
    if (const auto robot = launcher.exitedAgent())
      out.failure = "robot " + std::to_string(*robot) + " exited before the start";
    launcher.killCoordinatorIfDue(options.kill_coordinator);
    if (elapsed > start_timeout && teams &&
        !monitor.withPeers([&](const FleetPeers& p) { return teamsReadyToStart(p, team_robots); }))
      out.failure = "not every team robot was heard, or a leader was still planning, within " +
                    std::to_string(static_cast<int>(start_timeout)) + " s";
    else if (elapsed > start_timeout)
      out.failure =
          "no acknowledged conflict-free plan for every robot within " +
          std::to_string(static_cast<int>(start_timeout)) + " s: " +
          monitor.withPeers([&](const FleetPeers& p) { return startBlocker(p, planners); });
    if (!out.failure.empty()) return out;
    if (polls % 25 == 0) {
      const auto ready =
          monitor.withPeers([&](const FleetPeers& p) { return startReadiness(p, planners); });
      progress.show("planning: " + std::to_string(ready.planned) + "/" +
                    std::to_string(planners.size()) + " plans, " + std::to_string(ready.settled) +
                    " settled, " + std::to_string(ready.acknowledged) + " seen by all, " +
                    std::to_string(static_cast<int>(elapsed)) + " s");
    }
    std::this_thread::sleep_for(kPoll);
  }
}

ExecutionOutcome execute(const ResolvedRun& run, Monitor& monitor, Launcher& launcher,
                         const Progress& progress) {
  const ProgressWatch limits =
      monitor.withPeers([&](const FleetPeers& p) { return progressWatch(run, p); });
  // GO a little ahead, so every robot hears it before tick 0; on whole milliseconds, as the
  // wire carries it.
  const auto lead = std::chrono::milliseconds(std::max(500, 2 * run.settings.step_ms));
  const TickClock clock(fromUnixMs(unixMs(wallClock() + lead)),
                        std::chrono::milliseconds(run.settings.step_ms));
  spdlog::debug("GO: tick 0 at {} ms since the Unix epoch, tick limit {}, idle limit {}",
                unixMs(clock.epoch()), limits.limit().max_ticks, limits.limit().idle_ticks);
  monitor.go(clock.epoch());
  return ExecutionWatch(run, monitor, launcher, progress).run(clock, limits);
}

}  // namespace mrp::runner
