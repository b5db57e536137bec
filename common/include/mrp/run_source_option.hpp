// The options by which a process of a run learns its settings (CLI11, header only): `--run FILE`,
// the run.json mrp-run writes, or `--scenario FILE` with `--domain`, a run of the scenario's own
// settings for a process started by hand (or one container per robot).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "mrp/input_error.hpp"
#include "mrp/network_options.hpp"
#include "mrp/run_settings.hpp"

namespace mrp {

struct RunSource {
  std::string run_file;
  std::string scenario_file;
  RunOverrides by_hand;  // with --scenario only

  Run load() const {
    const NetworkSpec& n = by_hand.network;
    if (!run_file.empty() && (n.discovery || !n.interfaces.empty() || !n.peers.empty() ||
                              !n.servers.empty() || !n.profile.empty() || !n.fleet_name.empty()))
      throw InputError("--run: the network options go with --scenario (run.json has its own)");
    return loadRun(run_file, scenario_file, by_hand);
  }
};

/// Adds --run, --scenario (exactly one of them) and --domain to `app`; returns --run, which
/// further options for the by-hand case exclude.
inline CLI::Option* addRunSourceOptions(CLI::App& app, RunSource& source) {
  auto* group = app.add_option_group("run", "Where the run's settings come from");
  auto* run = group->add_option("--run", source.run_file,
                                "The run's settings (run.json, written by mrp-run)");
  group->add_option("--scenario", source.scenario_file,
                    "Scenario YAML file: a run of its own settings, started by hand");
  group->require_option(1);
  app.add_option("--domain", source.by_hand.domain, "DDS domain id (with --scenario)")
      ->check(CLI::Range(0, 232))
      ->excludes(run);
  addNetworkOptions(app, source.by_hand.network, "network (with --scenario)");
  return run;
}

}  // namespace mrp
