// mrp-run: launches one robot_agent process per robot of a scenario, lets them coordinate over
// DDS, watches them, and checks the executed trajectories with the independent validator.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "Control.h"
#include "Reservation.h"
#include "RobotState.h"
#include "mrp/dds/fleet_updates.hpp"
#include "mrp/dds/participant.hpp"
#include "mrp/dds/validation.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/guarded_main.hpp"
#include "mrp/input_error.hpp"
#include "mrp/partition.hpp"
#include "mrp/plan_report.hpp"
#include "mrp/scenario.hpp"
#include "mrp/svg_writer.hpp"
#include "mrp/timed_path.hpp"
#include "mrp/trajectory_log.hpp"
#include "mrp/validator.hpp"
#include "task_report.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using mrp::RobotId;

volatile std::sig_atomic_t g_interrupted = 0;
void onSignal(int) {
  g_interrupted = 1;
}

std::uint64_t unixMs() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

/// Holds an flock on /tmp/mrp-domain-D.lock so parallel runs on one host use distinct domains.
/// Picked domains come from 100-232 only: below that, tests and users fix their own (the
/// integration tests use 60-89), and a picked one must not take theirs.
class DomainLock {
  static constexpr int kFirstPicked = 100, kPickable = 133;

 public:
  explicit DomainLock(int requested) {
    const int first = requested >= 0 ? requested : static_cast<int>(::getpid() % kPickable);
    for (int i = 0; i < (requested >= 0 ? 1 : kPickable); ++i) {
      const int d = requested >= 0 ? requested : kFirstPicked + (first + i) % kPickable;
      const std::string path = "/tmp/mrp-domain-" + std::to_string(d) + ".lock";
      fd_ = ::open(path.c_str(), O_CREAT | O_RDWR, 0666);
      if (fd_ >= 0 && ::flock(fd_, LOCK_EX | LOCK_NB) == 0) {
        domain_ = d;
        return;
      }
      if (fd_ >= 0) ::close(fd_);
      fd_ = -1;
    }
    throw mrp::InputError(requested >= 0 ? "domain " + std::to_string(requested) +
                                               " is in use by another mrp-run"
                                         : "no free DDS domain id");
  }
  ~DomainLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  int domain() const { return domain_; }

 private:
  int fd_ = -1;
  int domain_ = -1;
};

struct Child {
  RobotId robot = 0;
  pid_t pid = -1;
  bool exited = false;
  int status = 0;
  bool coordinator = false;
};

pid_t spawn(const std::vector<std::string>& args, const fs::path& output) {
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    // The agent dies with the runner, whatever kills the runner.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    const int fd = ::open(output.c_str(), O_CREAT | O_WRONLY | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    // The runner's own DDS sockets must not leak into the agents.
    for (int other = 3; other < 4096; ++other)
      ::close(other);
    std::vector<char*> argv;
    for (const auto& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::perror("execv");
    ::_exit(127);
  }
  return pid;
}

/// What the runner hears on the DDS topics, kept as the agents keep it (mrp::PeerView).
class Monitor {
 public:
  Monitor(mrp::dds::Participant& participant, const mrp::Scenario& scenario)
      : limits_{&grid_, &fleet_, std::max(10000, 4 * scenario.grid.size()), 1000},
        grid_(scenario.grid) {
    for (const auto& r : scenario.robots) {
      fleet_.insert(r.id);
      peers_[r.id].id = r.id;
    }
    reservations_ = std::make_unique<mrp::dds::Subscription<mrp::msg::Reservation>>(
        participant, mrp::dds::kReservationTopic, [this](const auto& r, const auto&) {
          std::lock_guard lock(mutex_);
          if (mrp::dds::checkReservation(r, limits_, -1)) return void(++rejected_);
          mrp::dds::recordReservation(peers_.at(r.robot_id()), r);
        });
    states_ = std::make_unique<mrp::dds::Subscription<mrp::msg::RobotState>>(
        participant, mrp::dds::kStateTopic, [this](const auto& s, const auto&) {
          std::lock_guard lock(mutex_);
          if (mrp::dds::checkState(s, limits_, -1)) return void(++rejected_);
          mrp::dds::recordState(peers_.at(s.robot_id()), s);
        });
  }

  /// Every robot in `robots` has discovered all the others (lists their plans as seen).
  bool discovered(const std::vector<RobotId>& robots) const {
    std::lock_guard lock(mutex_);
    for (RobotId r : robots) {
      const mrp::PeerView& p = peers_.at(r);
      if (!p.has_state) return false;
      for (RobotId o : robots) {
        if (o != r && !p.seenOf(o)) return false;
      }
    }
    return true;
  }

  /// Every robot executes its newest plan, made against settled robots above it, every other
  /// robot has seen it, and the plans are pairwise conflict-free: the moment the fleet may start.
  bool converged(const std::vector<RobotId>& robots) const {
    std::lock_guard lock(mutex_);
    for (RobotId r : robots) {
      if (!executesSettledPlan(peers_.at(r)) || !seenByAll(r, robots)) return false;
    }
    for (std::size_t i = 0; i < robots.size(); ++i) {
      for (std::size_t j = i + 1; j < robots.size(); ++j) {
        if (mrp::firstConflict(*peers_.at(robots[i]).latestPlan(),
                               *peers_.at(robots[j]).latestPlan(), 0)) {
          return false;
        }
      }
    }
    return true;
  }

  /// How far the fleet is from the start: robots with a plan, robots that pass the start's
  /// first condition (a settled plan they execute) and its second (a plan every robot has seen).
  struct Readiness {
    int planned = 0, settled = 0, acknowledged = 0;
  };
  Readiness readiness(const std::vector<RobotId>& robots) const {
    std::lock_guard lock(mutex_);
    Readiness out;
    for (RobotId r : robots) {
      if (peers_.at(r).plans.empty()) continue;
      ++out.planned;
      if (executesSettledPlan(peers_.at(r))) ++out.settled;
      if (seenByAll(r, robots)) ++out.acknowledged;
    }
    return out;
  }

  std::map<RobotId, mrp::PeerView> peers() const {
    std::lock_guard lock(mutex_);
    return peers_;
  }
  std::int64_t rejected() const {
    std::lock_guard lock(mutex_);
    return rejected_;
  }

 private:
  // Both with mutex_ held.
  static bool executesSettledPlan(const mrp::PeerView& p) {
    return p.has_state && !p.plans.empty() && p.executing_version == p.latestVersion() &&
           p.reported_latest_version == p.executing_version && p.settled;
  }
  bool seenByAll(RobotId r, const std::vector<RobotId>& robots) const {
    const std::uint32_t latest = peers_.at(r).latestVersion();
    return std::all_of(robots.begin(), robots.end(), [&](RobotId o) {
      if (o == r) return true;
      const mrp::SeenOf* seen = peers_.at(o).seenOf(r);
      return seen != nullptr && seen->plan_version >= latest;
    });
  }

  mutable std::mutex mutex_;
  std::set<RobotId> fleet_;
  mrp::dds::SampleLimits limits_;
  mrp::Grid grid_;
  std::map<RobotId, mrp::PeerView> peers_;
  std::int64_t rejected_ = 0;
  std::unique_ptr<mrp::dds::Subscription<mrp::msg::Reservation>> reservations_;
  std::unique_ptr<mrp::dds::Subscription<mrp::msg::RobotState>> states_;
};

/// Rss and Pss of a process in kB, from /proc/PID/smaps_rollup (0 if unreadable).
std::pair<long, long> memoryKb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/smaps_rollup");
  long rss = 0;
  long pss = 0;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string key;
    long value = 0;
    if (!(fields >> key >> value)) continue;
    if (key == "Rss:") rss = value;
    if (key == "Pss:") pss = value;
  }
  return {rss, pss};
}

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw mrp::InputError(path.string() + ": cannot write");
  out << text;
}

struct RunOptions {
  std::string scenario_file;
  std::size_t agents = 0;
  int step_ms = 0;
  int domain = -1;
  std::string report_file;
  std::string svg_file;
  std::string log_dir;
  std::string agent_exe;
  double start_timeout_s = 0;
  int max_ticks = 0;
  bool quiet = false;
  bool watch_only = false;
  std::vector<std::string> kills;       // "ID:TICK"
  std::string kill_random;              // "COUNT:FROM:TO"
  double loss = -1.0;                   // < 0: the scenario's faults.loss
  std::vector<std::string> partitions;  // "GROUP/GROUP:FROM:TO"
  std::int64_t seed = -1;               // < 0: the scenario's
  bool coordinator = false;             // also from the scenario's coordinator.enabled
  std::string kill_coordinator;         // "launch" or "solving"
  int coordinator_stall_ms = 0;
};

/// Loss probability of each robot's outgoing messages: the scenario's faults.loss entries (the
/// last one naming a robot wins; one without robots applies to all), or --loss for everyone.
/// Dead robots (in `dead`) leave no way from `from` to `goal`. The cell a robot stands in is not
/// in its way, even if a dead robot may be there.
bool cutOffByDead(const mrp::Grid& grid, std::vector<mrp::Cell> dead, mrp::Cell goal,
                  mrp::Cell from) {
  std::erase(dead, from);
  return !mrp::DistanceTable(grid.withBlocked(dead), goal).reachable(from);
}

/// The summary each agent writes when it leaves (nothing for a robot killed before that).
nlohmann::json readSummary(const fs::path& log_dir, RobotId id) {
  std::ifstream file(log_dir / ("robot-" + std::to_string(id) + ".summary.json"));
  if (!file) return {};
  auto summary = nlohmann::json::parse(file, nullptr, false);
  return summary.is_discarded() ? nlohmann::json{} : summary;
}

std::map<RobotId, double> lossPlan(const mrp::Scenario& scenario, const RunOptions& opt) {
  std::map<RobotId, double> loss;
  for (const auto& r : scenario.robots)
    loss[r.id] = 0.0;
  for (const auto& f : scenario.faults.losses) {
    if (f.robots.empty()) {
      for (auto& [id, p] : loss)
        p = f.probability;
    } else {
      for (const RobotId id : f.robots)
        loss[id] = f.probability;
    }
  }
  if (opt.loss >= 0.0) {
    for (auto& [id, p] : loss)
      p = opt.loss;
  }
  return loss;
}

/// Kill schedule (robot id -> tick) from the scenario's faults and the command line.
std::map<RobotId, int> killSchedule(const mrp::Scenario& scenario, const RunOptions& opt) {
  std::map<RobotId, int> kills;
  for (const auto& k : scenario.faults.kills)
    kills[k.robot] = k.tick;
  std::vector<mrp::RandomKillFault> random = scenario.faults.random_kills;
  if (!opt.kill_random.empty()) {
    mrp::RandomKillFault f;
    if (std::sscanf(opt.kill_random.c_str(), "%d:%d:%d", &f.count, &f.from_tick, &f.to_tick) != 3 ||
        f.count < 0 || f.from_tick < 0 || f.to_tick < f.from_tick) {
      throw mrp::InputError("--kill-random: expected COUNT:FROM_TICK:TO_TICK, got '" +
                            opt.kill_random + "'");
    }
    random.push_back(f);
  }
  for (const auto& text : opt.kills) {
    unsigned id = 0;
    int tick = 0;
    if (std::sscanf(text.c_str(), "%u:%d", &id, &tick) != 2 || tick < 0 ||
        scenario.indexOf(id) < 0) {
      throw mrp::InputError("--kill: expected ROBOT_ID:TICK with a robot of the scenario, got '" +
                            text + "'");
    }
    kills[id] = tick;
  }
  // Random victims are drawn with the scenario seed, so a run reproduces.
  std::mt19937_64 rng(scenario.seed);
  for (const auto& f : random) {
    std::vector<RobotId> candidates;
    for (const auto& r : scenario.robots) {
      if (!kills.count(r.id)) candidates.push_back(r.id);
    }
    std::shuffle(candidates.begin(), candidates.end(), rng);
    std::uniform_int_distribution<int> tick(f.from_tick, f.to_tick);
    for (int i = 0; i < f.count && i < static_cast<int>(candidates.size()); ++i)
      kills[candidates[static_cast<std::size_t>(i)]] = tick(rng);
  }
  return kills;
}

int run(const RunOptions& opt) {
  mrp::Scenario scenario = mrp::loadScenario(opt.scenario_file);
  scenario.keepFirstRobots(opt.agents);
  if (opt.step_ms > 0) scenario.step_ms = opt.step_ms;
  if (opt.seed >= 0) scenario.seed = static_cast<std::uint64_t>(opt.seed);
  // Partitions from the command line go to the agents as flags; the scenario's they read.
  std::vector<mrp::PartitionFault> partitions = scenario.faults.partitions;
  for (const std::string& text : opt.partitions)
    partitions.push_back(mrp::parsePartition(text, scenario));
  int last_partition_tick = 0;
  for (const auto& p : partitions)
    last_partition_tick = std::max(last_partition_tick, p.to_tick);
  const mrp::Instance instance = scenario.instance();
  const std::size_t n = scenario.robots.size();
  const std::map<RobotId, int> kill_schedule = killSchedule(scenario, opt);
  const std::map<RobotId, double> loss_plan = lossPlan(scenario, opt);
  std::map<RobotId, int> killed;  // robot -> tick it was killed
  const DomainLock domain(opt.domain);
  const fs::path log_dir =
      opt.log_dir.empty() ? fs::temp_directory_path() / ("mrp-run-" + std::to_string(::getpid()))
                          : fs::path(opt.log_dir);
  fs::create_directories(log_dir);
  for (const auto& r : scenario.robots) {
    if (opt.watch_only) break;  // the agents own their logs
    fs::remove(log_dir / ("robot-" + std::to_string(r.id) + ".log"));
    fs::remove(log_dir / ("robot-" + std::to_string(r.id) + ".summary.json"));
  }
  const std::string exe = opt.agent_exe.empty()
                              ? (fs::canonical("/proc/self/exe").parent_path().parent_path() /
                                 "robot_agent" / "robot_agent")
                                    .string()
                              : opt.agent_exe;
  if (!fs::exists(exe))
    throw mrp::InputError(exe + ": robot_agent executable not found (use --agent-exe)");

  mrp::dds::ParticipantConfig pc;
  pc.domain = domain.domain();
  pc.name = "mrp_runner";
  pc.participant_id = 0;
  pc.step_ms = scenario.step_ms;
  pc.max_robots = static_cast<int>(n) + 8;
  double link_loss = 0.0;
  for (const auto& [id, p] : loss_plan)
    link_loss = std::max(link_loss, p);
  pc.link_loss = link_loss;
  mrp::dds::Participant participant(pc);
  Monitor monitor(participant, scenario);
  auto* control = participant.createWriter(mrp::dds::kControlTopic);

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::vector<Child> children;
  const bool coordinated = scenario.coordinator.enabled || opt.coordinator;
  // Agents wait this long for the coordinator's plans before planning by themselves.
  const int coordinator_wait_ms = scenario.coordinator.collect_ms +
                                  scenario.coordinator.deadline_ms + opt.coordinator_stall_ms +
                                  2000 + 40 * static_cast<int>(n);
  const auto agentArgs = [&](const mrp::RobotSpec& r, bool late) {
    std::vector<std::string> args{exe,
                                  "--scenario",
                                  fs::absolute(opt.scenario_file).string(),
                                  "--robot",
                                  std::to_string(r.id),
                                  "--domain",
                                  std::to_string(domain.domain()),
                                  "--log-dir",
                                  log_dir.string(),
                                  "--fleet",
                                  std::to_string(n),
                                  "--step-ms",
                                  std::to_string(scenario.step_ms)};
    if (late) args.push_back("--join-late");
    if (coordinated) {
      args.insert(args.end(),
                  {"--coordinated", "--coordinator-wait-ms", std::to_string(coordinator_wait_ms)});
    }
    for (const std::string& text : opt.partitions)
      args.insert(args.end(), {"--partition", text});
    if (link_loss > 0.0) args.insert(args.end(), {"--link-loss", std::to_string(link_loss)});
    if (const double p = loss_plan.at(r.id); p > 0.0) {
      args.insert(args.end(), {"--loss", std::to_string(p), "--loss-seed",
                               std::to_string(scenario.seed * 1000003ull + r.id)});
    }
    return args;
  };
  const auto launch = [&](const mrp::RobotSpec& r, bool late) {
    if (opt.watch_only) return;  // the agents run elsewhere (e.g. one container each)
    children.push_back(
        {r.id, spawn(agentArgs(r, late), log_dir / ("robot-" + std::to_string(r.id) + ".out")),
         false, 0});
  };
  const auto reap = [&] {
    for (auto& c : children) {
      if (!c.exited && ::waitpid(c.pid, &c.status, WNOHANG) == c.pid) c.exited = true;
    }
  };
  const auto stopAll = [&](double grace_s) {
    mrp::msg::Control stop;
    stop.command(1);
    control->write(&stop);
    // An overloaded fleet may not hear the STOP in time: SIGTERM after half the grace still
    // lets each agent write its logs and summary before the SIGKILL at the end.
    const auto term_at = Clock::now() + std::chrono::duration<double>(grace_s / 2);
    const auto until = Clock::now() + std::chrono::duration<double>(grace_s);
    bool termed = false;
    for (;;) {
      reap();
      if (std::all_of(children.begin(), children.end(), [](const Child& c) { return c.exited; }))
        break;
      if (!termed && Clock::now() >= term_at) {
        termed = true;
        for (auto& c : children) {
          if (!c.exited) ::kill(c.pid, SIGTERM);
        }
      }
      if (Clock::now() >= until) {
        for (auto& c : children) {
          if (!c.exited) ::kill(c.pid, SIGKILL);
        }
        for (auto& c : children) {
          if (!c.exited) ::waitpid(c.pid, &c.status, 0), c.exited = true;
        }
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  };

  const auto launched_at = Clock::now();
  std::vector<RobotId> initial;
  for (const auto& r : scenario.robots) {
    if (r.launch_tick == 0) {
      launch(r, false);
      initial.push_back(r.id);
    }
  }
  const fs::path coordinator_out = log_dir / "coordinator.out";
  bool coordinator_killed = false;
  if (coordinated && !opt.watch_only) {
    std::vector<std::string> args{(fs::canonical("/proc/self/exe").parent_path().parent_path() /
                                   "coordinator" / "coordinator")
                                      .string(),
                                  "--scenario",
                                  fs::absolute(opt.scenario_file).string(),
                                  "--domain",
                                  std::to_string(domain.domain()),
                                  "--fleet",
                                  std::to_string(n),
                                  "--step-ms",
                                  std::to_string(scenario.step_ms)};
    if (opt.coordinator_stall_ms > 0)
      args.insert(args.end(), {"--stall-ms", std::to_string(opt.coordinator_stall_ms)});
    children.push_back({0, spawn(args, coordinator_out), false, 0, true});
  }
  // Fault injection: SIGKILL the coordinator at once, or once it says it is solving.
  const auto killCoordinatorIfDue = [&] {
    if (opt.kill_coordinator.empty() || coordinator_killed) return;
    for (auto& c : children) {
      if (!c.coordinator || c.exited) continue;
      bool due = opt.kill_coordinator == "launch";
      if (!due) {
        std::ifstream out(coordinator_out);
        const std::string text((std::istreambuf_iterator<char>(out)), {});
        due = text.find("solving") != std::string::npos;
      }
      if (due) {
        ::kill(c.pid, SIGKILL);
        coordinator_killed = true;
      }
    }
  };
  killCoordinatorIfDue();
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  const auto progress = [&](const std::string& line, bool final_line) {
    if (opt.quiet) return;
    if (tty)
      std::cerr << "\r" << line << "\033[K" << (final_line ? "\n" : "") << std::flush;
    else
      std::cerr << line << "\n";
  };

  // Phase 1: discovery and planning until the fleet has acknowledged conflict-free plans.
  const double start_timeout =
      opt.start_timeout_s > 0 ? opt.start_timeout_s : 30.0 + 0.5 * static_cast<double>(n);
  double discovery_s = -1;
  double planned_s = -1;
  std::string failure;
  bool tick_limit_reached = false;  // the run was stopped, which alone is no failure (below)
  for (int polls = 0;; ++polls) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - launched_at).count();
    if (discovery_s < 0 && monitor.discovered(initial)) discovery_s = elapsed;
    if (monitor.converged(initial)) {
      planned_s = elapsed;
      break;
    }
    reap();
    if (g_interrupted) failure = "interrupted";
    for (const auto& c : children) {
      if (c.exited && !c.coordinator)
        failure = "robot " + std::to_string(c.robot) + " exited before the start";
    }
    killCoordinatorIfDue();
    if (elapsed > start_timeout)
      failure = "no acknowledged conflict-free plan for every robot within " +
                std::to_string(static_cast<int>(start_timeout)) + " s";
    if (!failure.empty()) break;
    if (polls % 25 == 0) {
      const auto ready = monitor.readiness(initial);
      progress("planning: " + std::to_string(ready.planned) + "/" + std::to_string(n) + " plans, " +
                   std::to_string(ready.settled) + " settled, " +
                   std::to_string(ready.acknowledged) + " seen by all, " +
                   std::to_string(static_cast<int>(elapsed)) + " s",
               false);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  // Memory of every agent at the moment the fleet is planned (discovery done, plans held).
  nlohmann::json memory = nlohmann::json::object();
  if (failure.empty() && !children.empty()) {
    long rss_sum = 0, pss_sum = 0, rss_max = 0, pss_max = 0, count = 0;
    for (const auto& c : children) {
      if (c.coordinator || c.exited) continue;
      const auto [rss, pss] = memoryKb(c.pid);
      rss_sum += rss;
      pss_sum += pss;
      rss_max = std::max(rss_max, rss);
      pss_max = std::max(pss_max, pss);
      ++count;
    }
    count = std::max(count, 1L);
    memory = {{"rss_kb_mean", rss_sum / count},
              {"rss_kb_max", rss_max},
              {"pss_kb_mean", pss_sum / count},
              {"pss_kb_max", pss_max}};
  }

  int max_ticks = opt.max_ticks > 0 ? opt.max_ticks : scenario.max_ticks;
  int final_tick = -1;
  std::uint64_t epoch = 0;
  if (failure.empty()) {
    int planned_makespan = 0;
    for (const auto& [id, p] : monitor.peers()) {
      if (const mrp::TimedPath* plan = p.latestPlan()) {
        planned_makespan = std::max(planned_makespan, plan->arrivalTick());
      }
    }
    if (max_ticks == 0) {
      // Every move waits for messages both ways, so loss slows execution.
      max_ticks = static_cast<int>((2 * planned_makespan + 40 + static_cast<int>(n)) /
                                   ((1.0 - link_loss) * (1.0 - link_loss))) +
                  last_partition_tick;
    }
    // Phase 2: GO, a little ahead so every robot hears it before tick 0.
    epoch = unixMs() + static_cast<std::uint64_t>(std::max(500, 2 * scenario.step_ms));
    mrp::msg::Control go;
    go.command(0);
    go.epoch_ms(epoch);
    go.step_ms(scenario.step_ms);
    control->write(&go);
    std::vector<bool> launched(n, false);
    int all_arrived_since = -1;
    bool tasks_all_done = false;
    int last_shown = -2;  // the tick of the last progress line
    std::set<mrp::Cell> dead_cells;
    // Cut off or not, per survivor and the cell it was in, for the dead cells of the time: the
    // loop polls every 20 ms, and a BFS per waiting robot each time is waste.
    std::map<RobotId, std::pair<mrp::Cell, bool>> cut_off;
    for (;;) {
      const std::uint64_t now_ms = unixMs();
      const int tick =
          now_ms < epoch
              ? -1
              : static_cast<int>((now_ms - epoch) / static_cast<std::uint64_t>(scenario.step_ms));
      for (std::size_t i = 0; i < n; ++i) {
        const auto& r = scenario.robots[i];
        if (r.launch_tick > 0 && !launched[i] && tick >= r.launch_tick) {
          launched[i] = true;
          launch(r, true);
        }
      }
      for (auto& [id, at] : kill_schedule) {
        if (tick < at || killed.count(id)) continue;
        for (auto& c : children) {
          if (c.robot == id && !c.coordinator && !c.exited) {
            ::kill(c.pid, SIGKILL);  // no goodbye: the robot stops where it is
            ::waitpid(c.pid, &c.status, 0);
            c.exited = true;
            killed[id] = tick;
          }
        }
      }
      const auto peers = monitor.peers();
      // Where the agents believe the dead robots may be, by the same rule they use.
      std::set<mrp::Cell> now_dead;
      for (const auto& [id, t] : killed) {
        for (const mrp::Cell c : peers.at(id).deadCells())
          now_dead.insert(c);
      }
      if (now_dead != dead_cells) cut_off.clear();
      dead_cells = std::move(now_dead);
      int arrived = 0;
      int waiting = 0;
      std::uint32_t versions = 0;
      for (const auto& [id, p] : peers) {
        versions += p.latestVersion();
        if (killed.count(id) || !p.has_state) continue;
        // A survivor whose goal is held for ever by a dead robot, or that dead robots cut off
        // from it, can never arrive.
        const mrp::Cell goal = instance.agents[static_cast<std::size_t>(scenario.indexOf(id))].goal;
        bool done = p.status == mrp::PeerStatus::Arrived || dead_cells.count(goal) > 0;
        if (!done && !dead_cells.empty() && p.cell != mrp::kNoCell) {
          auto& [at, cut] = cut_off.try_emplace(id, mrp::kNoCell, false).first->second;
          if (at != p.cell) {
            at = p.cell;
            cut = cutOffByDead(instance.grid, {dead_cells.begin(), dead_cells.end()}, goal, p.cell);
          }
          done = cut;
        }
        arrived += done;
        waiting += p.status == mrp::PeerStatus::Waiting || p.status == mrp::PeerStatus::Planning;
      }
      const bool everyone_launched =
          std::all_of(scenario.robots.begin(), scenario.robots.end(),
                      [&](const auto& r) { return r.launch_tick <= std::max(tick, 0); });
      // With tasks, arriving at the parking goals is not enough: every task must be done.
      if (!scenario.tasks.empty() && tick != last_shown &&
          arrived + static_cast<int>(killed.size()) == static_cast<int>(n)) {
        const auto done = mrp::runner::taskCompletions(log_dir);
        std::vector<mrp::runner::SurvivorView> survivors;
        for (const auto& [id, p] : peers)
          if (!killed.count(id) && p.cell != mrp::kNoCell) survivors.push_back({p.cell, {}});
        const auto impossible = mrp::runner::impossibleTasks(
            scenario, done, {dead_cells.begin(), dead_cells.end()}, survivors);
        tasks_all_done = done.size() + impossible.size() == scenario.tasks.size();
      }
      if (arrived + static_cast<int>(killed.size()) == static_cast<int>(n) && everyone_launched &&
          (scenario.tasks.empty() || tasks_all_done)) {
        if (all_arrived_since < 0) all_arrived_since = tick;
      } else {
        all_arrived_since = -1;
      }
      if (tick != last_shown) {
        last_shown = tick;
        progress("tick " + std::to_string(tick) + " | arrived " + std::to_string(arrived) + "/" +
                     std::to_string(n) + " | replans " +
                     std::to_string(versions >= n ? versions - n : 0) + " | waiting " +
                     std::to_string(waiting),
                 false);
      }
      reap();
      if (all_arrived_since >= 0 && tick >= all_arrived_since + 2) {
        final_tick = tick;
        break;
      }
      if (tick > max_ticks) {
        failure = "tick limit " + std::to_string(max_ticks) + " reached before every robot arrived";
        tick_limit_reached = true;
        final_tick = tick;
        break;
      }
      if (g_interrupted) {
        failure = "interrupted";
        final_tick = tick;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  progress(failure.empty() ? "all robots arrived at tick " + std::to_string(final_tick)
                           : "stopping: " + failure,
           true);
  stopAll(g_interrupted ? 1.0 : 5.0);

  // The executed logs are the ground truth.
  int horizon = std::max(final_tick, 0);
  std::vector<mrp::TrajectoryLog> logs;
  for (const auto& r : scenario.robots) {
    const fs::path file = log_dir / ("robot-" + std::to_string(r.id) + ".log");
    if (!fs::exists(file)) {
      logs.push_back({r.id, instance.grid.cellOf(r.start), instance.grid.cellOf(r.goal), {}});
      continue;
    }
    logs.push_back(mrp::readTrajectoryLog(file));
    if (!logs.back().entries.empty()) horizon = std::max(horizon, logs.back().entries.back().tick);
  }
  std::vector<mrp::Path> executed;
  for (const auto& log : logs)
    executed.push_back(mrp::executedPath(log, horizon));
  const auto conflicts = mrp::findConflicts(executed, instance.grid.size());

  const auto final_peers = monitor.peers();
  nlohmann::json robots = nlohmann::json::array();
  int arrived = 0;
  int killed_count = 0;
  int excused_count = 0;
  std::int64_t soc = 0;
  std::int64_t planned_soc = 0;
  int makespan = 0;
  nlohmann::json totals_agent{
      {"rtps_messages_out", 0}, {"rtps_messages_dropped", 0}, {"rtps_messages_partitioned", 0},
      {"replans", 0},           {"waiting_ticks", 0},         {"messages_sent", 0},
      {"messages_received", 0}, {"rejected_samples", 0},      {"planning_time_s", 0.0}};
  // Where the others believe each dead robot may be (mrp::PeerView::deadCells), and its last
  // logged cell: a survivor cut off from its goal by these is excused.
  std::vector<mrp::Cell> dead_cells;
  // Survivors heard the dead over lossy links and may believe them in other cells than we do
  // (one further along its plan, say). A survivor's belief is taken if each cell lies on a
  // plan the dead robot published or on its executed path.
  std::set<mrp::Cell> dead_could_be;
  for (const auto& [id, t] : killed) {
    const std::vector<mrp::Cell> cells = final_peers.at(id).deadCells();
    dead_cells.insert(dead_cells.end(), cells.begin(), cells.end());
    const mrp::Path& walked = executed[static_cast<std::size_t>(scenario.indexOf(id))];
    dead_cells.push_back(walked.back());
    dead_could_be.insert(walked.begin(), walked.end());
    for (const auto& [version, plan] : final_peers.at(id).plans)
      dead_could_be.insert(plan.cells.begin(), plan.cells.end());
  }
  std::map<RobotId, nlohmann::json> summaries;
  for (const auto& r : scenario.robots)
    summaries[r.id] = readSummary(log_dir, r.id);
  const auto believedDead = [&](RobotId id) {
    std::vector<mrp::Cell> cells;
    const nlohmann::json& summary = summaries.at(id);
    if (!summary.is_object()) return cells;
    for (const auto& c : summary.value("dead_cells", nlohmann::json::array())) {
      if (c.is_number_integer() && dead_could_be.count(c.get<mrp::Cell>()))
        cells.push_back(c.get<mrp::Cell>());
    }
    return cells;
  };
  int adopted_coordinated = 0;  // robots that started on the coordinator's plan
  std::int64_t coordinator_soc = -1;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& r = scenario.robots[i];
    const mrp::Agent& a = instance.agents[i];
    const mrp::Path& path = executed[i];
    const bool at_goal = !path.empty() && path.back() == a.goal;
    const bool was_killed = killed.count(r.id) > 0;
    // Excused: a survivor whose goal a dead robot holds for ever, or cut off by dead robots.
    bool excused = false;
    if (!was_killed && !at_goal && !path.empty() && path.back() != mrp::kNoCell) {
      std::vector<mrp::Cell> blocked = dead_cells;
      const std::vector<mrp::Cell> believed = believedDead(r.id);
      blocked.insert(blocked.end(), believed.begin(), believed.end());
      excused = cutOffByDead(instance.grid, std::move(blocked), a.goal, path.back());
    }
    const int cost = at_goal && !was_killed ? mrp::pathCost(path) : -1;
    arrived += at_goal && !was_killed;  // a robot killed on its goal counts as killed
    killed_count += was_killed;
    excused_count += excused;
    if (cost >= 0) {
      soc += cost;
      makespan = std::max(makespan, cost);
    }
    nlohmann::json robot{{"id", r.id},
                         {"start", mrp::pointJson(instance.grid, a.start)},
                         {"goal", mrp::pointJson(instance.grid, a.goal)},
                         {"status", was_killed ? "killed"
                                    : at_goal  ? "arrived"
                                    : excused  ? "goal_unreachable"
                                               : "not_arrived"},
                         {"arrival_tick", cost}};
    if (const mrp::TimedPath* plan = final_peers.at(r.id).latestPlan()) {
      robot["plan_version"] = final_peers.at(r.id).latestVersion();
      robot["planned_arrival_tick"] = plan->arrivalTick();
      planned_soc += plan->arrivalTick();
    }
    if (const nlohmann::json& summary = summaries.at(r.id); summary.is_object()) {
      for (const char* key :
           {"rtps_messages_out", "rtps_messages_dropped", "rtps_messages_partitioned", "replans",
            "waiting_ticks", "messages_sent", "messages_received", "rejected_samples"}) {
        robot[key] = summary.value(key, 0);
        totals_agent[key] = totals_agent[key].get<std::int64_t>() + summary.value(key, 0);
      }
      robot["planning_time_s"] = summary.value("planning_time_s", 0.0);
      if (coordinated) {
        robot["coordinated_plan"] = summary.value("coordinated_plan", false);
        adopted_coordinated += summary.value("coordinated_plan", false);
        if (summary.value("coordinator_solution_soc", -1) >= 0)
          coordinator_soc = summary.value("coordinator_solution_soc", -1);
      }
      totals_agent["planning_time_s"] =
          totals_agent["planning_time_s"].get<double>() + summary.value("planning_time_s", 0.0);
    }
    if (was_killed) robot["kill_tick"] = killed.at(r.id);
    robots.push_back(std::move(robot));
  }
  // Detection latency of each kill, as seen by every survivor that noticed it.
  std::vector<int> latencies;
  for (const auto& [id, summary] : summaries) {
    if (!summary.is_object()) continue;
    for (const auto& d : summary.value("dead_peers_detected", nlohmann::json::array())) {
      const auto it = killed.find(d.value("robot", 0u));
      if (it != killed.end()) latencies.push_back(d.value("tick", 0) - it->second);
    }
  }
  nlohmann::json conflict_lines = nlohmann::json::array();
  for (const auto& c : conflicts) {
    if (conflict_lines.size() < 50) conflict_lines.push_back(mrp::describe(c, instance));
  }
  // Every task done exactly once (the market's invariant, DESIGN.md 5), from the task logs.
  const std::map<std::uint32_t, int> completions = mrp::runner::taskCompletions(log_dir);
  std::vector<mrp::runner::SurvivorView> survivors;
  for (std::size_t i = 0; i < n; ++i) {
    const RobotId id = scenario.robots[i].id;
    if (!killed.count(id) && !executed[i].empty() && executed[i].back() != mrp::kNoCell)
      survivors.push_back({executed[i].back(), believedDead(id)});
  }
  const std::set<std::uint32_t> impossible =
      mrp::runner::impossibleTasks(scenario, completions, dead_cells, survivors);
  int tasks_done = 0;
  int tasks_lost = 0;
  int tasks_doubled = 0;
  nlohmann::json tasks_impossible = nlohmann::json::array();
  for (const mrp::TaskSpec& t : scenario.tasks) {
    const auto it = completions.find(t.id);
    const int times = it == completions.end() ? 0 : it->second;
    tasks_done += times >= 1;
    tasks_lost += times == 0 && !impossible.count(t.id);
    tasks_doubled += times > 1;
    if (impossible.count(t.id)) tasks_impossible.push_back(t.id);
  }
  // The tick limit only stops a run: a survivor that a dead robot cut off from its goal in its
  // own view of the dead (not ours) kept the run going until then, and is excused here.
  const bool success = (failure.empty() || tick_limit_reached) &&
                       arrived + killed_count + excused_count == static_cast<int>(n) &&
                       conflicts.empty() && tasks_lost == 0 && tasks_doubled == 0;
  if (success) failure.clear();
  nlohmann::json detection{{"detections", latencies.size()}};
  if (!latencies.empty()) {
    detection["mean_ticks"] = std::accumulate(latencies.begin(), latencies.end(), 0.0) /
                              static_cast<double>(latencies.size());
    detection["max_ticks"] = *std::max_element(latencies.begin(), latencies.end());
  }
  nlohmann::json report{{"scenario", scenario.name},
                        {"map", scenario.map_source},
                        {"robots_count", n},
                        {"domain", domain.domain()},
                        {"step_ms", scenario.step_ms},
                        {"log_dir", log_dir.string()},
                        {"success", success},
                        {"failure", failure},
                        {"discovery_s", discovery_s},
                        {"planned_s", planned_s},
                        {"final_tick", final_tick},
                        {"arrived", arrived},
                        {"killed", killed_count},
                        {"goal_unreachable", excused_count},
                        {"dead_detection_latency", detection},
                        {"collisions", conflicts.size()},
                        {"tasks", scenario.tasks.size()},
                        {"tasks_done", tasks_done},
                        {"tasks_lost", tasks_lost},
                        {"tasks_impossible", tasks_impossible},
                        {"tasks_doubled", tasks_doubled},
                        {"conflicts", conflict_lines},
                        {"sum_of_costs", soc},
                        {"makespan", makespan},
                        {"planned_sum_of_costs", planned_soc},
                        {"runner_rejected_samples", monitor.rejected()},
                        {"agent_memory", memory},
                        {"robots", robots}};
  report.update(totals_agent);
  if (!scenario.tasks.empty()) report["market"] = mrp::runner::marketFigures(scenario, log_dir);
  if (coordinated) {
    std::ifstream out(coordinator_out);
    std::vector<std::string> said;
    for (std::string line; std::getline(out, line);)
      said.push_back(line);
    report["coordinator"] = {{"killed", coordinator_killed},
                             {"robots_on_its_plan", adopted_coordinated},
                             {"solution_sum_of_costs", coordinator_soc},
                             {"output", said}};
  }
  if (!opt.report_file.empty()) writeFile(opt.report_file, report.dump(2) + "\n");
  if (!opt.svg_file.empty()) {
    mrp::SvgOptions svg;
    svg.title = scenario.name + ": " + std::to_string(n) + " agents, executed, collisions " +
                std::to_string(conflicts.size()) + ", sum of costs " + std::to_string(soc);
    svg.tick_ms = std::min(400, scenario.step_ms);
    std::vector<mrp::Path> drawn;
    for (const auto& p : executed) {
      mrp::Path d = p;
      // Off-map ticks of late robots are drawn at their start.
      for (auto& c : d)
        if (c == mrp::kNoCell) c = instance.agents[drawn.size()].start;
      mrp::trimTrailingWaits(d);
      drawn.push_back(std::move(d));
    }
    writeFile(opt.svg_file, mrp::renderSvg(instance, drawn, svg));
  }
  std::cout << "scenario " << scenario.name << ": " << n << " agent processes, domain "
            << domain.domain() << "\n"
            << "start    discovery " << discovery_s << " s, acknowledged plans " << planned_s
            << " s after launch\n"
            << "result   " << arrived << "/" << n << " arrived, collisions " << conflicts.size()
            << ", sum of costs " << soc << " (planned " << planned_soc << "), makespan " << makespan
            << ", replans " << totals_agent["replans"] << "\n";
  if (coordinated) {
    std::cout << "coord    " << adopted_coordinated << "/" << n
              << " robots started on the coordinator's plan"
              << (coordinator_soc >= 0 ? ", its sum of costs " + std::to_string(coordinator_soc)
                                       : "")
              << (coordinator_killed ? " (coordinator killed)" : "") << "\n";
  }
  if (!kill_schedule.empty()) {
    std::cout << "faults   killed " << killed_count << ", survivors whose goal became unreachable "
              << excused_count << ", dead-peer detections " << latencies.size();
    if (!latencies.empty())
      std::cout << " (mean latency " << detection["mean_ticks"].get<double>() << " ticks)";
    std::cout << "\n";
  }
  if (!scenario.tasks.empty()) {
    std::cout << "tasks    " << tasks_done << "/" << scenario.tasks.size() << " done, lost "
              << tasks_lost << ", done twice " << tasks_doubled
              << ", made impossible by dead robots " << tasks_impossible.size() << "\n";
    const auto& m = report["market"];
    std::cout << "market   allocation cost " << m["executed_cost"] << " (initial "
              << m["initial_cost"] << ", in-process market " << m["in_process_cost"];
    if (m.contains("optimum")) std::cout << ", one-task-per-robot optimum " << m["optimum"];
    std::cout << "), trades " << m["trades"] << ", market messages " << m["messages"]
              << ", slowest robot quiet after " << m["slowest_quiet_s"] << " s\n";
  }
  if (!failure.empty()) std::cout << "failure  " << failure << "\n";
  for (const auto& line : conflict_lines)
    std::cout << "  " << line.get<std::string>() << "\n";
  if (!opt.report_file.empty()) std::cout << "report   " << opt.report_file << "\n";
  if (!opt.svg_file.empty()) std::cout << "picture  " << opt.svg_file << "\n";
  std::cout << "logs     " << log_dir.string() << "\n";
  if (g_interrupted) return 130;
  return success ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run a scenario with one robot_agent process per robot and check what they did"};
  RunOptions opt;
  app.add_option("scenario", opt.scenario_file, "Scenario YAML file")->required();
  app.add_option("--agents", opt.agents, "Use only the first N robots")->check(CLI::PositiveNumber);
  app.add_option("--step-ms", opt.step_ms, "Tick length (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  app.add_option("--domain", opt.domain, "DDS domain id (default: a free one)")
      ->check(CLI::Range(0, 232));
  app.add_option("--report", opt.report_file, "Write the JSON report here");
  app.add_option("--svg", opt.svg_file, "Write an animated SVG of the executed paths here");
  app.add_option("--log-dir", opt.log_dir, "Where agents write their logs (default: a temp dir)");
  app.add_option("--agent-exe", opt.agent_exe,
                 "robot_agent executable (default: next to this build)");
  app.add_option("--start-timeout", opt.start_timeout_s,
                 "Seconds allowed for discovery and planning");
  app.add_option("--max-ticks", opt.max_ticks,
                 "Tick limit of the run (default: derived from the plans)");
  app.add_flag("--quiet", opt.quiet, "No progress line");
  app.add_option("--kill", opt.kills,
                 "SIGKILL robot ID when tick TICK starts (ID:TICK, repeatable)");
  app.add_option(
      "--kill-random", opt.kill_random,
      "SIGKILL COUNT random robots (scenario seed) at ticks in [FROM, TO] (COUNT:FROM:TO)");
  app.add_option("--loss", opt.loss,
                 "Every agent drops each outgoing RTPS message with this probability")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--partition", opt.partitions,
                 "Robots in different groups cannot hear each other from tick FROM to TO "
                 "(GROUP/GROUP[/...]:FROM:TO, GROUP = id,id,...; repeatable)");
  app.add_option("--seed", opt.seed, "Seed of random kills and loss (default: the scenario's)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--coordinator", opt.coordinator,
               "Launch the CBS coordinator (also: the scenario's coordinator.enabled)");
  app.add_option("--kill-coordinator", opt.kill_coordinator,
                 "SIGKILL the coordinator right after its launch, or once it is solving")
      ->check(CLI::IsMember({"launch", "solving"}));
  app.add_option("--coordinator-stall-ms", opt.coordinator_stall_ms,
                 "Fault injection: the coordinator waits this long before solving")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--watch-only", opt.watch_only,
               "Launch nothing: watch agents started elsewhere (give them the same --log-dir)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return mrp::guardedMain([&] { return run(opt); });
}
