#include "mrp/explore/team_exploration.hpp"

#include <algorithm>
#include <deque>
#include <optional>

#include "mrp/distance_table.hpp"
#include "mrp/explore/belief_map.hpp"
#include "mrp/explore/greedy_mapping.hpp"
#include "mrp/reservation_table.hpp"
#include "mrp/single_agent_planner.hpp"
#include "mrp/timed_path.hpp"

namespace mrp::explore {

namespace {

constexpr int kTargetAttempts = 4;  // targets tried per replan when SIPP finds no way

struct Explorer {
  TimedPath path;
  Cell target = kNoCell;
  std::vector<std::uint8_t> visited;
};

class TeamRun {
 public:
  TeamRun(const Grid& truth, const std::vector<Cell>& starts, const TeamExplorationSettings& s)
      : truth_(truth),
        settings_(s),
        belief_(truth.width(), truth.height()),
        first_observer_(static_cast<std::size_t>(truth.size()), -1),
        several_(static_cast<std::size_t>(truth.size()), 0) {
    for (const Cell c : reachableCells(truth, starts))
      reachable_.push_back(c);
    for (const Cell s0 : starts) {
      Explorer e;
      e.path = TimedPath{0, {s0}};
      e.visited.assign(static_cast<std::size_t>(truth.size()), 0);
      robots_.push_back(std::move(e));
    }
    result_.executed.resize(starts.size());
    result_.distance.assign(starts.size(), 0);
  }

  TeamExplorationResult run() {
    for (int t = 0; t <= settings_.max_ticks; ++t) {
      moveAndSense(t);
      result_.coverage.push_back(belief_.knownCount());
      if (mapped()) {
        result_.complete = true;
        result_.exploration_ticks = t;
        break;
      }
      replan(t);
    }
    result_.cells_known = belief_.knownCount();
    return result_;
  }

 private:
  void moveAndSense(int t) {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      Explorer& e = robots_[i];
      const Cell c = e.path.at(t);
      Path& walked = result_.executed[i];
      if (!walked.empty() && walked.back() != c) {
        ++result_.distance[i];
        if (e.visited[static_cast<std::size_t>(c)]) ++result_.repeated_visits;
      }
      walked.push_back(c);
      e.visited[static_cast<std::size_t>(c)] = 1;
      const Observation o = sense(truth_, c, settings_.sensor);
      belief_.observe(o);
      for (const auto* cells : {&o.free, &o.blocked})
        for (const Cell seen : *cells)
          noteObserver(seen, static_cast<int>(i));
    }
  }

  void noteObserver(Cell c, int robot) {
    int& first = first_observer_[static_cast<std::size_t>(c)];
    if (first < 0) {
      first = robot;
    } else if (first != robot && !several_[static_cast<std::size_t>(c)]) {
      several_[static_cast<std::size_t>(c)] = 1;
      ++result_.cells_seen_by_several;
    }
  }

  bool mapped() const {
    return std::all_of(reachable_.begin(), reachable_.end(),
                       [&](Cell c) { return belief_.knownFree(c); });
  }

  int gain(Cell target, const std::vector<std::uint8_t>& claimed) const {
    int g = 0;
    forEachPredictedUnknown(belief_, target, settings_.sensor, [&](Cell u) {
      g += claimed.empty() || !claimed[static_cast<std::size_t>(u)] ? 1 : 0;
    });
    return g;
  }

  void replan(int t) {
    const bool dgm = settings_.coordination == Coordination::Distributed;
    std::vector<std::uint8_t> claimed;  // by robots 1..i-1 (DGM only)
    if (dgm) claimed.assign(static_cast<std::size_t>(truth_.size()), 0);
    std::optional<Grid> free;  // the known-free grid of this tick, made when first needed
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      Explorer& e = robots_[i];
      const Cell at = e.path.at(t);
      const bool arrived = t >= e.path.lastTick();
      if (e.target == kNoCell || arrived || gain(e.target, claimed) == 0) {
        if (!free) free = belief_.knownFreeGrid();
        choosePath(i, at, t, *free, claimed);
      }
      if (dgm) {
        Path ahead;
        for (int k = t; k <= e.path.lastTick(); ++k)
          ahead.push_back(e.path.at(k));
        claimSightings(belief_, ahead, settings_.sensor, claimed);
      }
    }
  }

  void choosePath(std::size_t i, Cell at, int t, const Grid& free,
                  const std::vector<std::uint8_t>& claimed) {
    Explorer& e = robots_[i];
    // The others' last cells are theirs for ever (their reservations say so): not targets.
    std::vector<std::uint8_t> avoid(static_cast<std::size_t>(truth_.size()), 0);
    ReservationTable table(free);
    for (std::size_t j = 0; j < robots_.size(); ++j) {
      if (j == i) continue;
      table.reservePath(robots_[j].path.cells, robots_[j].path.first_tick, t);
      avoid[static_cast<std::size_t>(robots_[j].path.cells.back())] = 1;
    }
    e.target = kNoCell;
    for (int attempt = 0; attempt < kTargetAttempts; ++attempt) {
      auto target = closestInformativeCell(belief_, at, settings_.sensor, claimed, avoid);
      // Everything left is claimed: help where the others go rather than stand idle.
      if (!target && !claimed.empty())
        target = closestInformativeCell(belief_, at, settings_.sensor, {}, avoid);
      if (!target) return;  // nothing left that we reach: stay
      if (target->cell == at) {
        e.path = TimedPath{t, {at}};
        e.target = at;
        return;
      }
      const DistanceTable h(free, target->cell);
      SingleAgentResult r = planSipp(table, h, {at, target->cell, t});
      ++result_.plans;
      if (r.solved()) {
        e.path = TimedPath{t, std::move(r.path)};
        e.target = target->cell;
        return;
      }
      avoid[static_cast<std::size_t>(target->cell)] = 1;  // not now: try the next closest
    }
  }

  const Grid& truth_;
  TeamExplorationSettings settings_;
  BeliefMap belief_;
  std::vector<Cell> reachable_;
  std::vector<Explorer> robots_;
  std::vector<int> first_observer_;
  std::vector<std::uint8_t> several_;
  TeamExplorationResult result_;
};

}  // namespace

std::vector<Cell> reachableCells(const Grid& truth, const std::vector<Cell>& starts) {
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(truth.size()), 0);
  std::deque<Cell> open;
  for (const Cell s : starts) {
    if (!truth.passable(s) || seen[static_cast<std::size_t>(s)]) continue;
    seen[static_cast<std::size_t>(s)] = 1;
    open.push_back(s);
  }
  std::vector<Cell> out;
  while (!open.empty()) {
    const Cell c = open.front();
    open.pop_front();
    out.push_back(c);
    for (const Cell n : truth.neighbours(c)) {
      if (seen[static_cast<std::size_t>(n)]) continue;
      seen[static_cast<std::size_t>(n)] = 1;
      open.push_back(n);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

TeamExplorationResult exploreAsTeam(const Grid& truth, const std::vector<Cell>& starts,
                                    const TeamExplorationSettings& settings) {
  return TeamRun(truth, starts, settings).run();
}

}  // namespace mrp::explore
