#include "explore_command.hpp"

#include <chrono>
#include <deque>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>

#include "mrp/explore/team_exploration.hpp"
#include "mrp/input_error.hpp"
#include "mrp/movingai.hpp"
#include "mrp/scenario.hpp"
#include "mrp/validator.hpp"

namespace mrp::bench {

namespace {

/// A team deployed together: a random free cell and the n - 1 free cells nearest to it (by
/// moves), so that the robots must spread out by themselves.
std::vector<Cell> clusteredStarts(const Grid& g, std::size_t n, std::mt19937_64& rng) {
  std::vector<Cell> free;
  for (Cell c = 0; c < g.size(); ++c)
    if (g.passable(c)) free.push_back(c);
  std::vector<Cell> out;
  while (out.size() < n) {
    out.clear();
    const Cell seed = free[static_cast<std::size_t>(rng() % free.size())];
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(g.size()), 0);
    std::deque<Cell> open{seed};
    seen[static_cast<std::size_t>(seed)] = 1;
    while (!open.empty() && out.size() < n) {
      const Cell c = open.front();
      open.pop_front();
      out.push_back(c);
      for (const Cell nb : g.neighbours(c)) {
        if (seen[static_cast<std::size_t>(nb)]) continue;
        seen[static_cast<std::size_t>(nb)] = 1;
        open.push_back(nb);
      }
    }
  }
  return out;
}

nlohmann::json runOne(const Grid& g, const std::vector<Cell>& starts,
                      explore::Coordination coordination, int range) {
  explore::TeamExplorationSettings s;
  s.sensor.range = range;
  s.coordination = coordination;
  const auto t0 = std::chrono::steady_clock::now();
  const explore::TeamExplorationResult r = explore::exploreAsTeam(g, starts, s);
  const double runtime =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Instance instance{g, {}};
  for (std::size_t i = 0; i < starts.size(); ++i)
    instance.agents.push_back({static_cast<RobotId>(i), starts[i], r.executed[i].back()});
  const ValidationReport v = validateSolution(instance, r.executed);
  int total = 0;
  int longest = 0;
  for (const int d : r.distance) {
    total += d;
    longest = std::max(longest, d);
  }
  return {{"complete", r.complete},
          {"exploration_ticks", r.exploration_ticks},
          {"total_distance", total},
          {"max_distance", longest},
          {"cells_known", r.cells_known},
          {"cells_seen_by_several", r.cells_seen_by_several},
          {"repeated_visits", r.repeated_visits},
          {"plans", r.plans},
          {"collisions", v.conflicts.size()},
          {"valid", v.valid()},
          {"runtime_s", runtime}};
}

}  // namespace

CLI::App* addExploreCommand(CLI::App& app, ExploreArgs& a) {
  auto* cmd = app.add_subcommand(
      "explore",
      "Teams exploring a map: one robot, uncoordinated greedy, Distributed Greedy Mapping");
  auto* map =
      cmd->add_option("--map", a.map, "MovingAI .map (the true map)")->check(CLI::ExistingFile);
  cmd->add_option("--scenario", a.scenario,
                  "Exploration scenario: its map, sensor range and first N robots' starts")
      ->check(CLI::ExistingFile)
      ->excludes(map);
  cmd->add_option("--robots", a.robots, "Team sizes N, comma separated")->delimiter(',');
  cmd->add_option("--range", a.range, "Sensor range in cells")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  cmd->add_option("--seeds", a.seeds, "Start placements per N")->capture_default_str();
  cmd->add_option("--first-seed", a.first_seed)->capture_default_str();
  cmd->add_option("--coordination", a.coordination, "Which teams to run")
      ->check(CLI::IsMember({"both", "dgm", "uncoordinated"}))
      ->capture_default_str();
  return cmd;
}

int runExplore(ExploreArgs a) {
  if (a.map.empty() == a.scenario.empty())
    throw InputError("mrp-bench explore: give --map or --scenario");
  std::optional<Scenario> scenario;
  if (!a.scenario.empty()) {
    scenario = loadScenario(a.scenario);
    if (!scenario->explore.enabled) throw InputError(a.scenario + ": not an exploration scenario");
    a.range = scenario->explore.sensor_range;
    a.seeds = 1;
  }
  const Grid g = scenario ? scenario->grid : loadMovingAiMap(a.map);
  int failed = 0;
  for (const std::size_t n : a.robots) {
    if (scenario && n > scenario->robots.size())
      throw InputError(a.scenario + ": fewer than " + std::to_string(n) + " robots");
    for (std::uint64_t seed = a.first_seed; seed < a.first_seed + a.seeds; ++seed) {
      std::mt19937_64 rng(seed);
      std::vector<Cell> starts;
      if (scenario) {
        for (std::size_t i = 0; i < n; ++i)
          starts.push_back(g.cellOf(scenario->robots[i].start));
      } else {
        starts = clusteredStarts(g, n, rng);
      }
      for (const auto& [name, mode] :
           {std::pair{"uncoordinated", explore::Coordination::Uncoordinated},
            std::pair{"dgm", explore::Coordination::Distributed}}) {
        if (a.coordination != "both" && a.coordination != name) continue;
        // One robot has nobody to coordinate with: run it once.
        if (n == 1 && mode == explore::Coordination::Distributed && a.coordination == "both")
          continue;
        nlohmann::json line = runOne(g, starts, mode, a.range);
        line["map"] = scenario ? scenario->name : a.map;
        line["robots"] = n;
        line["seed"] = seed;
        line["range"] = a.range;
        line["coordination"] = n == 1 ? "single" : name;
        failed += line["complete"].get<bool>() && line["valid"].get<bool>() ? 0 : 1;
        std::cout << line.dump() << std::endl;
      }
    }
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace mrp::bench
