// The validator's verdict on a planner's result, as one line for a test's failure message.
#pragma once

#include <string>

#include "mrp/instance.hpp"
#include "mrp/plan_result.hpp"
#include "mrp/validator.hpp"

namespace mrp::test {

/// Empty if the paths are a valid solution whose sum of costs is the one reported.
inline std::string planError(const Instance& instance, const MultiAgentResult& r) {
  const ValidationReport report = validateSolution(instance, r.paths);
  if (!report.conflicts.empty()) return describe(report.conflicts.front(), instance);
  if (!report.errors.empty()) return report.errors.front();
  if (report.sum_of_costs != r.sum_of_costs) return "reported sum of costs differs";
  return "";
}

}  // namespace mrp::test
