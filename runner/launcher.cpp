#include "launcher.hpp"

#include <fcntl.h>
#include <sched.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "mrp/input_error.hpp"
#include "mrp/logging.hpp"

namespace mrp::runner {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kFirstPicked = 100, kPickable = 133;

/// Starts `args` with its output to `output`, on its test host `netns` if given.
pid_t spawn(const std::vector<std::string>& args, const fs::path& output,
            const std::string& netns = "") {
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    // The agent dies with the runner, whatever kills the runner.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (!netns.empty() && !TestHosts::tryEnter(netns)) {
      std::perror("setns");
      ::_exit(126);
    }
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
    ::execvp(argv[0], argv.data());
    std::perror("execvp");
    ::_exit(127);
  }
  return pid;
}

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

std::string robotFile(RobotId id, const char* suffix) {
  return "robot-" + std::to_string(id) + suffix;
}

}  // namespace

DomainLock::DomainLock(int requested) {
  const int first = requested >= 0 ? requested : static_cast<int>(::getpid() % kPickable);
  for (int i = 0; i < (requested >= 0 ? 1 : kPickable); ++i) {
    const int d = requested >= 0 ? requested : kFirstPicked + (first + i) % kPickable;
    const std::string path = domainLockPath(d);
    fd_ = ::open(path.c_str(), O_CREAT | O_RDWR, 0666);
    if (fd_ >= 0 && ::flock(fd_, LOCK_EX | LOCK_NB) == 0) {
      domain_ = d;
      return;
    }
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  throw InputError(requested >= 0
                       ? "domain " + std::to_string(requested) + " is in use by another mrp-run"
                       : "no free DDS domain id");
}

DomainLock::~DomainLock() {
  if (fd_ >= 0) ::close(fd_);
}

Launcher::Launcher(const ResolvedRun& run, const std::string& agent_exe, bool watch_only)
    : run_(run),
      run_file_(run.settings.log_dir / "run.json"),
      bin_dir_(fs::canonical("/proc/self/exe").parent_path().parent_path()),
      agent_exe_(agent_exe.empty() ? (bin_dir_ / "robot_agent" / "robot_agent").string()
                                   : agent_exe),
      watch_only_(watch_only) {
  fs::create_directories(run.settings.log_dir);
  for (const auto& r : run.scenario.robots) {
    if (watch_only) break;  // the agents own their logs
    fs::remove(run.settings.log_dir / robotFile(r.id, ".log"));
    fs::remove(run.settings.log_dir / robotFile(r.id, ".summary.json"));
  }
  if (!fs::exists(agent_exe_))
    throw InputError(agent_exe_ + ": robot_agent executable not found (use --agent-exe)");
  saveRunSettings(run.settings, run_file_);
}

void Launcher::launchAgent(RobotId robot) {
  if (watch_only_) return;  // the agents run elsewhere (e.g. one container each)
  const pid_t pid =
      spawn({agent_exe_, "--run", run_file_.string(), "--robot", std::to_string(robot)},
            run_.settings.log_dir / robotFile(robot, ".out"),
            hosts_ != nullptr ? hosts_->plan().namespaceOf(robot) : "");
  spdlog::debug("robot {}: agent started, pid {}", robot, pid);
  children_.push_back({robot, pid, false, 0, Kind::Agent});
}

void Launcher::useHosts(TestHosts& hosts) {
  hosts_ = &hosts;
  kernel_faults_ = std::make_unique<KernelFaults>(run_, hosts);
}

void Launcher::networkFaultsAt(int tick) {
  if (kernel_faults_) kernel_faults_->at(tick);
}

nlohmann::json Launcher::networkFaults() const {
  return kernel_faults_ ? kernel_faults_->report() : nlohmann::json();
}

fs::path Launcher::coordinatorOutput() const {
  return run_.settings.log_dir / "coordinator.out";
}

void Launcher::launchCoordinator(const std::string& log_level) {
  if (watch_only_) return;
  const pid_t pid =
      spawn({(bin_dir_ / "coordinator" / "coordinator").string(), "--run", run_file_.string(),
             "--log-level", log_level},
            coordinatorOutput(),
            hosts_ != nullptr ? hosts_->plan().namespaceOf(HostRole::Coordinator) : "");
  spdlog::debug("coordinator started, pid {}", pid);
  children_.push_back({0, pid, false, 0, Kind::Coordinator});
}

fs::path Launcher::discoveryServerOutput() const {
  return run_.settings.log_dir / "discovery-server.out";
}

void Launcher::launchDiscoveryServer() {
  const std::string& address = run_.settings.network.servers.at(0);
  const auto colon = address.find(':');
  const pid_t pid =
      spawn({"fast-discovery-server", "-i", "0", "-l", address.substr(0, colon), "-p",
             address.substr(colon + 1)},
            discoveryServerOutput(),
            hosts_ != nullptr ? hosts_->plan().namespaceOf(HostRole::DiscoveryServer) : "");
  spdlog::debug("discovery server started at {}, pid {}", address, pid);
  children_.push_back({0, pid, false, 0, Kind::DiscoveryServer});
}

void Launcher::reap() {
  for (auto& c : children_) {
    if (!c.exited && ::waitpid(c.pid, &c.status, WNOHANG) == c.pid) c.exited = true;
  }
}

std::optional<RobotId> Launcher::exitedAgent() const {
  std::optional<RobotId> out;
  for (const auto& c : children_) {
    if (c.exited && c.kind == Kind::Agent) out = c.robot;
  }
  return out;
}

bool Launcher::kill(RobotId robot) {
  bool killed = false;
  for (auto& c : children_) {
    if (c.robot == robot && c.kind == Kind::Agent && !c.exited) {
      // On a test host the whole host crashes: every process in its namespace.
      if (hosts_ != nullptr) hosts_->crash(robot);
      ::kill(c.pid, SIGKILL);
      ::waitpid(c.pid, &c.status, 0);
      c.exited = true;
      killed = true;
    }
  }
  return killed;
}

bool Launcher::killCoordinatorIfDue(const std::string& when) {
  if (when.empty() || coordinator_killed_) return coordinator_killed_;
  for (auto& c : children_) {
    if (c.kind != Kind::Coordinator || c.exited) continue;
    bool due = when == "launch";
    if (!due) {
      std::ifstream out(coordinatorOutput());
      const std::string text((std::istreambuf_iterator<char>(out)), {});
      due = text.find("solving") != std::string::npos;
    }
    if (due) {
      ::kill(c.pid, SIGKILL);
      coordinator_killed_ = true;
      spdlog::info("coordinator killed ({})", when);
    }
  }
  return coordinator_killed_;
}

void Launcher::signalRunning(int signal) {
  for (auto& c : children_) {
    if (!c.exited) ::kill(c.pid, signal);
  }
}

void Launcher::stopAll(double grace_s) {
  // An overloaded fleet may not hear the STOP in time: SIGTERM after half the grace still
  // lets each agent write its logs and summary before the SIGKILL at the end.
  const auto term_at = Clock::now() + std::chrono::duration<double>(grace_s / 2);
  const auto until = Clock::now() + std::chrono::duration<double>(grace_s);
  bool termed = false;
  for (;;) {
    reap();
    if (std::all_of(children_.begin(), children_.end(), [](const Child& c) { return c.exited; }))
      break;
    if (!termed && Clock::now() >= term_at) {
      termed = true;
      spdlog::warn("processes still running {} s after STOP: SIGTERM", grace_s / 2);
      signalRunning(SIGTERM);
    }
    if (Clock::now() >= until) {
      spdlog::warn("processes still running {} s after STOP: SIGKILL", grace_s);
      signalRunning(SIGKILL);
      for (auto& c : children_) {
        if (!c.exited) ::waitpid(c.pid, &c.status, 0), c.exited = true;
      }
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

nlohmann::json Launcher::agentMemory() const {
  if (children_.empty()) return nlohmann::json::object();
  long rss_sum = 0, pss_sum = 0, rss_max = 0, pss_max = 0, count = 0;
  for (const auto& c : children_) {
    if (c.kind != Kind::Agent || c.exited) continue;
    const auto [rss, pss] = memoryKb(c.pid);
    rss_sum += rss;
    pss_sum += pss;
    rss_max = std::max(rss_max, rss);
    pss_max = std::max(pss_max, pss);
    ++count;
  }
  count = std::max(count, 1L);
  return {{"rss_kb_mean", rss_sum / count},
          {"rss_kb_max", rss_max},
          {"pss_kb_mean", pss_sum / count},
          {"pss_kb_max", pss_max}};
}

}  // namespace mrp::runner
