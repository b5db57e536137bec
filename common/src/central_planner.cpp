#include "mrp/central_planner.hpp"

#include <stdexcept>

#include "mrp/cbs.hpp"
#include "mrp/lacam.hpp"
#include "mrp/validator.hpp"

namespace mrp {

CentralSolver parseCentralSolver(const std::string& name) {
  if (name == "auto") return CentralSolver::Auto;
  if (name == "cbs") return CentralSolver::Cbs;
  if (name == "lacam") return CentralSolver::Lacam;
  throw std::invalid_argument("unknown central solver '" + name +
                              "' (expected auto, cbs or lacam)");
}

namespace {

/// The plan if the validator accepts it; else a failure that says why (a solver bug).
bool accept(const Instance& instance, MultiAgentResult plan, const std::string& solver,
            CentralPlan& out) {
  if (!plan.solved()) {
    out.plan = std::move(plan);
    return false;
  }
  const ValidationReport report = validateSolution(instance, plan.paths);
  if (!report.valid()) {
    out.plan.status = PlanStatus::NoPath;
    out.plan.failure = solver + " returned an invalid plan";
    return false;
  }
  out.plan = std::move(plan);
  out.solver = solver;
  return true;
}

}  // namespace

CentralPlan planCentrally(const Instance& instance, DistanceCache& distances,
                          const CentralOptions& options, const Deadline& deadline) {
  const Stopwatch watch;
  CentralPlan out;
  if (options.solver != CentralSolver::Lacam) {
    CbsOptions cbs = options.w > 1.0 ? CbsOptions::eecbs(options.w) : CbsOptions{};
    cbs.max_hl_nodes = options.cbs_max_hl_nodes;
    const Deadline stage = options.solver == CentralSolver::Auto
                               ? deadline.within(deadline.secondsLeft() * options.cbs_share)
                               : deadline;
    const bool done = accept(instance, solveCbs(instance, distances, cbs, stage).plan,
                             options.w > 1.0 ? "eecbs" : "cbs", out);
    if (done || options.solver == CentralSolver::Cbs || out.plan.status == PlanStatus::NoPath) {
      out.plan.stats.runtime_s = watch.seconds();
      return out;
    }
  }
  LacamOptions lacam;
  lacam.anytime = false;  // the robots are waiting: its first solution
  accept(instance, solveLacam(instance, distances, lacam, deadline).plan, "lacam", out);
  out.plan.stats.runtime_s = watch.seconds();
  return out;
}

}  // namespace mrp
