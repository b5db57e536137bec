// The settings of one run, resolved once by mrp-run from the scenario and its command line and
// handed to every process of the run in one form: the file run.json in the run's log folder
// (`--run FILE`). Every process derives the same view of the scenario from it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mrp/network_settings.hpp"
#include "mrp/scenario.hpp"

namespace mrp {

/// What differs from robot to robot.
struct RobotSettings {
  RobotId id = 0;
  /// Probability of dropping each outgoing RTPS message (fault injection), and its seed.
  double loss = 0.0;
  std::uint64_t loss_seed = 1;
  /// Started after the others (the scenario's launch_tick > 0): it enters the map when safe.
  bool join_late = false;
  /// Fault injection (docs/reliability.md, "Stuck links"): from tick `tick` on, this robot's
  /// reservation reader hands it nothing from robot `from` until it renews its subscriptions.
  struct StuckLink {
    RobotId from = 0;
    int tick = 0;
    /// Its states and dead reports stick too, not only its reservations.
    bool everything = false;
    bool operator==(const StuckLink&) const = default;
  };
  std::vector<StuckLink> stuck_links;
  bool operator==(const RobotSettings&) const = default;
};

struct CoordinatorSettings {
  bool enabled = false;
  /// How long robots wait for the coordinator's plan before planning by themselves.
  int wait_ms = 10000;
  /// Fault injection: the coordinator waits this long before solving (a slow solver).
  int stall_ms = 0;
  bool operator==(const CoordinatorSettings&) const = default;
};

struct RunSettings {
  std::filesystem::path scenario_file;  // absolute
  /// The fleet: the first robots of the scenario, in its order.
  std::vector<RobotSettings> robots;
  int step_ms = 200;
  std::uint64_t seed = 1;
  int domain = 0;
  std::filesystem::path log_dir;
  /// Tick limit of the run; 0: the runner derives one from the plans.
  int max_ticks = 0;
  /// The worst loss of any robot (leases are lengthened for it).
  double link_loss = 0.0;
  /// The scenario's partitions and those of the command line.
  std::vector<PartitionFault> partitions;
  CoordinatorSettings coordinator;
  /// Ticks a robot may be blocked before it replans around the robots in its way.
  int patience_ticks = 8;
  /// Fault injection: every datagram from a robot to another robot is dropped for the whole run,
  /// discovery included; only the runner hears the robots (team scenarios only: teams move by
  /// what they see, docs/teams.md).
  bool comm_off = false;
  /// How the processes find each other and which links they use (docs/networking.md).
  NetworkSettings network;

  /// The robot's settings; throws InputError if it is not in the fleet.
  const RobotSettings& robot(RobotId id) const;
};

/// What the command line of mrp-run changes in the scenario's own settings (unset: the
/// scenario's).
struct RunOverrides {
  std::size_t fleet = 0;  // the first N robots; 0: all
  std::optional<int> step_ms;
  std::optional<std::uint64_t> seed;
  std::optional<double> loss;  // for every robot, instead of the scenario's faults.loss
  /// "GROUP/GROUP[/...]:FROM:TO" (mrp::parsePartition), added to the scenario's.
  std::vector<std::string> partitions;
  /// "FROM:TO:TICK[:all]" (mrp::parseStuckLink): robot TO's link from robot FROM sticks at
  /// TICK (its reservations; with ":all", its states and dead reports too).
  std::vector<std::string> stuck_links;
  bool coordinator = false;  // also when the scenario's coordinator.enabled
  int coordinator_stall_ms = 0;
  int domain = 0;
  std::filesystem::path log_dir;
  int max_ticks = 0;  // 0: the scenario's max_ticks
  bool comm_off = false;
  /// Over the scenario's network section (mrp::resolveNetwork).
  NetworkSpec network;
};

/// "ROBOT_ID:TICK", a robot of `scenario` killed when tick TICK (>= 0) starts; throws
/// InputError naming --kill.
KillFault parseKill(const std::string& text, const Scenario& scenario);

/// "FROM:TO:TICK[:all]", robots of `scenario`; throws InputError naming --stuck-link.
std::pair<RobotId, RobotSettings::StuckLink> parseStuckLink(const std::string& text,
                                                            const Scenario& scenario);

/// The settings of a run of `scenario` (as loaded, all its robots) with `overrides`. Loss per
/// robot: the scenario's faults.loss entries (the last one naming a robot wins; one without
/// robots applies to all), or the override for every robot.
RunSettings resolveRunSettings(const Scenario& scenario, const RunOverrides& overrides);

/// The scenario as every process of the run sees it: its first robots, the run's tick length,
/// seed and partitions. Throws InputError if the fleet is not the scenario's first robots.
void applyRunSettings(const RunSettings& settings, Scenario& scenario);
/// loadScenario(settings.scenario_file) with applyRunSettings.
Scenario loadRunScenario(const RunSettings& settings);

/// A process's run and its view of the scenario.
struct Run {
  RunSettings settings;
  Scenario scenario;
};
/// From run.json if `run_file` is not empty; else a run of the scenario file's own settings
/// with `overrides` (a process started by hand, or one container per robot).
Run loadRun(const std::filesystem::path& run_file, const std::filesystem::path& scenario_file,
            const RunOverrides& overrides);

nlohmann::json toJson(const RunSettings& settings);
nlohmann::json toJson(const NetworkSettings& network);
/// Checks every field; throws InputError with one line naming `origin` on anything wrong.
RunSettings runSettingsFromJson(const nlohmann::json& json, const std::string& origin);

/// Writes and reads run.json. Reading a missing, malformed or invalid file throws InputError.
void saveRunSettings(const RunSettings& settings, const std::filesystem::path& file);
RunSettings loadRunSettings(const std::filesystem::path& file);

}  // namespace mrp
