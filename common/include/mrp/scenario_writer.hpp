// Writes a scenario in the YAML format of docs/scenario-format.md, so that loadScenario reads
// back the same scenario: generated instances (mrp/corpus/) become files that mrp-plan, mrp-sim
// and mrp-run take like any hand-written one.
#pragma once

#include <string>

#include "mrp/scenario.hpp"

namespace mrp {

/// The YAML text of `scenario`: name, map, robots (with launch_tick when > 0), step_ms, seed,
/// max_ticks, planner, tasks, faults and coordinator (the last four when set). The map is
/// `map: {file: MAP_FILE}` if `map_file` is given (a path relative to the YAML file; write the
/// grid there with movingAiMapText), inline rows otherwise.
std::string scenarioYaml(const Scenario& scenario, const std::string& map_file = "");

/// What differs between two scenarios in what scenarioYaml writes (the file and map_source
/// aside), e.g. "robots[2].launch_tick: 6 vs 0"; "" if nothing does.
std::string firstDifference(const Scenario& a, const Scenario& b);

}  // namespace mrp
