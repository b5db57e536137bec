// mrp-corpus: writes the corpus of hard instances (mrp/corpus/hard_instances.hpp) as scenario
// files that mrp-plan, mrp-sim and mrp-run take, one YAML and one .map per instance, with an
// index.json of each instance's family, seed and solvability (the CBS optimum where proven).
// docs/corpus.md describes the families.
#include <CLI/CLI.hpp>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "mrp/corpus/hard_instances.hpp"
#include "mrp/corpus/solvability.hpp"
#include "mrp/guarded_main.hpp"
#include "mrp/input_error.hpp"
#include "mrp/movingai.hpp"
#include "mrp/parse_command_line.hpp"
#include "mrp/scenario.hpp"
#include "mrp/scenario_writer.hpp"

namespace {

namespace fs = std::filesystem;
using mrp::InputError;
using mrp::corpus::CorpusFamily;

struct Options {
  std::string families = "all";
  std::string seeds = "1-20";
  std::string out;
  std::int64_t cbs_nodes = mrp::corpus::SolvabilityOptions{}.max_hl_nodes;
  double cbs_seconds = mrp::corpus::SolvabilityOptions{}.max_seconds;
  double ecbs_w = mrp::corpus::SolvabilityOptions{}.suboptimality;
  bool quiet = false;
};

/// "all" or names separated by commas.
std::vector<CorpusFamily> parseFamilies(const std::string& text) {
  if (text == "all") return mrp::corpus::allFamilies();
  std::vector<CorpusFamily> out;
  std::string known;
  for (const CorpusFamily f : mrp::corpus::allFamilies())
    known += std::string(known.empty() ? "" : ", ") + toString(f);
  for (std::size_t begin = 0; begin <= text.size();) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string name = text.substr(begin, end - begin);
    const auto family = mrp::corpus::parseFamily(name);
    if (!family)
      throw InputError("--family: unknown family '" + name + "' (one of all, " + known + ")");
    out.push_back(*family);
    begin = end + 1;
  }
  return out;
}

std::uint64_t parseSeed(const std::string& text) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    throw InputError("--seeds: '" + text + "' is not a seed (a whole number >= 0)");
  return v;
}

/// "A-B" (inclusive) or "A".
std::pair<std::uint64_t, std::uint64_t> parseSeeds(const std::string& text) {
  const std::size_t dash = text.find('-');
  const std::uint64_t first = parseSeed(text.substr(0, dash));
  const std::uint64_t last = dash == std::string::npos ? first : parseSeed(text.substr(dash + 1));
  if (last < first) throw InputError("--seeds: " + text + " ends before it begins");
  if (last - first >= 1000000) throw InputError("--seeds: " + text + " is more than a million");
  return {first, last};
}

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  if (!(out << text) || !out.flush()) throw InputError(path.string() + ": cannot write");
}

nlohmann::json writeInstance(CorpusFamily family, std::uint64_t seed, const fs::path& dir,
                             const mrp::corpus::SolvabilityOptions& cbs) {
  const mrp::Scenario s = mrp::corpus::generateHard(family, seed);
  const std::string map_file = s.name + ".map";
  const fs::path yaml = dir / (s.name + ".yaml");
  writeFile(dir / map_file, mrp::movingAiMapText(s.grid));
  writeFile(yaml, "# " + std::string(toString(family)) + ", seed " + std::to_string(seed) +
                      ": written by mrp-corpus (docs/corpus.md)\n" +
                      mrp::scenarioYaml(s, map_file));
  // What a user will run must be what was generated and checked.
  if (const std::string d = mrp::firstDifference(s, mrp::loadScenario(yaml)); !d.empty())
    throw std::runtime_error(yaml.string() + " does not load back as generated: " + d);
  const mrp::corpus::SolvabilityReport r = mrp::corpus::checkSolvable(s, cbs);
  int late = 0;
  for (const mrp::RobotSpec& robot : s.robots)
    late += robot.launch_tick > 0;
  nlohmann::json solvable = nullptr;
  if (r.verdict != mrp::corpus::Solvability::Unknown)
    solvable = r.verdict == mrp::corpus::Solvability::Solvable;
  return {{"name", s.name},
          {"family", toString(family)},
          {"seed", seed},
          {"file", yaml.filename().string()},
          {"width", s.grid.width()},
          {"height", s.grid.height()},
          {"robots", s.robots.size()},
          {"late_robots", late},
          {"tasks", s.tasks.size()},
          {"solvable", solvable},
          {"solvability", toString(r.verdict)},
          {"reason", r.reason},
          // The optimum where CBS proved it; the best plan found and the lower bound always.
          {"cbs_sum_of_costs", r.optimal ? nlohmann::json(r.sum_of_costs) : nullptr},
          {"cbs_makespan", r.optimal ? nlohmann::json(r.makespan) : nullptr},
          {"best_sum_of_costs", r.sum_of_costs >= 0 ? nlohmann::json(r.sum_of_costs) : nullptr},
          {"lower_bound", r.lower_bound}};
}

int run(const Options& opt) {
  const std::vector<CorpusFamily> families = parseFamilies(opt.families);
  const auto [first, last] = parseSeeds(opt.seeds);
  const fs::path dir(opt.out);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw InputError("--out: cannot make the folder " + opt.out);
  mrp::corpus::SolvabilityOptions cbs;
  cbs.max_hl_nodes = opt.cbs_nodes;
  cbs.max_seconds = opt.cbs_seconds;
  cbs.suboptimality = opt.ecbs_w;
  nlohmann::json instances = nlohmann::json::array();
  for (const CorpusFamily family : families) {
    for (std::uint64_t seed = first;; ++seed) {
      instances.push_back(writeInstance(family, seed, dir, cbs));
      const nlohmann::json& i = instances.back();
      if (!opt.quiet)
        std::cerr << i["name"].get<std::string>() << ": " << i["robots"] << " robots, "
                  << i["tasks"] << " tasks, " << i["solvability"].get<std::string>() << " ("
                  << i["reason"].get<std::string>() << ")\n";
      if (seed == last) break;
    }
  }
  const nlohmann::json index{{"solver",
                              {{"max_hl_nodes", cbs.max_hl_nodes},
                               {"max_seconds", cbs.max_seconds},
                               {"ecbs_w", cbs.suboptimality}}},
                             {"instances", instances}};
  writeFile(dir / "index.json", index.dump(2) + "\n");
  int solvable = 0;
  for (const auto& i : instances)
    solvable += i["solvable"] == true;
  std::cout << "wrote " << instances.size() << " instances (" << solvable << " solvable) to "
            << (dir / "index.json").string() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Write the corpus of hard instances (docs/corpus.md) as scenario files, with an "
      "index.json of each one's solvability (ECBS, and the CBS optimum where proven)"};
  Options opt;
  std::string names;
  for (const CorpusFamily f : mrp::corpus::allFamilies())
    names += std::string(names.empty() ? "" : ", ") + toString(f);
  app.add_option("--family", opt.families, "Families, comma separated, or all (" + names + ")")
      ->capture_default_str();
  app.add_option("--seeds", opt.seeds, "Seeds A-B (both included) or one seed A")
      ->capture_default_str();
  app.add_option("--out", opt.out, "Folder to write the scenarios, maps and index.json to")
      ->required();
  app.add_option("--cbs-nodes", opt.cbs_nodes, "High-level node budget of each CBS or ECBS search")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{100000000}))
      ->capture_default_str();
  app.add_option("--cbs-seconds", opt.cbs_seconds,
                 "Wall-clock limit of each search, above the node budget (0: none)")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  app.add_option("--ecbs-w", opt.ecbs_w, "ECBS bound w of the search for any solution")
      ->check(CLI::Range(1.01, 100.0))
      ->capture_default_str();
  app.add_flag("--quiet", opt.quiet, "No line per instance on stderr");
  if (const auto code = mrp::parseCommandLine(app, argc, argv)) return *code;
  return mrp::guardedMain([&] { return run(opt); });
}
