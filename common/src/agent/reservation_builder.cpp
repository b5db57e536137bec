#include "mrp/agent/reservation_builder.hpp"

#include <algorithm>
#include <memory>

namespace mrp::agent {

namespace {

void reserveOverduePath(ReservationTable& table, const PeerView& p, int now, int anchor_tick) {
  // A robot above us that is behind its schedule (waiting for someone, perhaps us) will still
  // walk the rest of its plan, later than planned: keep out of its way as if it went on from
  // where it is at our first tick, so that we step aside instead of both waiting for ever.
  if (now < 0 || !p.has_state || p.executing_version == 0 ||
      p.latestVersion() != p.executing_version)
    return;
  const TimedPath* plan = p.executingPlan();
  if (!plan) return;
  const TimedPath& path = *plan;
  const int step = std::max(p.step_index, 0);
  if (step >= static_cast<int>(path.cells.size()) || path.first_tick + step >= anchor_tick) return;
  const Path rest(path.cells.begin() + step, path.cells.end());
  table.reserveVertexRange(rest.front(), std::max(now, 0), anchor_tick);
  table.reservePath(rest, anchor_tick);
}

void keepOutOfTheWayOf(ReservationTable& table, const PeerView& p, int now, int anchor_tick,
                       int slack) {
  // It goes first: it enters our cell the tick after we leave it and walks the rest of its
  // plan from there. Keep out of each of its cells from then until `patience` ticks after it
  // would pass, so that a late start of its new plan (it replans against ours) still fits; we
  // may go ahead of it down a corridor to a side cell. (Keeping out of all its remaining cells
  // until it had passed them left a robot parked in a corridor nowhere to go: it never
  // yielded, and the waiter and every robot below it stood still.)
  const TimedPath* plan = p.executingPlan();
  if (!plan) return;
  const TimedPath& path = *plan;
  const int step = std::max(p.step_index, 0);
  const int n = static_cast<int>(path.cells.size());
  if (step >= n) return;
  table.reserveVertexRange(path.cells[static_cast<std::size_t>(step)], std::max(now, 0),
                           anchor_tick + slack);
  for (int k = step + 1; k < n; ++k) {
    const Cell c = path.cells[static_cast<std::size_t>(k)];
    const int at = anchor_tick + (k - step);
    if (k + 1 == n) {
      table.reserveForever(c, at);
    } else {
      table.reserveVertexRange(c, at, at + slack);
    }
  }
}

}  // namespace

bool parkedForGood(const PeerView& p) {
  if (p.status == PeerStatus::Arrived) return true;
  const TimedPath* plan = p.executingPlan();
  return plan && p.latestVersion() == p.executing_version &&
         p.step_index + 1 >= static_cast<int>(plan->cells.size());
}

namespace {

ReservationTable& scratchTable(const Grid& grid) {
  // One per thread, for the grid of its last call (a grid of another size at the same address
  // gets a new one).
  thread_local std::unique_ptr<ReservationTable> table;
  thread_local Cell cells = 0;
  if (table && &table->grid() == &grid && cells == grid.size()) {
    table->clear();
  } else {
    table = std::make_unique<ReservationTable>(grid);
    cells = grid.size();
  }
  return *table;
}

}  // namespace

const ReservationTable& buildReservations(const Grid& grid, const PeerTable& peers,
                                          const ReservationRequest& r) {
  ReservationTable& table = scratchTable(grid);
  const int from = std::max(r.now, 0);
  for (const PeerView& p : peers.all()) {
    const RobotId id = p.id;
    if (r.yielding_to == id) keepOutOfTheWayOf(table, p, r.now, r.anchor_tick, r.patience_ticks);
    if (!p.alive) {
      for (const Cell dead : p.deadCells())
        if (dead != r.held_cell) table.reserveForever(dead, 0);
      continue;
    }
    if (r.through_parked && p.cell != kNoCell && parkedForGood(p)) {
      table.reserveVertexRange(p.cell, from, from + r.patience_ticks);
      continue;
    }
    if (p.priority < r.self) {
      if (const TimedPath* theirs = p.latestPlan()) {
        // What their plan did before our plan can start is never asked.
        table.reservePath(theirs->cells, theirs->first_tick, std::min(from, r.anchor_tick));
        table.reserveVertexRange(theirs->cells.front(), from, theirs->first_tick - 1);
        reserveOverduePath(table, p, r.now, r.anchor_tick);
      }
    } else if (r.avoid_lower_priority_starts && !p.plans.empty()) {
      table.reserveForever(p.plans.begin()->second.cells.front(), 0);  // RPP
    }
    if (r.escape && p.cell != kNoCell) {
      // Around the robots in the way; one parked at its goal will not leave it.
      if (p.status == PeerStatus::Arrived) {
        table.reserveForever(p.cell, from);
      } else {
        table.reserveVertexRange(p.cell, from, from + r.patience_ticks);
      }
    }
  }
  if (r.team_robots != nullptr) {
    for (const team::SeenRobot& seen : r.team_robots->view().robots) {
      for (const Cell c : seen.cells) {
        if (c == r.held_cell) continue;
        if (!seen.alive && c != r.goal)
          table.reserveForever(c, from);
        else
          table.reserveVertexRange(c, from, from + r.patience_ticks);
      }
    }
  }
  return table;
}

}  // namespace mrp::agent
