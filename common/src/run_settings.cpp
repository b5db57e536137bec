#include "mrp/run_settings.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <set>

#include "mrp/input_error.hpp"
#include "mrp/partition.hpp"

namespace mrp {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// Loss of each robot of `scenario` from its faults.loss entries, or `override` for everyone.
std::map<RobotId, double> lossPlan(const Scenario& scenario, std::optional<double> override) {
  std::map<RobotId, double> loss;
  for (const auto& r : scenario.robots)
    loss[r.id] = override.value_or(0.0);
  if (override) return loss;
  for (const auto& f : scenario.faults.losses) {
    if (f.robots.empty()) {
      for (auto& [id, p] : loss)
        p = f.probability;
    } else {
      for (const RobotId id : f.robots)
        loss[id] = f.probability;
    }
  }
  return loss;
}

/// Reads one JSON object of run.json: each field checked, unknown keys refused.
class ObjectReader {
 public:
  ObjectReader(const json& object, std::string where, const std::string& origin,
               std::initializer_list<const char*> keys)
      : object_(object), where_(std::move(where)), origin_(origin) {
    if (!object.is_object()) fail("is not an object");
    for (const auto& [key, value] : object.items()) {
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; }))
        fail("unknown key '" + key + "'");
    }
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(origin_ + ": " + where_ + (where_.empty() ? "" : " ") + what);
  }
  const json& at(const char* key) const {
    if (!object_.contains(key)) fail("has no '" + std::string(key) + "'");
    return object_.at(key);
  }
  std::int64_t integer(const char* key, std::int64_t min, std::int64_t max) const {
    const json& v = at(key);
    if (!v.is_number_integer() || v.get<std::int64_t>() < min || v.get<std::int64_t>() > max)
      fail("'" + std::string(key) + "' must be an integer from " + std::to_string(min) + " to " +
           std::to_string(max));
    return v.get<std::int64_t>();
  }
  std::uint64_t unsignedInteger(const char* key) const {
    const json& v = at(key);
    if (!v.is_number_unsigned()) fail("'" + std::string(key) + "' must be a whole number >= 0");
    return v.get<std::uint64_t>();
  }
  double probability(const char* key) const {
    const json& v = at(key);
    if (!v.is_number() || v.get<double>() < 0.0 || v.get<double>() > 1.0)
      fail("'" + std::string(key) + "' must be a number from 0 to 1");
    return v.get<double>();
  }
  bool boolean(const char* key) const {
    const json& v = at(key);
    if (!v.is_boolean()) fail("'" + std::string(key) + "' must be true or false");
    return v.get<bool>();
  }
  std::string text(const char* key) const {
    const json& v = at(key);
    if (!v.is_string() || v.get<std::string>().empty())
      fail("'" + std::string(key) + "' must be a non-empty string");
    return v.get<std::string>();
  }
  const json& array(const char* key) const {
    const json& v = at(key);
    if (!v.is_array()) fail("'" + std::string(key) + "' must be an array");
    return v;
  }

 private:
  const json& object_;
  std::string where_;
  const std::string& origin_;
};

constexpr std::int64_t kMaxInt = std::numeric_limits<int>::max();

RobotSettings robotFromJson(const json& j, const std::string& where, const std::string& origin) {
  const ObjectReader r(j, where, origin, {"id", "loss", "loss_seed", "join_late", "stuck_links"});
  RobotSettings s{static_cast<RobotId>(r.integer("id", 0, std::numeric_limits<RobotId>::max())),
                  r.probability("loss"),
                  r.unsignedInteger("loss_seed"),
                  r.boolean("join_late"),
                  {}};
  for (const json& link : r.array("stuck_links")) {
    const ObjectReader l(link, where + " stuck link", origin, {"from", "tick", "all"});
    s.stuck_links.push_back(
        {static_cast<RobotId>(l.integer("from", 0, std::numeric_limits<RobotId>::max())),
         static_cast<int>(l.integer("tick", 0, kMaxInt)), l.boolean("all")});
  }
  return s;
}

PartitionFault partitionFromJson(const json& j, const std::string& where,
                                 const std::string& origin) {
  const ObjectReader r(j, where, origin, {"groups", "from_tick", "to_tick"});
  PartitionFault p;
  for (const json& group : r.array("groups")) {
    if (!group.is_array()) r.fail("'groups' must be arrays of robot ids");
    std::vector<RobotId>& ids = p.groups.emplace_back();
    for (const json& id : group) {
      if (!id.is_number_unsigned() || id.get<std::uint64_t>() > std::numeric_limits<RobotId>::max())
        r.fail("'groups' must be arrays of robot ids");
      ids.push_back(id.get<RobotId>());
    }
  }
  p.from_tick = static_cast<int>(r.integer("from_tick", 0, kMaxInt));
  p.to_tick = static_cast<int>(r.integer("to_tick", p.from_tick, kMaxInt));
  return p;
}

std::vector<std::string> addressesFromJson(const ObjectReader& r, const char* key) {
  std::vector<std::string> out;
  for (const json& a : r.array(key)) {
    if (!a.is_string()) r.fail("'" + std::string(key) + "' must be an array of strings");
    out.push_back(a.get<std::string>());
  }
  return out;
}

/// Checked as the command line is: the same choices must fit together.
NetworkSettings networkFromJson(const json& j, const std::string& origin) {
  const ObjectReader r(j, "network", origin,
                       {"discovery", "interfaces", "peers", "servers", "servers_from", "profile",
                        "hosts", "fleet_name"});
  try {
    NetworkSpec spec;
    spec.discovery = parseDiscovery(r.text("discovery"), "discovery");
    spec.hosts = parseHosts(r.text("hosts"), "hosts");
    spec.interfaces = addressesFromJson(r, "interfaces");
    spec.peers = addressesFromJson(r, "peers");
    spec.servers = addressesFromJson(r, "servers");
    if (!r.at("profile").is_string() || !r.at("servers_from").is_string())
      r.fail("'profile' and 'servers_from' must be strings");
    spec.profile = r.at("profile").get<std::string>();
    spec.fleet_name = r.text("fleet_name");
    NetworkSettings n = resolveNetwork({}, spec, nullptr);
    n.servers_from = r.at("servers_from").get<std::string>();
    return n;
  } catch (const InputError& e) {
    r.fail(e.what());
  }
}

CoordinatorSettings coordinatorFromJson(const json& j, const std::string& origin) {
  const ObjectReader r(j, "coordinator", origin, {"enabled", "wait_ms", "stall_ms"});
  return {r.boolean("enabled"), static_cast<int>(r.integer("wait_ms", 0, kMaxInt)),
          static_cast<int>(r.integer("stall_ms", 0, kMaxInt))};
}

}  // namespace

const RobotSettings& RunSettings::robot(RobotId id) const {
  const auto it = std::find_if(robots.begin(), robots.end(),
                               [&](const RobotSettings& r) { return r.id == id; });
  if (it == robots.end())
    throw InputError(scenario_file.string() + ": no robot with id " + std::to_string(id) +
                     " in the run's fleet of " + std::to_string(robots.size()));
  return *it;
}

KillFault parseKill(const std::string& text, const Scenario& scenario) {
  unsigned id = 0;
  int tick = 0;
  char end = 0;
  if (std::sscanf(text.c_str(), "%u:%d%c", &id, &tick, &end) != 2 || tick < 0 ||
      scenario.indexOf(id) < 0) {
    throw InputError("--kill: expected ROBOT_ID:TICK with a robot of the scenario, got '" + text +
                     "'");
  }
  return {static_cast<RobotId>(id), tick};
}

std::pair<RobotId, RobotSettings::StuckLink> parseStuckLink(const std::string& text,
                                                            const Scenario& scenario) {
  unsigned from = 0;
  unsigned to = 0;
  int tick = 0;
  int consumed = -1;
  const bool parsed = std::sscanf(text.c_str(), "%u:%u:%d%n", &from, &to, &tick, &consumed) == 3;
  const std::string rest = parsed ? text.substr(static_cast<std::size_t>(consumed)) : "";
  if (!parsed || (!rest.empty() && rest != ":all") || tick < 0 || from == to ||
      scenario.indexOf(from) < 0 || scenario.indexOf(to) < 0) {
    throw InputError("--stuck-link: expected FROM:TO:TICK[:all] with two robots of the run, got '" +
                     text + "'");
  }
  return {static_cast<RobotId>(to), {static_cast<RobotId>(from), tick, rest == ":all"}};
}

RunSettings resolveRunSettings(const Scenario& full, const RunOverrides& overrides) {
  Scenario scenario = full;
  scenario.keepFirstRobots(overrides.fleet);
  RunSettings s;
  s.scenario_file = fs::absolute(scenario.file);
  s.step_ms = overrides.step_ms.value_or(scenario.step_ms);
  s.seed = overrides.seed.value_or(scenario.seed);
  s.domain = overrides.domain;
  s.log_dir = overrides.log_dir.empty() ? fs::path() : fs::absolute(overrides.log_dir);
  s.max_ticks = overrides.max_ticks > 0 ? overrides.max_ticks : scenario.max_ticks;
  const std::map<RobotId, double> loss = lossPlan(scenario, overrides.loss);
  for (const RobotSpec& r : scenario.robots) {
    // Each robot drops messages on its own seeded draw, so a run reproduces.
    s.robots.push_back({r.id, loss.at(r.id), s.seed * 1000003ull + r.id, r.launch_tick > 0, {}});
    s.link_loss = std::max(s.link_loss, loss.at(r.id));
  }
  for (const std::string& text : overrides.stuck_links) {
    const auto [to, link] = parseStuckLink(text, scenario);
    for (RobotSettings& r : s.robots)
      if (r.id == to) r.stuck_links.push_back(link);
  }
  s.partitions = scenario.faults.partitions;
  for (const std::string& text : overrides.partitions)
    s.partitions.push_back(parsePartition(text, scenario));
  s.comm_off = overrides.comm_off;
  s.network =
      resolveNetwork(scenario.network, overrides.network, std::getenv("ROS_DISCOVERY_SERVER"));
  if (s.comm_off && scenario.teams.empty())
    throw InputError("--comm-off: only teams move without communication; " +
                     scenario.file.string() + " has no teams section");
  s.coordinator.enabled = scenario.coordinator.enabled || overrides.coordinator;
  s.coordinator.stall_ms = overrides.coordinator_stall_ms;
  // Collecting, solving and a stall, with room for discovery, which grows with the fleet.
  s.coordinator.wait_ms = scenario.coordinator.collect_ms + scenario.coordinator.deadline_ms +
                          overrides.coordinator_stall_ms + 2000 +
                          40 * static_cast<int>(scenario.robots.size());
  return s;
}

void applyRunSettings(const RunSettings& settings, Scenario& scenario) {
  const bool first_robots =
      settings.robots.size() <= scenario.robots.size() &&
      std::equal(settings.robots.begin(), settings.robots.end(), scenario.robots.begin(),
                 [](const RobotSettings& a, const RobotSpec& b) { return a.id == b.id; });
  if (!first_robots)
    throw InputError(settings.scenario_file.string() +
                     ": the run's robots are not the first robots of the scenario");
  scenario.keepFirstRobots(settings.robots.size());
  scenario.step_ms = settings.step_ms;
  scenario.seed = settings.seed;
  scenario.faults.partitions = settings.partitions;
}

Scenario loadRunScenario(const RunSettings& settings) {
  Scenario scenario = loadScenario(settings.scenario_file);
  applyRunSettings(settings, scenario);
  return scenario;
}

Run loadRun(const fs::path& run_file, const fs::path& scenario_file,
            const RunOverrides& overrides) {
  if (!run_file.empty()) {
    RunSettings settings = loadRunSettings(run_file);
    Scenario scenario = loadRunScenario(settings);
    return {std::move(settings), std::move(scenario)};
  }
  Scenario scenario = loadScenario(scenario_file);
  RunSettings settings = resolveRunSettings(scenario, overrides);
  applyRunSettings(settings, scenario);
  return {std::move(settings), std::move(scenario)};
}

json toJson(const NetworkSettings& n) {
  return {{"discovery", discoveryName(n.discovery)},
          {"interfaces", n.interfaces},
          {"peers", n.peers},
          {"servers", n.servers},
          {"servers_from", n.servers_from},
          {"profile", n.profile.string()},
          {"hosts", hostsName(n.hosts)},
          {"fleet_name", n.fleet_name}};
}

json toJson(const RunSettings& s) {
  json robots = json::array();
  for (const RobotSettings& r : s.robots) {
    json stuck = json::array();
    for (const RobotSettings::StuckLink& l : r.stuck_links)
      stuck.push_back({{"from", l.from}, {"tick", l.tick}, {"all", l.everything}});
    robots.push_back({{"id", r.id},
                      {"loss", r.loss},
                      {"loss_seed", r.loss_seed},
                      {"join_late", r.join_late},
                      {"stuck_links", stuck}});
  }
  json partitions = json::array();
  for (const PartitionFault& p : s.partitions)
    partitions.push_back(
        {{"groups", p.groups}, {"from_tick", p.from_tick}, {"to_tick", p.to_tick}});
  return {{"scenario", s.scenario_file.string()},
          {"step_ms", s.step_ms},
          {"seed", s.seed},
          {"domain", s.domain},
          {"log_dir", s.log_dir.string()},
          {"max_ticks", s.max_ticks},
          {"link_loss", s.link_loss},
          {"patience_ticks", s.patience_ticks},
          {"comm_off", s.comm_off},
          {"coordinator",
           {{"enabled", s.coordinator.enabled},
            {"wait_ms", s.coordinator.wait_ms},
            {"stall_ms", s.coordinator.stall_ms}}},
          {"partitions", partitions},
          {"network", toJson(s.network)},
          {"robots", robots}};
}

RunSettings runSettingsFromJson(const json& j, const std::string& origin) {
  const ObjectReader r(
      j, "", origin,
      {"scenario", "step_ms", "seed", "domain", "log_dir", "max_ticks", "link_loss",
       "patience_ticks", "comm_off", "coordinator", "partitions", "network", "robots"});
  RunSettings s;
  s.scenario_file = r.text("scenario");
  if (!s.scenario_file.is_absolute()) r.fail("'scenario' must be an absolute path");
  s.step_ms = static_cast<int>(r.integer("step_ms", 1, kMaxInt));
  s.seed = r.unsignedInteger("seed");
  s.domain = static_cast<int>(r.integer("domain", 0, 232));
  s.log_dir = r.text("log_dir");
  s.max_ticks = static_cast<int>(r.integer("max_ticks", 0, kMaxInt));
  s.link_loss = r.probability("link_loss");
  s.patience_ticks = static_cast<int>(r.integer("patience_ticks", 1, kMaxInt));
  s.comm_off = r.boolean("comm_off");
  s.coordinator = coordinatorFromJson(r.at("coordinator"), origin);
  s.network = networkFromJson(r.at("network"), origin);
  for (const json& p : r.array("partitions"))
    s.partitions.push_back(
        partitionFromJson(p, "partition " + std::to_string(s.partitions.size() + 1), origin));
  std::set<RobotId> ids;
  for (const json& robot : r.array("robots")) {
    s.robots.push_back(
        robotFromJson(robot, "robot " + std::to_string(s.robots.size() + 1), origin));
    if (!ids.insert(s.robots.back().id).second)
      r.fail("robot id " + std::to_string(s.robots.back().id) + " is listed twice");
    if (s.robots.back().loss > s.link_loss) r.fail("'link_loss' is below a robot's loss");
  }
  if (s.robots.empty()) r.fail("'robots' is empty");
  for (const RobotSettings& robot : s.robots) {
    for (const RobotSettings::StuckLink& l : robot.stuck_links)
      if (!ids.count(l.from) || l.from == robot.id)
        r.fail("a stuck link names robot " + std::to_string(l.from) + ", not another robot");
  }
  for (const PartitionFault& p : s.partitions) {
    for (const auto& group : p.groups) {
      for (const RobotId id : group)
        if (!ids.count(id))
          r.fail("a partition names robot " + std::to_string(id) + ", not in 'robots'");
    }
  }
  return s;
}

void saveRunSettings(const RunSettings& settings, const fs::path& file) {
  std::ofstream out(file);
  out << toJson(settings).dump(2) << "\n";
  if (!out.flush()) throw InputError(file.string() + ": cannot write");
}

RunSettings loadRunSettings(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open run settings");
  const json j = json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw InputError(file.string() + ": not valid JSON");
  return runSettingsFromJson(j, file.string());
}

}  // namespace mrp
