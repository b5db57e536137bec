// What the runner reports about the task market (docs/market.md), from the agents' task logs
// (robot-ID.tasks.log, lines "done TASK TICK") and summaries, with references computed here on
// the same instance.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "mrp/scenario.hpp"

namespace mrp::runner {

/// How often each task was done.
std::map<std::uint32_t, int> taskCompletions(const std::filesystem::path& log_dir);

/// The allocation the robots reached over DDS against references on the same instance:
/// `executed_cost`, the route cost (moves, BFS distances) of the tasks each robot did, in the
/// order it did them, from its start; `initial_cost` and `in_process_cost` of the in-process
/// market (mrp::simulateAuction, the same protocol: single-task trades, unlimited capacity, the
/// same initial allocation); `optimum` (Hungarian, one task per robot) when there are as many
/// tasks as robots; and the agents' own market figures (trades, rounds, messages, time to go
/// quiet).
nlohmann::json marketFigures(const Scenario& scenario, const std::filesystem::path& log_dir);

}  // namespace mrp::runner
