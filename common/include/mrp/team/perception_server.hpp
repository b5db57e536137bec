// The world model's side of a team run with processes (docs/teams.md, "Perception"), as a pure
// state machine: the robots' state reports and the deaths it causes in, each live robot's view
// out, once a tick. The view of tick t - 1 goes out as soon as every live robot reported its
// cell at t - 1, and at the latest a fifth into tick t (a robot waits for it until 60 % of the
// tick, and stays without it): a missing report widens that robot's cells (WorldView), it never
// holds the others up.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "mrp/scenario.hpp"
#include "mrp/team/perception_check.hpp"
#include "mrp/team/world_view.hpp"
#include "mrp/tick_clock.hpp"

namespace mrp::team {

class PerceptionServer {
 public:
  /// `scenario` must outlive the server; every robot is in its start cell at tick 0.
  explicit PerceptionServer(const Scenario& scenario);

  /// Tick 0 starts at `epoch`.
  void go(Time epoch);
  /// Robot `id` reported its cell at `tick` (reports before tick 0 or of the dead are ignored).
  void report(RobotId id, int tick, Cell cell);
  /// Robot `id` died in `cell`, where its body stays.
  void died(RobotId id, Cell cell);

  /// The views due by `now` (nothing before GO).
  std::vector<PerceptionSample> due(Time now);
  /// When a view falls due without more reports (nullopt before GO).
  std::optional<Time> nextDeadline() const;

  /// Views sent when every report was in, and at the deadline without some.
  int viewsOnTime() const { return on_time_; }
  int viewsAtDeadline() const { return at_deadline_; }

 private:
  bool allReported(int tick) const;

  const Scenario& scenario_;
  WorldView world_;
  std::map<RobotId, int> range_;        // each robot's sensor
  std::map<RobotId, int> last_report_;  // the newest tick each live robot reported
  std::optional<TickClock> clock_;
  int next_ = 0;  // the tick whose views go out next
  int on_time_ = 0;
  int at_deadline_ = 0;
};

}  // namespace mrp::team
