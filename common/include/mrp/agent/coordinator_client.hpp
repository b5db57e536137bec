// Coordinated mode (docs/design.md section 6): before the start, a robot asks the optional
// coordinator for a joint plan and adopts it as its reservation, executed like any other plan.
// When no plan comes in time, or once the run has started, the robot plans by itself.
#pragma once

#include <cstdint>
#include <optional>

#include "mrp/agent/messages.hpp"
#include "mrp/agent/plan_switch.hpp"
#include "mrp/path.hpp"
#include "mrp/tick_clock.hpp"

namespace mrp::agent {

class CoordinatorClient {
 public:
  /// Disabled: the robot plans by itself from the start.
  CoordinatorClient() = default;
  /// Waits for the coordinator's plan until `deadline`.
  explicit CoordinatorClient(Time deadline) : enabled_(true), deadline_(deadline) {}

  bool enabled() const { return enabled_; }
  /// A checked plan for us arrived at `tick`: taken unless too late (we plan by ourselves, or
  /// the run has started). True if taken.
  bool offer(const CoordinatedPlanMsg& plan, int tick);

  enum class Decision { PlanOurselves, Wait, Adopt };
  /// What to do instead of planning by ourselves, at `tick` and `now`.
  Decision decide(int tick, Time now);
  /// The plan to adopt (after Decision::Adopt).
  const Path& path() const { return *path_; }
  /// We published the coordinator's plan as our version `version`.
  void adopted(std::uint32_t version) { version_ = version; }
  /// True while the newest plan we hold is the coordinator's.
  bool holdsItsPlan(const PlanSwitch& plans) const;

  bool adoptedAny() const { return version_ != 0; }
  bool gaveUp() const { return given_up_; }
  /// The sum of costs of its joint solution (-1: none received).
  std::int64_t solutionSoc() const { return soc_; }

 private:
  bool enabled_ = false;
  Time deadline_{};
  std::optional<Path> path_;
  std::int64_t soc_ = -1;
  std::uint32_t version_ = 0;
  bool given_up_ = false;
};

}  // namespace mrp::agent
