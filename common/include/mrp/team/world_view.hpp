// The world model as a process keeps it (docs/teams.md, "Perception"): where every robot may be,
// from the reports it receives (each robot's state: its cell at a tick) and from the deaths it
// causes, and what each robot's sensor sees. A report may be late or missing: a robot moves at
// most one cell a tick, so the cells within as many steps of its last report cover it, and a
// later report narrows that down. The sensor is sound: a robot standing in a cell in view is
// always reported with that cell among its cells (WorldView.EveryRobotIsWhereTheViewSaysItMayBe).
#pragma once

#include <map>
#include <optional>
#include <set>
#include <vector>

#include "mrp/grid.hpp"
#include "mrp/team/local_rule.hpp"
#include "mrp/team/world_model.hpp"

namespace mrp::team {

class WorldView {
 public:
  /// `grid` must outlive the view. Every robot is known in its start cell at tick 0;
  /// `planners`: those that are not team robots (Body::follows_rule).
  WorldView(const Grid& grid, const std::map<RobotId, Cell>& starts,
            std::set<RobotId> planners = {});

  /// Robot `id` reported being in `cell` at `tick` (ignored for a robot declared dead).
  void report(RobotId id, int tick, Cell cell);
  /// Robot `id` died in `cell` (the world knows where its body is): there for ever, and dead
  /// in every view given from now on, of earlier ticks too (it will not move again).
  void died(RobotId id, Cell cell);

  /// Where robot `id` may be at `tick`: every free cell within as many steps of its reports
  /// before and after `tick` as the ticks between (one cell when it reported `tick`).
  std::vector<Cell> cellsAt(RobotId id, int tick) const;
  /// Every robot as the world knows it at `tick`.
  std::vector<Body> bodiesAt(int tick) const;
  /// What robot `observer` perceives at `tick` with a sensor of `range` cells; nullopt when its
  /// own cell at `tick` is not known (it then gets no view, and stays).
  std::optional<Perception> perceptionOf(RobotId observer, int tick, int range) const;

 private:
  /// The cells within `steps` moves of `from` (free cells only).
  std::vector<Cell> ball(Cell from, int steps) const;

  const Grid& grid_;
  std::map<RobotId, std::map<int, Cell>> reports_;  // per robot: tick -> cell
  std::map<RobotId, Cell> dead_;
  std::set<RobotId> planners_;
};

}  // namespace mrp::team
