#include "run_options.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <random>

#include "host_plan.hpp"
#include "mrp/input_error.hpp"

namespace mrp::runner {

void addRunOptions(CLI::App& app, RunOptions& opt) {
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
  app.add_option("--stuck-link", opt.stuck_links,
                 "From tick TICK, robot TO's reservation reader delivers nothing from robot FROM "
                 "until TO renews its subscriptions; with :all, its state and dead report "
                 "readers neither (FROM:TO:TICK[:all], repeatable)");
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
  app.add_flag("--comm-off", opt.comm_off,
               "Team scenarios: drop every datagram from a robot to another robot for the whole "
               "run, discovery included (the runner still hears them)");
  app.add_option("--perception-loss", opt.perception_loss,
                 "Team scenarios: the world model loses each view it sends with this "
                 "probability (the robot then stays that tick)")
      ->check(CLI::Range(0.0, 0.9));
  addNetworkOptions(app, opt.network, "network");
  app.add_option_function<std::string>(
         "--hosts", [&opt](const std::string& h) { opt.network.hosts = parseHosts(h, "--hosts"); },
         "one: every process on this host (default); netns: each in a network namespace of its "
         "own on one virtual LAN (root)")
      ->check(CLI::IsMember({"one", "netns"}));
  app.add_option("--link-cut", opt.link_cuts,
                 "With --hosts netns: robot ID's network interface is down from tick FROM to TO "
                 "(ID:FROM:TO, repeatable)");
  app.add_flag("--start-discovery-server", opt.start_discovery_server,
               "Start a Fast DDS Discovery Server for the run and use it (--discovery server)");
  app.add_flag("--watch-only", opt.watch_only,
               "Launch nothing: watch agents started elsewhere (give them the same --log-dir)");
}

namespace {

/// Kill schedule from the scenario's faults and the command line.
KillSchedule killSchedule(const Scenario& scenario, const RunOptions& opt) {
  KillSchedule kills;
  for (const auto& k : scenario.faults.kills)
    kills[k.robot] = k.tick;
  std::vector<RandomKillFault> random = scenario.faults.random_kills;
  if (!opt.kill_random.empty()) {
    RandomKillFault f;
    if (std::sscanf(opt.kill_random.c_str(), "%d:%d:%d", &f.count, &f.from_tick, &f.to_tick) != 3 ||
        f.count < 0 || f.from_tick < 0 || f.to_tick < f.from_tick) {
      throw InputError("--kill-random: expected COUNT:FROM_TICK:TO_TICK, got '" + opt.kill_random +
                       "'");
    }
    random.push_back(f);
  }
  for (const auto& text : opt.kills) {
    const KillFault k = parseKill(text, scenario);
    kills[k.robot] = k.tick;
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

/// Team robots hear no robot (docs/teams.md): the faults of links between robots, the parts of
/// a fleet and the planners' options mean nothing to them.
void checkTeamOptions(const Scenario& scenario, const RunOptions& opt) {
  if (scenario.teams.empty()) {
    if (opt.perception_loss > 0.0)
      throw InputError("--perception-loss: " + scenario.file.string() + " has no teams section");
    return;
  }
  const auto reject = [&](bool given, const std::string& option) {
    if (given)
      throw InputError(option + ": team robots do not talk to each other (" +
                       scenario.file.string() + " has teams; use --comm-off or --kill)");
  };
  reject(!opt.partitions.empty(), "--partition");
  reject(!opt.stuck_links.empty(), "--stuck-link");
  reject(opt.coordinator, "--coordinator");
  reject(opt.agents > 0 && opt.agents != scenario.robots.size(), "--agents");
  reject(opt.watch_only, "--watch-only");
}

std::vector<LinkCut> linkCuts(const Scenario& scenario, const RunOptions& opt) {
  std::vector<LinkCut> cuts;
  for (const std::string& text : opt.link_cuts) {
    LinkCut c;
    char end = 0;
    if (std::sscanf(text.c_str(), "%u:%d:%d%c", &c.robot, &c.from_tick, &c.to_tick, &end) != 3 ||
        c.from_tick < 0 || c.to_tick <= c.from_tick || scenario.indexOf(c.robot) < 0)
      throw InputError(
          "--link-cut: expected ROBOT_ID:FROM:TO with a robot of the scenario and "
          "FROM < TO, got '" +
          text + "'");
    cuts.push_back(c);
  }
  if (!cuts.empty() && hostsOf(scenario.network, opt.network) != Hosts::Netns)
    throw InputError("--link-cut: a host's link can be cut on test hosts only (--hosts netns)");
  return cuts;
}

/// A name no other run on the network has: this host's name, the runner's pid and a random
/// number (containers often share a host name).
std::string uniqueFleetName() {
  char host[64] = {};
  ::gethostname(host, sizeof host - 1);
  std::string name = host;
  std::replace_if(
      name.begin(), name.end(),
      [](char c) { return !std::isalnum(static_cast<unsigned char>(c)) && c != '-'; }, '-');
  char tail[32];
  std::snprintf(tail, sizeof tail, "-%d-%08x", static_cast<int>(::getpid()),
                static_cast<unsigned>(std::random_device{}()));
  return "run-" + name.substr(0, 30) + tail;
}

}  // namespace

ResolvedRun resolveRun(const RunOptions& opt, int domain, const std::filesystem::path& log_dir) {
  Scenario scenario = loadScenario(opt.scenario_file);
  RunOverrides overrides;
  overrides.fleet = opt.agents;
  if (opt.step_ms > 0) overrides.step_ms = opt.step_ms;
  if (opt.seed >= 0) overrides.seed = static_cast<std::uint64_t>(opt.seed);
  if (opt.loss >= 0.0) overrides.loss = opt.loss;
  overrides.partitions = opt.partitions;
  overrides.stuck_links = opt.stuck_links;
  overrides.coordinator = opt.coordinator;
  overrides.coordinator_stall_ms = opt.coordinator_stall_ms;
  overrides.domain = domain;
  overrides.log_dir = log_dir;
  overrides.max_ticks = opt.max_ticks;
  overrides.comm_off = opt.comm_off;
  overrides.network = opt.network;
  // The fleet a runner launches is its own; a watching runner joins the robots' fleet.
  if (!opt.watch_only && opt.network.fleet_name.empty() && scenario.network.fleet_name.empty())
    overrides.network.fleet_name = uniqueFleetName();
  if (opt.start_discovery_server) {
    if (opt.network.discovery.value_or(Discovery::Server) != Discovery::Server ||
        !opt.network.servers.empty())
      throw InputError(
          "--start-discovery-server: the run's server is the one it starts (drop "
          "--discovery and --discovery-server)");
    overrides.network.discovery = Discovery::Server;
    const bool netns = hostsOf(scenario.network, opt.network) == Hosts::Netns;
    const std::string ip =
        netns ? HostPlan{domain, {}}.addressOf(HostRole::DiscoveryServer) : "127.0.0.1";
    overrides.network.servers = {ip + ":" + std::to_string(discoveryServerPort(domain))};
  }
  checkTeamOptions(scenario, opt);
  RunSettings settings = resolveRunSettings(scenario, overrides);
  if (settings.network.hosts == Hosts::Netns && opt.watch_only)
    throw InputError("--watch-only: test hosts are this runner's own (drop --hosts netns)");
  applyRunSettings(settings, scenario);
  KillSchedule kills = killSchedule(scenario, opt);
  std::vector<LinkCut> cuts = linkCuts(scenario, opt);
  return {std::move(scenario), std::move(settings), std::move(kills), opt.perception_loss,
          std::move(cuts)};
}

}  // namespace mrp::runner
