// mrp-run's command line, and the run it resolves to: the settings every process of the run is
// handed (mrp::RunSettings) and what only the runner does (kills, timeouts, output files).
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <string>
#include <vector>

#include "mrp/network_options.hpp"
#include "mrp/run_settings.hpp"
#include "mrp/scenario.hpp"

namespace mrp::runner {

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
  std::vector<std::string> kills;        // "ID:TICK"
  std::string kill_random;               // "COUNT:FROM:TO"
  double loss = -1.0;                    // < 0: the scenario's faults.loss
  std::vector<std::string> partitions;   // "GROUP/GROUP:FROM:TO"
  std::vector<std::string> stuck_links;  // "FROM:TO:TICK[:all]"
  std::int64_t seed = -1;                // < 0: the scenario's
  bool coordinator = false;              // also from the scenario's coordinator.enabled
  std::string kill_coordinator;          // "launch" or "solving"
  int coordinator_stall_ms = 0;
  bool comm_off = false;         // team scenarios: no robot-to-robot datagram at all
  double perception_loss = 0.0;  // team scenarios: the world model loses this share of views
  NetworkSpec network;           // over the scenario's network section
  bool start_discovery_server = false;
  std::vector<std::string> link_cuts;  // "ID:FROM:TO", test hosts only
};

void addRunOptions(CLI::App& app, RunOptions& options);

/// The port of the Discovery Server a run on `domain` starts: one per domain, beside the
/// default 11811 a user's own server takes.
inline int discoveryServerPort(int domain) {
  return kDiscoveryServerPort + 1 + domain;
}

/// Robot id -> the tick at whose start it is killed.
using KillSchedule = std::map<RobotId, int>;

/// A run as resolved once from the scenario and the command line.
/// Test hosts only: robot `robot`'s interface is down from tick `from_tick` to `to_tick`.
struct LinkCut {
  RobotId robot = 0;
  int from_tick = 0;
  int to_tick = 0;
};

struct ResolvedRun {
  Scenario scenario;  // as every process sees it (mrp::applyRunSettings)
  RunSettings settings;
  KillSchedule kills;
  double perception_loss = 0.0;
  std::vector<LinkCut> link_cuts;
};

/// The run of `options` on DDS domain `domain` with its logs in `log_dir`. Throws InputError
/// for a bad scenario or option.
ResolvedRun resolveRun(const RunOptions& options, int domain, const std::filesystem::path& log_dir);

}  // namespace mrp::runner
