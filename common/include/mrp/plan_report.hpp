// Machine-readable results: the JSON that tools print and scripts read.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "mrp/instance.hpp"
#include "mrp/path.hpp"
#include "mrp/plan_result.hpp"
#include "mrp/validator.hpp"

namespace mrp {

/// [x, y] of a cell.
nlohmann::json pointJson(const Grid& grid, Cell c);

/// Per robot: id, start, goal, cost and the path as [[x, y], ...] (tick k = entry k).
nlohmann::json pathsJson(const Instance& instance, const std::vector<Path>& paths);

/// status, solved, runtime_s, sum_of_costs, makespan, expansions, generated, failure, and the
/// independent validator's verdict (valid, conflicts, errors).
nlohmann::json resultJson(const MultiAgentResult& result, const ValidationReport& validation);

}  // namespace mrp
