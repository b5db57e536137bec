#include "mrp/agent/coordinator_client.hpp"

namespace mrp::agent {

bool CoordinatorClient::offer(const CoordinatedPlanMsg& plan, int tick) {
  // Too late once we plan by ourselves or the run has started: keep what the others know.
  if (version_ != 0 || given_up_ || tick >= 0) return false;
  path_ = plan.cells;
  soc_ = plan.sum_of_costs;
  return true;
}

CoordinatorClient::Decision CoordinatorClient::decide(int tick, Time now) {
  if (!enabled_ || given_up_ || version_ != 0) return Decision::PlanOurselves;
  // Its plan becomes our reservation, executed like any other (precedence, acknowledgements).
  if (path_) return Decision::Adopt;
  if (tick < 0 && now < deadline_) return Decision::Wait;
  given_up_ = true;  // absent, dead or too slow: plan by ourselves
  return Decision::PlanOurselves;
}

bool CoordinatorClient::holdsItsPlan(const PlanSwitch& plans) const {
  const OwnPlan* newest = plans.newest();
  return newest && version_ != 0 && newest->version == version_;
}

}  // namespace mrp::agent
