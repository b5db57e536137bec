// Watching a run: until the fleet may start (discovery, planning, the start gate), then its
// execution on the tick clock (late robots launched, kills, arrivals), with a progress line.
#pragma once

#include <chrono>
#include <map>
#include <string>

#include "launcher.hpp"
#include "monitor.hpp"
#include "run_options.hpp"

namespace mrp::runner {

/// SIGINT and SIGTERM end watching (exit code 130 after the report).
void catchInterrupts();
bool interrupted();

/// The progress line on stderr: overwritten in place on a terminal, one line each otherwise.
class Progress {
 public:
  explicit Progress(bool quiet);
  void show(const std::string& line, bool final_line = false) const;

 private:
  bool quiet_;
  bool tty_;
};

struct StartOutcome {
  double discovery_s = -1;  // since launch, until every robot had discovered every other one
  double planned_s = -1;    // until the start gate opened
  std::string failure;      // why it never opened
};

/// Launches the robots of the start and the coordinator, and waits for the start gate.
/// With server discovery nothing is found until a server answers: a missing server is said at
/// once in one line (InputError), not after the start timeout (ROS 2 shells often name one
/// that is not running).
void awaitDiscoveryServers(const ResolvedRun& run, const Monitor& monitor);

StartOutcome awaitStart(const ResolvedRun& run, const RunOptions& options, Monitor& monitor,
                        Launcher& launcher, const Progress& progress);

struct ExecutionOutcome {
  int final_tick = -1;
  std::map<RobotId, int> killed;  // robot -> the tick it was killed
  std::string failure;
  bool tick_limit_reached = false;
};

/// Publishes GO and watches until every robot is done (arrived, killed, or cut off by dead
/// robots, and every task done or impossible) for two ticks, or the tick limit, or an interrupt.
ExecutionOutcome execute(const ResolvedRun& run, Monitor& monitor, Launcher& launcher,
                         const Progress& progress);

}  // namespace mrp::runner
