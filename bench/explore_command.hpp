// `mrp-bench explore`: teams exploring a MovingAI map in one process (docs/benchmarks.md,
// "Exploration"): one robot, uncoordinated greedy robots and Distributed Greedy Mapping.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace mrp::bench {

struct ExploreArgs {
  std::string map;
  /// An exploration scenario instead of --map: its map, its sensor range, and the starts of
  /// its first N robots (one run per N), as `mrp-sim --agents N` runs the robots.
  std::string scenario;
  std::vector<std::size_t> robots{1, 2, 4, 8, 16};
  int range = 4;
  std::size_t seeds = 5;
  std::uint64_t first_seed = 1;
  std::string coordination = "both";
};

CLI::App* addExploreCommand(CLI::App& app, ExploreArgs& a);
/// One JSON line per (N, seed, coordination) on stdout; exit status 0, 1 if a run failed.
int runExplore(ExploreArgs a);

}  // namespace mrp::bench
