// mrp-plan: plans a scenario in one process (prioritized planning, CBS, EECBS, ECBS or LaCAM*),
// checks the result with the independent validator, and writes a JSON report and an SVG picture.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "mrp/cbs.hpp"
#include "mrp/guarded_main.hpp"
#include "mrp/input_error.hpp"
#include "mrp/lacam.hpp"
#include "mrp/log_level_option.hpp"
#include "mrp/parse_command_line.hpp"
#include "mrp/plan_report.hpp"
#include "mrp/prioritized_planner.hpp"
#include "mrp/scenario.hpp"
#include "mrp/svg_writer.hpp"
#include "mrp/validator.hpp"

namespace {

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw mrp::InputError(path + ": cannot write");
  out << text;
  if (!out) throw mrp::InputError(path + ": write failed");
}

/// The solver named on the command line (validated by CLI11's IsMember).
mrp::MultiAgentResult solve(const std::string& solver, const mrp::Instance& instance,
                            mrp::DistanceCache& distances, const mrp::PrioritizedOptions& options,
                            double w, const mrp::Deadline& deadline) {
  if (solver == "cbs") return mrp::solveCbs(instance, distances, {}, deadline).plan;
  if (solver == "eecbs" || solver == "ecbs") {
    const auto o = solver == "eecbs" ? mrp::CbsOptions::eecbs(w) : mrp::CbsOptions::ecbs(w);
    return mrp::solveCbs(instance, distances, o, deadline).plan;
  }
  if (solver == "lacam" || solver == "lacam-star") {
    mrp::LacamOptions o;
    o.anytime = solver == "lacam-star";
    return mrp::solveLacam(instance, distances, o, deadline).plan;
  }
  return mrp::planPrioritized(instance, distances, options, deadline);
}

void printResult(const mrp::Instance& instance, const mrp::MultiAgentResult& result,
                 const mrp::ValidationReport& validation) {
  if (result.solved()) {
    std::cout << "result   solved in " << result.stats.runtime_s << " s, sum of costs "
              << result.sum_of_costs << ", makespan " << result.makespan << ", expansions "
              << result.stats.expansions << "\n";
    std::cout << "check    " << (validation.valid() ? "valid" : "INVALID") << ", "
              << validation.conflicts.size() << " conflicts\n";
    for (const auto& c : validation.conflicts)
      std::cout << "  " << mrp::describe(c, instance) << "\n";
    for (const auto& e : validation.errors)
      std::cout << "  " << e << "\n";
  } else {
    std::cout << "result   " << mrp::toString(result.status) << ": " << result.failure << "\n";
  }
  for (const auto& warning : result.warnings)
    std::cout << "warning  " << warning << "\n";
}

int run(int argc, char** argv) {
  CLI::App app{
      "Plan a scenario in one process: prioritized planning (SIPP or space-time A*), "
      "CBS, EECBS, ECBS or LaCAM*"};
  mrp::addLogLevelOption(app, "mrp-plan");
  std::string scenario_file;
  std::string solver = "sipp";
  std::string order;
  bool rpp = false;
  int restarts = 0;
  double time_limit_s = 30.0;
  std::string report_file;
  std::string svg_file;
  app.add_option("scenario", scenario_file, "Scenario YAML file")->required();
  std::size_t agents = 0;
  double w = 1.2;
  app.add_option("--solver", solver,
                 "Prioritized planning with SIPP or space-time A*; CBS (optimal); EECBS or ECBS "
                 "(within --w of optimal); LaCAM (its first solution) or LaCAM* (improved until "
                 "--time-limit or proven optimal for the sum of loss)")
      ->check(CLI::IsMember({"sipp", "astar", "cbs", "eecbs", "ecbs", "lacam", "lacam-star"}))
      ->capture_default_str();
  app.add_option("--order", order, "Priority order (default: the scenario's planner.order)")
      ->check(CLI::IsMember({"id", "longest_first"}));
  app.add_flag("--rpp", rpp, "Avoid the start cells of lower-priority robots (revised PP)");
  app.add_option("--restarts", restarts,
                 "On failure, promote the failed robot and replan, this many times")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--time-limit", time_limit_s, "Deadline in seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--agents", agents, "Use only the first N robots")->check(CLI::PositiveNumber);
  app.add_option("--w", w, "EECBS / ECBS suboptimality bound")
      ->check(CLI::Range(1.0, 100.0))
      ->capture_default_str();
  app.add_option("--report", report_file, "Write the JSON report here");
  app.add_option("--svg", svg_file, "Write an animated SVG of the paths here");
  if (const auto code = mrp::parseCommandLine(app, argc, argv)) return *code;

  mrp::Scenario scenario = mrp::loadScenario(scenario_file);
  scenario.keepFirstRobots(agents);
  const mrp::Instance instance = scenario.instance();
  mrp::PrioritizedOptions options;
  options.order = order.empty() ? scenario.planner.order : mrp::parsePriorityOrder(order);
  options.avoid_lower_priority_starts = rpp || scenario.planner.avoid_lower_priority_starts;
  options.max_restarts = restarts;
  options.algorithm = solver == "sipp" ? mrp::SingleAgentAlgorithm::Sipp
                                       : mrp::SingleAgentAlgorithm::SpaceTimeAStar;

  mrp::DistanceCache distances(instance.grid);
  const bool prioritized = solver == "sipp" || solver == "astar";
  const std::string label = prioritized ? "pp-" + solver : solver;
  const mrp::Deadline deadline = mrp::Deadline::inSeconds(time_limit_s);
  const mrp::MultiAgentResult result = solve(solver, instance, distances, options, w, deadline);
  mrp::ValidationReport validation;
  if (result.solved()) validation = mrp::validateSolution(instance, result.paths);

  nlohmann::json report{{"scenario", scenario.name},
                        {"file", scenario.file.string()},
                        {"map", scenario.map_source},
                        {"width", instance.grid.width()},
                        {"height", instance.grid.height()},
                        {"robots_count", instance.agents.size()},
                        {"solver", label},
                        {"order", mrp::toString(options.order)},
                        {"rpp", options.avoid_lower_priority_starts}};
  report.update(mrp::resultJson(result, validation));
  report["robots"] = mrp::pathsJson(instance, result.paths);

  std::cout << "scenario " << scenario.name << ": " << instance.agents.size() << " robots on "
            << instance.grid.width() << "x" << instance.grid.height() << " map ("
            << scenario.map_source << ")\n";
  std::cout << "planner  " << label << ", order " << mrp::toString(options.order)
            << (options.avoid_lower_priority_starts ? ", rpp" : "") << "\n";
  printResult(instance, result, validation);
  if (!report_file.empty()) {
    writeFile(report_file, report.dump(2) + "\n");
    std::cout << "report   " << report_file << "\n";
  }
  if (!svg_file.empty()) {
    mrp::SvgOptions svg;
    svg.title = scenario.name + ": " + label + ", sum of costs " +
                std::to_string(result.sum_of_costs) + ", makespan " +
                std::to_string(result.makespan);
    writeFile(svg_file, mrp::renderSvg(instance, result.paths, svg));
    std::cout << "picture  " << svg_file << "\n";
  }
  return result.solved() && validation.valid() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return mrp::guardedMain([&] { return run(argc, argv); });
}
