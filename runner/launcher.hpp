// Launching the processes of a run: a DDS domain of its own, one robot_agent per robot and the
// optional coordinator, each handed the run's settings file; kills (fault injection) and the
// stop at the end.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kernel_faults.hpp"
#include "run_options.hpp"
#include "test_hosts.hpp"

namespace mrp::runner {

inline std::string domainLockPath(int domain) {
  return "/tmp/mrp-domain-" + std::to_string(domain) + ".lock";
}

/// Holds an flock on /tmp/mrp-domain-D.lock so parallel runs on one host use distinct domains.
/// Picked domains come from 100-232 only: below that, tests and users fix their own (the
/// integration tests use 60-89), and a picked one must not take theirs.
class DomainLock {
 public:
  /// `requested` < 0: pick a free one. Throws InputError if none is free.
  explicit DomainLock(int requested);
  ~DomainLock();
  DomainLock(const DomainLock&) = delete;
  DomainLock& operator=(const DomainLock&) = delete;
  int domain() const { return domain_; }

 private:
  int fd_ = -1;
  int domain_ = -1;
};

class Launcher {
 public:
  /// Writes the run's settings to run.json in its log folder and clears old agent logs there.
  /// With `watch_only`, nothing is launched (the agents run elsewhere and own their logs).
  /// Throws InputError if the agent executable is missing.
  Launcher(const ResolvedRun& run, const std::string& agent_exe, bool watch_only);

  std::filesystem::path runFile() const { return run_file_; }
  /// Every process from now on starts on its own test host, a kill crashes the host, and the
  /// run's loss applies in the hosts' kernels from now on.
  void useHosts(TestHosts& hosts);
  /// Test hosts: partitions and link cuts that begin or end by `tick` (the watch's every poll).
  void networkFaultsAt(int tick);
  /// Test hosts: what the kernels applied and counted (null otherwise).
  nlohmann::json networkFaults() const;
  void launchAgent(RobotId robot);
  void launchCoordinator(const std::string& log_level);
  std::filesystem::path coordinatorOutput() const;
  /// `fast-discovery-server` (fastdds-tools) as server 0 at the run's first server address.
  void launchDiscoveryServer();
  std::filesystem::path discoveryServerOutput() const;

  /// Notes the processes that have exited.
  void reap();
  /// An agent that exited (before the start that is a failure), if any.
  std::optional<RobotId> exitedAgent() const;
  /// SIGKILLs the robot's agent, no goodbye: the robot stops where it is. False if it is not
  /// running.
  bool kill(RobotId robot);
  /// SIGKILLs the coordinator at once for "launch", once it says it is solving for "solving";
  /// true once it was killed.
  bool killCoordinatorIfDue(const std::string& when);
  bool coordinatorKilled() const { return coordinator_killed_; }
  /// Waits up to `grace_s` for every process to exit after STOP: SIGTERM after half of it
  /// (each agent may still write its logs), SIGKILL at the end.
  void stopAll(double grace_s);

  /// Mean and largest Rss and Pss of the running agents (empty if there are none).
  nlohmann::json agentMemory() const;

 private:
  enum class Kind { Agent, Coordinator, DiscoveryServer };
  struct Child {
    RobotId robot = 0;
    pid_t pid = -1;
    bool exited = false;
    int status = 0;
    Kind kind = Kind::Agent;
  };
  void signalRunning(int signal);

  const ResolvedRun& run_;
  std::filesystem::path run_file_;
  std::filesystem::path bin_dir_;
  std::string agent_exe_;
  bool watch_only_;
  bool coordinator_killed_ = false;
  TestHosts* hosts_ = nullptr;
  std::unique_ptr<KernelFaults> kernel_faults_;
  std::vector<Child> children_;
};

}  // namespace mrp::runner
