// mrp-bench: planners on MovingAI benchmarks, one JSON line per run on stdout, progress on stderr.
//   mrp-bench mapf --map M.map --scen S.scen --agents 10,50,100 [--solver pp-sipp] [--paths-out F]
//   mrp-bench sipp-query --map M.map --reserved 100 --queries 1000
//   mrp-bench lacam --map M.map --scen S.scen --agents 100,1000 [--first] [--pibt-runs N]
//   mrp-bench validate --map M.map --scen S.scen --agents K --paths P.txt
//   mrp-bench market [--map M.map] --robots 10,25,50 --tasks-per-robot 1,3 --seeds 5
//   mrp-bench cbs --map M.map --scen S.scen --agents 10,20 [--solver cbs-all|cbs-none|eecbs|ecbs
//     --w 1.2]
//     [--off corridor,rectangle,disjoint,...]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "explore_command.hpp"
#include "teams_command.hpp"
#include "mrp/auction.hpp"
#include "mrp/cbs.hpp"
#include "mrp/guarded_main.hpp"
#include "mrp/hungarian.hpp"
#include "mrp/input_error.hpp"
#include "mrp/lacam.hpp"
#include "mrp/log_level_option.hpp"
#include "mrp/movingai.hpp"
#include "mrp/parse_command_line.hpp"
#include "mrp/plan_report.hpp"
#include "mrp/prioritized_planner.hpp"
#include "mrp/validator.hpp"

namespace {

mrp::Instance scenInstance(const mrp::Grid& grid, const std::string& scen, std::size_t k) {
  mrp::Instance instance{grid, {}};
  const auto entries = mrp::loadMovingAiScen(scen, k, grid);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    instance.agents.push_back({static_cast<mrp::RobotId>(i), grid.cellOf(entries[i].start),
                               grid.cellOf(entries[i].goal)});
  }
  return instance;
}

/// A solver's result on one instance with its CPU seconds and the validator's report (empty
/// unless solved).
template <typename Result>
struct Timed {
  Result result;
  double cpu_s = 0.0;
  mrp::ValidationReport validation;
};

/// Runs `solve(instance, distances, deadline)` with a fresh distance cache (the BFS tables are
/// part of the time) and a CPU-time deadline, then validates the plan `plan(result)`.
template <typename Solve, typename Plan>
auto timedRun(const mrp::Instance& instance, double time_limit_s, Solve&& solve, Plan&& plan) {
  mrp::DistanceCache distances(instance.grid);
  const mrp::CpuStopwatch cpu;
  Timed<decltype(solve(instance, distances, mrp::Deadline::never()))> run{
      solve(instance, distances, mrp::Deadline::inCpuSeconds(time_limit_s)), 0.0, {}};
  run.cpu_s = cpu.seconds();
  const mrp::MultiAgentResult& p = plan(run.result);
  if (p.solved()) run.validation = mrp::validateSolution(instance, p.paths);
  return run;
}

int runMapf(const std::string& map_file, const std::string& scen_file,
            const std::vector<std::size_t>& agent_counts, const std::string& solver,
            const std::string& order, bool rpp, int restarts, double time_limit_s,
            const std::string& paths_out) {
  const mrp::Grid grid = mrp::loadMovingAiMap(map_file);
  std::ofstream paths_stream;
  if (!paths_out.empty()) {
    paths_stream.open(paths_out);
    if (!paths_stream) throw mrp::InputError(paths_out + ": cannot write");
  }
  mrp::PrioritizedOptions options;
  options.algorithm = solver == "pp-sipp" ? mrp::SingleAgentAlgorithm::Sipp
                                          : mrp::SingleAgentAlgorithm::SpaceTimeAStar;
  options.order = mrp::parsePriorityOrder(order);
  options.avoid_lower_priority_starts = rpp;
  options.max_restarts = restarts;
  for (const std::size_t k : agent_counts) {
    const mrp::Instance instance = scenInstance(grid, scen_file, k);
    // A fresh cache per run: BFS tables are part of the planning time we report.
    mrp::DistanceCache distances(grid);
    const mrp::CpuStopwatch cpu;
    const mrp::MultiAgentResult result = mrp::planPrioritized(
        instance, distances, options, mrp::Deadline::inCpuSeconds(time_limit_s));
    const double cpu_s = cpu.seconds();
    mrp::ValidationReport validation;
    if (result.solved()) validation = mrp::validateSolution(instance, result.paths);
    nlohmann::json line{{"map", std::filesystem::path(map_file).filename().string()},
                        {"scen", std::filesystem::path(scen_file).filename().string()},
                        {"K", k},
                        {"solver", solver},
                        {"order", order},
                        {"rpp", rpp},
                        {"max_restarts", restarts}};
    line.update(mrp::resultJson(result, validation));
    line["cpu_s"] = cpu_s;
    line.erase("errors");
    std::cout << line.dump() << std::endl;
    if (paths_stream) {
      paths_stream << nlohmann::json{{"map", map_file},
                                     {"scen", scen_file},
                                     {"K", k},
                                     {"robots", mrp::pathsJson(instance, result.paths)}}
                          .dump()
                   << "\n";
    }
    if (result.solved() && !validation.valid()) return 1;  // a planner bug, never a timing issue
  }
  return 0;
}

int runCbs(const std::string& map_file, const std::string& scen_file,
           const std::vector<std::size_t>& agent_counts, const std::string& solver, double w,
           double time_limit_s, const std::vector<std::string>& off) {
  const mrp::Grid grid = mrp::loadMovingAiMap(map_file);
  mrp::CbsOptions options;
  if (solver == "cbs-none") options = mrp::CbsOptions::none();
  if (solver == "ecbs") options = mrp::CbsOptions::ecbs(w);
  if (solver == "eecbs") options = mrp::CbsOptions::eecbs(w);
  for (const std::string& name : off) {
    if (name == "icbs") options.prioritize_conflicts = false;
    if (name == "bypass") options.bypass = false;
    if (name == "cat") options.conflict_avoidance = false;
    if (name == "wdg") options.wdg_heuristic = false;
    if (name == "target") options.target_reasoning = false;
    if (name == "rectangle") options.rectangle_reasoning = false;
    if (name == "corridor") options.corridor_reasoning = false;
    if (name == "disjoint") options.disjoint_splitting = false;
  }
  for (const std::size_t k : agent_counts) {
    const mrp::Instance instance = scenInstance(grid, scen_file, k);
    const auto run = timedRun(
        instance, time_limit_s,
        [&](const mrp::Instance& i, mrp::DistanceCache& d, const mrp::Deadline& deadline) {
          return mrp::solveCbs(i, d, options, deadline);
        },
        [](const mrp::CbsResult& r) -> const mrp::MultiAgentResult& { return r.plan; });
    const mrp::CbsResult& result = run.result;
    const double cpu_s = run.cpu_s;
    const mrp::ValidationReport& validation = run.validation;
    const mrp::CbsStats& s = result.stats;
    nlohmann::json conflicts;
    for (int i = 0; i < mrp::cbs::kConflictKinds; ++i) {
      conflicts[mrp::cbs::toString(static_cast<mrp::cbs::ConflictKind>(i))] =
          s.conflicts_split[static_cast<std::size_t>(i)];
    }
    nlohmann::json line{
        {"map", std::filesystem::path(map_file).filename().string()},
        {"scen", std::filesystem::path(scen_file).filename().string()},
        {"K", k},
        {"solver", solver},
        {"off", off},
        {"w", options.suboptimality},
        {"status", mrp::toString(result.plan.status)},
        {"solved", result.plan.solved()},
        {"valid", result.plan.solved() && validation.valid()},
        {"runtime_s", s.runtime_s},
        {"cpu_s", cpu_s},
        {"sum_of_costs", result.plan.solved() ? result.plan.sum_of_costs : -1},
        {"hl_expanded", s.hl_expanded},
        {"hl_generated", s.hl_generated},
        {"ll_expanded", s.ll_expanded},
        {"ll_searches", s.ll_searches},
        {"root_lower_bound", s.root_lower_bound},
        {"lower_bound", s.lower_bound},
        {"bypasses", s.bypasses},
        {"wdg_subproblems", s.wdg_subproblems},
        {"cardinal_splits", s.cardinal_splits},
        {"inner_rectangle_splits", s.inner_rectangle_splits},
        {"pseudo_corridor_splits", s.pseudo_corridor_splits},
        {"expanded_from",
         {{"cleanup", s.expanded_cleanup}, {"open", s.expanded_open}, {"focal", s.expanded_focal}}},
        {"conflicts_split", conflicts}};
    std::cout << line.dump() << std::endl;
    if (result.plan.solved() && !validation.valid()) return 1;  // a solver bug
  }
  return 0;
}

int runLacam(const std::string& map_file, const std::string& scen_file,
             const std::vector<std::size_t>& agent_counts, const mrp::LacamOptions& options,
             double time_limit_s) {
  const mrp::Grid grid = mrp::loadMovingAiMap(map_file);
  for (const std::size_t k : agent_counts) {
    const mrp::Instance instance = scenInstance(grid, scen_file, k);
    mrp::DistanceCache distances(grid);
    const mrp::CpuStopwatch cpu;
    const mrp::LacamResult result =
        mrp::solveLacam(instance, distances, options, mrp::Deadline::inCpuSeconds(time_limit_s));
    const double cpu_s = cpu.seconds();
    mrp::ValidationReport validation;
    if (result.plan.solved()) validation = mrp::validateSolution(instance, result.plan.paths);
    const mrp::LacamStats& s = result.stats;
    const bool solved = result.plan.solved();
    nlohmann::json line{{"map", std::filesystem::path(map_file).filename().string()},
                        {"scen", std::filesystem::path(scen_file).filename().string()},
                        {"K", k},
                        {"solver", options.anytime ? "lacam-star" : "lacam"},
                        {"status", mrp::toString(result.plan.status)},
                        {"solved", solved},
                        {"valid", solved && validation.valid()},
                        {"cpu_s", cpu_s},
                        {"sum_of_costs", solved ? result.plan.sum_of_costs : -1},
                        {"sum_of_loss", s.sum_of_loss},
                        {"makespan", solved ? result.plan.makespan : -1},
                        {"first_solution_s", s.first_solution_s},
                        {"first_sum_of_costs", s.first_sum_of_costs},
                        {"first_sum_of_loss", s.first_sum_of_loss},
                        {"improvements", s.improvements},
                        {"proved_optimal_loss", solved && s.exhausted},
                        {"iterations", s.iterations},
                        {"hl_nodes", s.hl_nodes},
                        {"ll_nodes", s.ll_nodes},
                        {"pibt_runs", options.pibt_runs},
                        {"space_utilization", options.space_utilization},
                        {"space_utilization_s", s.space_utilization_s},
                        {"space_utilization_collisions", s.space_utilization_collisions},
                        {"seed", options.seed}};
    if (solved && !validation.valid()) {
      line["errors"] = validation.errors;
      std::cout << line.dump() << std::endl;
      return 1;  // a solver bug
    }
    std::cout << line.dump() << std::endl;
  }
  return 0;
}

/// Reads another solver's plan: one line per agent of "x,y" cells separated by spaces (tick k is
/// entry k), as bench/run_planners_suite.py writes them from the peers' outputs.
std::vector<mrp::Path> readPlainPaths(const std::string& file, const mrp::Grid& grid) {
  std::ifstream in(file);
  if (!in) throw mrp::InputError(file + ": cannot read");
  std::vector<mrp::Path> paths;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    mrp::Path path;
    std::string cell;
    while (cells >> cell) {
      const auto comma = cell.find(',');
      if (comma == std::string::npos) throw mrp::InputError(file + ": bad cell '" + cell + "'");
      const mrp::Point p{std::stoi(cell.substr(0, comma)), std::stoi(cell.substr(comma + 1))};
      if (!grid.inBounds(p)) throw mrp::InputError(file + ": cell outside the map");
      path.push_back(grid.cellOf(p));
    }
    mrp::trimTrailingWaits(path);
    paths.push_back(std::move(path));
  }
  return paths;
}

int runValidate(const std::string& map_file, const std::string& scen_file, std::size_t k,
                const std::string& paths_file) {
  const mrp::Grid grid = mrp::loadMovingAiMap(map_file);
  const mrp::Instance instance = scenInstance(grid, scen_file, k);
  const std::vector<mrp::Path> paths = readPlainPaths(paths_file, grid);
  const mrp::ValidationReport report = mrp::validateSolution(instance, paths);
  std::cout << nlohmann::json{{"map", std::filesystem::path(map_file).filename().string()},
                              {"scen", std::filesystem::path(scen_file).filename().string()},
                              {"K", k},
                              {"valid", report.valid()},
                              {"sum_of_costs", report.sum_of_costs},
                              {"sum_of_loss", mrp::sumOfLoss(instance, paths)},
                              {"makespan", report.makespan},
                              {"conflicts", report.conflicts.size()},
                              {"errors", report.errors}}
                   .dump()
            << std::endl;
  return report.valid() ? 0 : 1;
}

int runSippQuery(const std::string& map_file, std::size_t reserved, std::size_t queries,
                 std::uint64_t seed) {
  const mrp::Grid grid = mrp::loadMovingAiMap(map_file);
  std::vector<mrp::Cell> free_cells;
  for (mrp::Cell c = 0; c < grid.size(); ++c) {
    if (grid.passable(c)) free_cells.push_back(c);
  }
  std::mt19937_64 rng(seed);
  std::shuffle(free_cells.begin(), free_cells.end(), rng);
  if (free_cells.size() < 2 * reserved + 2) throw mrp::InputError(map_file + ": map too small");
  // Reserved paths are a real prioritized plan of `reserved` random robots, so they are dense
  // and conflict-free like the ones an agent receives.
  mrp::Instance background{grid, {}};
  for (std::size_t i = 0; i < reserved; ++i) {
    background.agents.push_back(
        {static_cast<mrp::RobotId>(i), free_cells[i], free_cells[reserved + i]});
  }
  mrp::DistanceCache distances(grid);
  mrp::PrioritizedOptions background_options;
  background_options.max_restarts = 1000;
  const auto plan = mrp::planPrioritized(background, distances, background_options);
  if (!plan.solved()) throw mrp::InputError("background plan failed: " + plan.failure);
  mrp::ReservationTable table(grid);
  for (const auto& p : plan.paths)
    table.reservePath(p, 0);

  std::vector<mrp::Cell> starts;
  std::vector<mrp::Cell> goals;
  for (std::size_t i = 2 * reserved; i < free_cells.size(); ++i) {
    if (table.vertexFree(free_cells[i], 0)) starts.push_back(free_cells[i]);
    if (!table.blockedForever(free_cells[i])) goals.push_back(free_cells[i]);
  }
  std::uniform_int_distribution<std::size_t> pick_start(0, starts.size() - 1);
  std::uniform_int_distribution<std::size_t> pick_goal(0, goals.size() - 1);
  std::vector<double> sipp_us;
  std::vector<double> astar_us;
  std::size_t solved = 0;
  std::size_t mismatches = 0;
  for (std::size_t q = 0; q < queries; ++q) {
    const mrp::SingleAgentQuery query{starts[pick_start(rng)], goals[pick_goal(rng)], 0};
    const auto& h = distances.get(query.goal);  // cached: we time the search, not the BFS
    const auto s = mrp::planSipp(table, h, query);
    const auto a = mrp::planSpaceTimeAStar(table, h, query);
    sipp_us.push_back(s.stats.runtime_s * 1e6);
    astar_us.push_back(a.stats.runtime_s * 1e6);
    solved += s.solved();
    mismatches += s.arrival_tick != a.arrival_tick;
  }
  const auto percentile = [](std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
  };
  const double sipp_median = percentile(sipp_us, 0.5);
  const double astar_median = percentile(astar_us, 0.5);
  std::cout << nlohmann::json{{"map", std::filesystem::path(map_file).filename().string()},
                              {"reserved_paths", reserved},
                              {"queries", queries},
                              {"solved", solved},
                              {"arrival_mismatches", mismatches},
                              {"sipp_median_us", sipp_median},
                              {"sipp_p90_us", percentile(sipp_us, 0.9)},
                              {"sipp_max_us", percentile(sipp_us, 1.0)},
                              {"astar_median_us", astar_median},
                              {"astar_p90_us", percentile(astar_us, 0.9)},
                              {"astar_over_sipp_median", astar_median / sipp_median}}
                   .dump()
            << std::endl;
  return mismatches == 0 ? 0 : 1;
}

// Built-in map for `market`: 32 x 32 with 10 % random obstacles (fixed seed); instances only
// use the cells connected to the first free cell, so every task is reachable.
mrp::Grid builtinMarketMap() {
  std::mt19937_64 rng(1);
  std::bernoulli_distribution blocked(0.1);
  std::vector<std::uint8_t> cells(32 * 32);
  for (auto& c : cells)
    c = blocked(rng) ? 0 : 1;
  return mrp::Grid(32, 32, std::move(cells));
}

int runMarket(const std::string& map_file, const std::vector<std::size_t>& robot_counts,
              const std::vector<std::size_t>& tasks_per_robot, std::size_t seeds,
              std::uint64_t first_seed, double epsilon, std::size_t max_resales) {
  const mrp::Grid grid = map_file.empty() ? builtinMarketMap() : mrp::loadMovingAiMap(map_file);
  const std::string map_name = map_file.empty()
                                   ? "builtin-random-32-32-10"
                                   : std::filesystem::path(map_file).filename().string();
  std::vector<mrp::Cell> connected;
  {
    mrp::Cell first = 0;
    while (first < grid.size() && !grid.passable(first))
      ++first;
    const mrp::DistanceTable from_first(grid, first);
    for (mrp::Cell c = 0; c < grid.size(); ++c) {
      if (from_first.reachable(c)) connected.push_back(c);
    }
  }
  for (const std::size_t n : robot_counts) {
    for (const std::size_t per_robot : tasks_per_robot) {
      const std::size_t m = n * per_robot;
      if (connected.size() < n) throw mrp::InputError(map_name + ": too few free cells");
      for (std::uint64_t seed = first_seed; seed < first_seed + seeds; ++seed) {
        std::mt19937_64 rng(seed);
        std::vector<mrp::Cell> cells = connected;
        std::shuffle(cells.begin(), cells.end(), rng);
        const std::vector<mrp::Cell> starts(cells.begin(),
                                            cells.begin() + static_cast<std::ptrdiff_t>(n));
        std::uniform_int_distribution<std::size_t> pick(0, connected.size() - 1);
        std::vector<mrp::Task> tasks;
        for (std::size_t k = 0; k < m; ++k)
          tasks.push_back({static_cast<mrp::TaskId>(k), mrp::kNoCell, connected[pick(rng)], 0});
        // Random initial allocation with per_robot tasks each.
        std::vector<std::size_t> owner(m);
        for (std::size_t k = 0; k < m; ++k)
          owner[k] = k % n;
        std::shuffle(owner.begin(), owner.end(), rng);

        // BFS tables first, timed on their own: every variant then uses the same warm cache.
        mrp::DistanceCache distances(grid);
        const mrp::Stopwatch bfs_clock;
        for (const mrp::Task& t : tasks)
          distances.get(t.delivery);
        const double bfs_s = bfs_clock.seconds();
        const mrp::TaskCostModel model(distances);

        nlohmann::json optimum = nullptr;
        double hungarian_s = 0.0;
        if (m == n) {
          std::vector<std::vector<std::int64_t>> cost(n, std::vector<std::int64_t>(m));
          for (std::size_t r = 0; r < n; ++r) {
            for (std::size_t k = 0; k < m; ++k)
              cost[r][k] = model.routeCost(starts[r], std::span<const mrp::Task>(&tasks[k], 1));
          }
          const mrp::Stopwatch clock;
          optimum = mrp::solveAssignment(cost).total_cost;
          hungarian_s = clock.seconds();
        }

        struct Variant {
          std::string name;
          mrp::AuctionOptions options;
        };
        std::vector<Variant> variants{{"unlimited", {}}};
        variants.push_back({"capacity-chains", {}});
        variants.back().options.capacity = per_robot;
        variants.back().options.max_resales = max_resales;
        variants.push_back({"capacity-swaps", {}});
        variants.back().options.capacity = per_robot;
        variants.back().options.max_resales = 1;
        for (const Variant& v : variants) {
          const mrp::AuctionResult r =
              mrp::simulateAuction(distances, starts, tasks, owner, epsilon, v.options);
          nlohmann::json line{{"map", map_name},
                              {"N", n},
                              {"M", m},
                              {"seed", seed},
                              {"variant", v.name},
                              {"capacity", v.options.capacity},
                              {"max_resales", v.options.capacity ? v.options.max_resales : 0},
                              {"epsilon", epsilon},
                              {"initial_cost", r.initial_cost},
                              {"cost", r.total_cost},
                              {"optimum", optimum},
                              {"ratio", nullptr},
                              {"rounds", r.rounds},
                              {"trades", r.trades},
                              {"resales", r.resales},
                              {"converged", r.converged},
                              {"messages",
                               {{"offers", r.messages.offers},
                                {"bids", r.messages.bids},
                                {"winning_range_bids", r.messages.winning_range_bids},
                                {"resale_offers", r.messages.resale_offers},
                                {"resale_bids", r.messages.resale_bids},
                                {"awards", r.messages.awards},
                                {"accepts", r.messages.accepts},
                                {"total", r.messages.total()}}},
                              {"runtime_s", r.runtime_s},
                              {"hungarian_s", hungarian_s},
                              {"bfs_s", bfs_s}};
          if (m == n && optimum.get<std::int64_t>() > 0) {
            line["ratio"] = static_cast<double>(r.total_cost) /
                            static_cast<double>(optimum.get<std::int64_t>());
          }
          std::cout << line.dump() << std::endl;
        }
      }
    }
  }
  return 0;
}

/// The cbs subcommand's settings.
struct CbsArgs {
  std::string map;
  std::string scen;
  std::vector<std::size_t> agents{10};
  std::string solver = "cbs-all";
  double w = 1.2;
  double limit_s = 30.0;
  std::vector<std::string> off;
};

CLI::App* addCbsCommand(CLI::App& app, CbsArgs& a) {
  auto* cbs = app.add_subcommand("cbs", "CBS / EECBS / ECBS on the first K agents of a .scen");
  cbs->add_option("--map", a.map, "MovingAI .map")->required()->check(CLI::ExistingFile);
  cbs->add_option("--scen", a.scen, "MovingAI .scen")->required()->check(CLI::ExistingFile);
  cbs->add_option("--agents", a.agents, "Team sizes K, comma separated")->delimiter(',');
  cbs->add_option("--solver", a.solver)
      ->check(CLI::IsMember({"cbs-all", "cbs-none", "ecbs", "eecbs"}))
      ->capture_default_str();
  cbs->add_option("--w", a.w, "EECBS / ECBS suboptimality bound")
      ->check(CLI::Range(1.0, 100.0))
      ->capture_default_str();
  cbs->add_option("--time-limit", a.limit_s, "CPU seconds per run")->capture_default_str();
  cbs->add_option("--off", a.off, "Switch improvements off (ablation), comma separated")
      ->delimiter(',')
      ->check(CLI::IsMember(
          {"icbs", "bypass", "cat", "wdg", "target", "rectangle", "corridor", "disjoint"}));
  return cbs;
}

/// The lacam subcommand's settings.
struct LacamArgs {
  std::string map;
  std::string scen;
  std::vector<std::size_t> agents{100};
  double limit_s = 30.0;
  bool first_only = false;
  bool no_suo = false;
  mrp::LacamOptions options;
};

CLI::App* addLacamCommand(CLI::App& app, LacamArgs& a) {
  auto* lacam =
      app.add_subcommand("lacam", "LaCAM* (PIBT inside) on the first K agents of a .scen");
  lacam->add_option("--map", a.map, "MovingAI .map")->required()->check(CLI::ExistingFile);
  lacam->add_option("--scen", a.scen, "MovingAI .scen")->required()->check(CLI::ExistingFile);
  lacam->add_option("--agents", a.agents, "Team sizes K, comma separated")->delimiter(',');
  lacam->add_option("--time-limit", a.limit_s, "CPU seconds per run")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  lacam->add_flag("--first", a.first_only, "Stop at the first solution (LaCAM, not LaCAM*)");
  lacam->add_option("--pibt-runs", a.options.pibt_runs, "PIBT runs per successor, best kept")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  lacam->add_option("--seed", a.options.seed)->capture_default_str();
  lacam->add_flag("--no-space-utilization", a.no_suo, "PIBT without SUO paths to guide it");
  return lacam;
}

/// The validate subcommand's settings.
struct ValidateArgs {
  std::string map;
  std::string scen;
  std::size_t agents = 0;
  std::string paths;
};

CLI::App* addValidateCommand(CLI::App& app, ValidateArgs& a) {
  auto* validate = app.add_subcommand(
      "validate", "Check another solver's plan for the first K agents of a .scen");
  validate->add_option("--map", a.map, "MovingAI .map")->required()->check(CLI::ExistingFile);
  validate->add_option("--scen", a.scen, "MovingAI .scen")->required()->check(CLI::ExistingFile);
  validate->add_option("--agents", a.agents, "K")->required()->check(CLI::PositiveNumber);
  validate->add_option("--paths", a.paths, "One line per agent: x,y cells by tick")
      ->required()
      ->check(CLI::ExistingFile);
  return validate;
}

int run(int argc, char** argv) {
  CLI::App app{"mrp planner benchmarks on MovingAI maps; JSON lines on stdout"};
  mrp::addLogLevelOption(app, "mrp-bench");
  app.require_subcommand(1);

  auto* mapf = app.add_subcommand("mapf", "Prioritized planning on the first K agents of a .scen");
  std::string map_file;
  std::string scen_file;
  std::vector<std::size_t> agents{10};
  std::string solver = "pp-sipp";
  std::string order = "id";
  bool rpp = false;
  int restarts = 0;
  double time_limit_s = 30.0;
  std::string paths_out;
  mapf->add_option("--map", map_file, "MovingAI .map")->required()->check(CLI::ExistingFile);
  mapf->add_option("--scen", scen_file, "MovingAI .scen")->required()->check(CLI::ExistingFile);
  mapf->add_option("--agents", agents, "Team sizes K, comma separated")->delimiter(',');
  mapf->add_option("--solver", solver)
      ->check(CLI::IsMember({"pp-sipp", "pp-astar"}))
      ->capture_default_str();
  mapf->add_option("--order", order)
      ->check(CLI::IsMember({"id", "longest_first"}))
      ->capture_default_str();
  mapf->add_flag("--rpp", rpp, "Avoid lower-priority start cells");
  mapf->add_option("--restarts", restarts,
                   "On failure, promote the failed robot and replan, this many times")
      ->check(CLI::NonNegativeNumber);
  mapf->add_option("--time-limit", time_limit_s, "CPU seconds per run")->capture_default_str();
  mapf->add_option("--paths-out", paths_out, "Write the paths, one JSON line per run");

  auto* sipp =
      app.add_subcommand("sipp-query", "Time single SIPP and A* queries against reserved paths");
  std::string query_map;
  std::size_t reserved = 100;
  std::size_t queries = 1000;
  std::uint64_t seed = 1;
  sipp->add_option("--map", query_map, "MovingAI .map")->required()->check(CLI::ExistingFile);
  sipp->add_option("--reserved", reserved, "Reserved paths")->capture_default_str();
  sipp->add_option("--queries", queries, "Queries")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sipp->add_option("--seed", seed)->capture_default_str();

  auto* market = app.add_subcommand(
      "market", "Task auctions on random instances against the Hungarian optimum (M = N)");
  std::string market_map;
  std::vector<std::size_t> robots{10, 25, 50};
  std::vector<std::size_t> per_robot{1, 3};
  std::size_t seeds = 5;
  std::uint64_t first_seed = 1;
  double epsilon = 0.25;
  std::size_t max_resales = mrp::AuctionOptions{}.max_resales;
  market->add_option("--map", market_map, "MovingAI .map (default: built-in 32x32, 10 % blocked)")
      ->check(CLI::ExistingFile);
  market->add_option("--robots", robots, "Team sizes N, comma separated")->delimiter(',');
  market->add_option("--tasks-per-robot", per_robot, "M / N values, comma separated")
      ->delimiter(',');
  market->add_option("--seeds", seeds, "Instances per (N, M)")->capture_default_str();
  market->add_option("--first-seed", first_seed)->capture_default_str();
  market->add_option("--epsilon", epsilon)->check(CLI::NonNegativeNumber)->capture_default_str();
  market->add_option("--max-resales", max_resales, "Resale chain length of capacity-chains")
      ->capture_default_str();
  CbsArgs cbs_args;
  auto* cbs = addCbsCommand(app, cbs_args);
  LacamArgs lacam_args;
  auto* lacam = addLacamCommand(app, lacam_args);
  ValidateArgs validate_args;
  auto* validate = addValidateCommand(app, validate_args);
  mrp::bench::ExploreArgs explore_args;
  auto* explore = mrp::bench::addExploreCommand(app, explore_args);
  mrp::bench::TeamsArgs teams_args;
  auto* teams = mrp::bench::addTeamsCommand(app, teams_args);
  if (const auto code = mrp::parseCommandLine(app, argc, argv)) return *code;
  if (*explore) return mrp::bench::runExplore(explore_args);
  if (*teams) return mrp::bench::runTeams(teams_args);
  if (*mapf) {
    return runMapf(map_file, scen_file, agents, solver, order, rpp, restarts, time_limit_s,
                   paths_out);
  }
  if (*market) {
    return runMarket(market_map, robots, per_robot, seeds, first_seed, epsilon, max_resales);
  }
  if (*validate) {
    const ValidateArgs& a = validate_args;
    return runValidate(a.map, a.scen, a.agents, a.paths);
  }
  if (*lacam) {
    LacamArgs& a = lacam_args;
    a.options.anytime = !a.first_only;
    a.options.space_utilization = !a.no_suo;
    return runLacam(a.map, a.scen, a.agents, a.options, a.limit_s);
  }
  if (*cbs) {
    const CbsArgs& a = cbs_args;
    return runCbs(a.map, a.scen, a.agents, a.solver, a.w, a.limit_s, a.off);
  }
  return runSippQuery(query_map, reserved, queries, seed);
}

}  // namespace

int main(int argc, char** argv) {
  return mrp::guardedMain([&] { return run(argc, argv); });
}
