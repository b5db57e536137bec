#include "mrp/team/member.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "mrp/distance_table.hpp"
#include "mrp/team/world_model.hpp"

namespace mrp::team {

namespace {

constexpr std::size_t kTrailLength = 64;
constexpr int kStandingTicks = 3;  // a robot seen in one cell this long is planned around
constexpr int kGiveWayTicks = 3;   // a planning robot beside us this long may wait for our cell

int chebyshev(const Grid& g, Cell a, Cell b) {
  const Point p = g.pointOf(a);
  const Point q = g.pointOf(b);
  return std::max(std::abs(p.x - q.x), std::abs(p.y - q.y));
}

bool adjacent(const Grid& g, Cell a, Cell b) {
  const Point p = g.pointOf(a);
  const Point q = g.pointOf(b);
  return std::abs(p.x - q.x) + std::abs(p.y - q.y) == 1;
}

const SeenRobot* known(const Perception& seen, RobotId id) {
  for (const SeenRobot& r : seen.robots)
    if (r.id == id && r.cells.size() == 1) return &r;
  return nullptr;
}

}  // namespace

TeamMember::TeamMember(const Grid& grid, MemberSetup setup, Cell start)
    : grid_(grid),
      setup_(std::move(setup)),
      cell_(start),
      succession_(setup_.line, setup_.self, setup_.lost_after),
      following_(setup_.line.front()),
      to_goal_(grid, setup_.goal) {}

void TeamMember::followRoute(std::vector<Cell> route) {
  if (route.empty() || route.back() != setup_.goal) return;
  setup_.route = std::move(route);
  next_waypoint_ = 0;
  passWaypointsAt(cell_);
}

void TeamMember::passWaypointsAt(Cell at) {
  while (next_waypoint_ + 1 < setup_.route.size() && at == setup_.route[next_waypoint_])
    ++next_waypoint_;
}

Cell TeamMember::goalOf(RobotId id) const {
  const auto it = std::find(setup_.line.begin(), setup_.line.end(), id);
  return it == setup_.line.end()
             ? kNoCell
             : setup_.line_goals[static_cast<std::size_t>(it - setup_.line.begin())];
}

bool TeamMember::done() const {
  if (leading() || !setup_.follow_neighbours) return cell_ == setup_.goal || settled_;
  return leader_arrived_ && leader_cell_ != kNoCell &&
         chebyshev(grid_, cell_, leader_cell_) <= setup_.spacing + 1;
}

Cell TeamMember::step(int tick, const Perception& seen) {
  if (seen.tick != tick - 1) return cell_;  // a late sensor: staying is safe
  const std::vector<Cell> view = visibleCells(grid_, cell_, setup_.sensor_range);
  observe(seen, view);
  const SeenRobot* leader = leading() ? nullptr : known(seen, following_);
  if (leader != nullptr && !leader->alive) leader = nullptr;
  Cell target = leading() ? leaderTarget() : followerTarget(leader, seen);
  const std::vector<Cell> blocked = standingCells(seen);
  settled_ = false;
  if (target == setup_.goal && target != cell_) {
    target = settleTarget(blocked);
    settled_ = target == cell_;
  }
  const auto visible = [&](Cell c) { return std::binary_search(view.begin(), view.end(), c); };
  if (const std::vector<Cell> away = wayOutFor(seen); !away.empty()) {
    const Cell moved = localMove(grid_, setup_.self, cell_, away, tick, seen, visible);
    if (moved != cell_) {
      ++gave_way_;
      return cell_ = moved;
    }
  }
  if (target == kNoCell || target == cell_) return cell_;
  cell_ = localMove(grid_, setup_.self, cell_, wishes(target, blocked), tick, seen, visible);
  return cell_;
}

std::vector<Cell> TeamMember::wayOutFor(const Perception& seen) const {
  for (const SeenRobot& r : seen.robots) {
    if (r.follows_rule || !r.alive || r.cells.size() != 1 || !grid_.adjacent(r.cells[0], cell_))
      continue;
    const auto s = standing_.find(r.id);
    if (s == standing_.end() || seen.tick - s->second.since < kGiveWayTicks) continue;
    // Out of its line first (it likely wants to go on through our cell), then straight back:
    // the cell straight back is the one two cells from it in a line.
    const Point p = grid_.pointOf(r.cells[0]);
    std::vector<Cell> away;
    for (const Cell n : grid_.neighbours(cell_))
      if (n != r.cells[0]) away.push_back(n);
    std::stable_partition(away.begin(), away.end(), [&](Cell n) {
      const Point q = grid_.pointOf(n);
      return q.x != p.x && q.y != p.y;
    });
    return away;
  }
  return {};
}

void TeamMember::observe(const Perception& seen, const std::vector<Cell>& view) {
  succession_.observe(seen);
  const RobotId before = following_;
  // An elected leader is followed by the rule of the sensor: the robots ahead of it in the line
  // are gone, and one out of view too long is still lost.
  for (auto it = setup_.line.begin(); elected_ && it != setup_.line.end() && *it != *elected_; ++it)
    succession_.learnDead(*it, seen.tick);
  following_ = succession_.leader(seen.tick + 1);
  if (following_ != before) {
    trail_.clear();
    leader_arrived_ = false;
  }
  std::set<RobotId> in_view;
  // A remembered robot whose cell we see empty has moved on.
  std::erase_if(standing_, [&](const auto& entry) {
    const Cell c = entry.second.cell;
    return std::binary_search(view.begin(), view.end(), c) &&
           std::none_of(seen.robots.begin(), seen.robots.end(), [&](const SeenRobot& r) {
             return r.id == entry.first &&
                    std::find(r.cells.begin(), r.cells.end(), c) != r.cells.end();
           });
  });
  for (const SeenRobot& r : seen.robots) {
    if (r.cells.size() != 1) continue;
    const Cell c = r.cells.front();
    auto [it, fresh] = standing_.try_emplace(r.id, Sighting{c, seen.tick, seen.tick});
    if (!fresh)
      it->second = it->second.cell == c ? Sighting{c, it->second.since, seen.tick}
                                        : Sighting{c, seen.tick, seen.tick};
    if (r.alive) in_view.insert(r.id);
    if (r.id != following_ || !r.alive || leading()) continue;
    // The robot we follow: its trail, heading, and progress along the route.
    if (!trail_.empty() && adjacent(grid_, trail_.back(), c))
      heading_ = directionOf(grid_, trail_.back(), c);
    if (trail_.empty() || trail_.back() != c) trail_.push_back(c);
    if (trail_.size() > kTrailLength) trail_.pop_front();
    leader_cell_ = c;
    passWaypointsAt(c);
    leader_arrived_ = c == goalOf(following_);
  }
  // Robots behind us in the line that were in view and are not any more.
  fell_out_.clear();
  const auto self = std::find(setup_.line.begin(), setup_.line.end(), setup_.self);
  // Only members whose slots lie well within our view are watched: the others' may not be.
  for (auto it = std::next(self); it != setup_.line.end(); ++it) {
    const Offset& o = setup_.line_offsets[static_cast<std::size_t>(it - setup_.line.begin())];
    const bool watched = o.cast<double>().norm() <= setup_.sensor_range - 1;
    if (watched && in_view_.count(*it) && !in_view.count(*it) && !succession_.seenDead(*it))
      fell_out_.insert(*it);
  }
  in_view_ = std::move(in_view);
}

Cell TeamMember::leaderTarget() {
  passWaypointsAt(cell_);
  // Pacing: wait for members that fell out of view, a while, not for ever.
  waiting_for_.insert(fell_out_.begin(), fell_out_.end());
  std::erase_if(waiting_for_,
                [&](RobotId id) { return in_view_.count(id) || succession_.seenDead(id); });
  if (waiting_for_.empty()) {
    waited_ = 0;
  } else if (waited_ < setup_.pace_patience) {
    ++waited_;
    ++paced_ticks_;
    return cell_;
  } else {
    waiting_for_.clear();
    waited_ = 0;
  }
  // A member leading (the leader lost) goes along what is left of the route to its own goal,
  // its slot at the team's: the team's goal may be held by the leader it lost sight of.
  if (next_waypoint_ + 1 == setup_.route.size()) return setup_.goal;
  return setup_.route[next_waypoint_];
}

Cell TeamMember::followerTarget(const SeenRobot* leader, const Perception& seen) const {
  // Once seen at the team's goal, the leader stays there: go to where we end.
  if (leader_arrived_) {
    if (!setup_.follow_neighbours) return setup_.goal;
    return chebyshev(grid_, cell_, leader_cell_) <= setup_.spacing ? cell_ : leader_cell_;
  }
  if (!setup_.follow_neighbours) {
    if (leader != nullptr) {
      const Cell slot = slotTarget(grid_, leader->cells.front(), heading_, setup_.offset, trail_,
                                   setup_.rank, setup_.spacing);
      return slot == kNoCell ? leader->cells.front() : slot;
    }
    return trail_.empty() ? kNoCell : trail_.back();
  }
  // Neighbours: towards the centroid of the team members in view (the leader counts twice),
  // stopping within the spacing of it.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 0.0;
  for (const SeenRobot& r : seen.robots) {
    if (!r.alive || r.cells.size() != 1) continue;
    if (std::find(setup_.line.begin(), setup_.line.end(), r.id) == setup_.line.end()) continue;
    const Point p = grid_.pointOf(r.cells.front());
    const double w = r.id == following_ ? 2.0 : 1.0;
    sum += w * Eigen::Vector2d(p.x, p.y);
    weight += w;
  }
  if (weight == 0.0) return trail_.empty() ? kNoCell : trail_.back();
  const Eigen::Vector2d centre = sum / weight;
  const Point here = grid_.pointOf(cell_);
  if ((centre - Eigen::Vector2d(here.x, here.y)).lpNorm<Eigen::Infinity>() <= setup_.spacing)
    return cell_;
  const Point c{static_cast<int>(std::lround(centre.x())),
                static_cast<int>(std::lround(centre.y()))};
  if (grid_.passable(c)) return grid_.cellOf(c);
  return leader != nullptr ? leader->cells.front() : (trail_.empty() ? kNoCell : trail_.back());
}

std::vector<Cell> TeamMember::standingCells(const Perception& seen) const {
  std::vector<Cell> blocked;
  for (const SeenRobot& r : seen.robots) {
    for (const Cell c : r.cells) {
      if (c == cell_) continue;
      if (!r.alive) blocked.push_back(c);
    }
  }
  // Robots seen standing a while, in view or remembered: our picture of a filled formation does
  // not change with what we happen to see.
  for (const auto& [id, at] : standing_) {
    if (id == setup_.self || at.cell == cell_) continue;
    if (at.last - at.since >= kStandingTicks) blocked.push_back(at.cell);
  }
  std::sort(blocked.begin(), blocked.end());
  blocked.erase(std::unique(blocked.begin(), blocked.end()), blocked.end());
  return blocked;
}

Cell TeamMember::settleTarget(const std::vector<Cell>& blocked) const {
  // Our goal held, or walled in, by robots parked for good (teammates that filled the slots
  // around it first): the free cell nearest to it that we can still reach.
  const Grid open = grid_.withBlocked(blocked);
  if (open.passable(setup_.goal) && DistanceTable(open, setup_.goal).reachable(cell_))
    return setup_.goal;
  const DistanceTable from_here(open, cell_);
  Cell best = cell_;
  for (Cell c = 0; c < grid_.size(); ++c) {
    if (!from_here.reachable(c) || !to_goal_.reachable(c)) continue;
    if (to_goal_.at(c) < to_goal_.at(best) || (to_goal_.at(c) == to_goal_.at(best) && c < best))
      best = c;
  }
  return best;
}

std::vector<Cell> TeamMember::wishes(Cell target, std::vector<Cell> blocked) const {
  std::erase(blocked, target);
  DistanceTable dist(grid_.withBlocked(blocked), target);
  if (!dist.reachable(cell_)) dist = DistanceTable(grid_, target);
  std::vector<Cell> out;
  for (const Cell n : grid_.neighbours(cell_))
    if (dist.at(n) < dist.at(cell_)) out.push_back(n);
  std::sort(out.begin(), out.end(), [&](Cell a, Cell b) {
    return dist.at(a) != dist.at(b) ? dist.at(a) < dist.at(b) : a < b;
  });
  out.push_back(cell_);
  return out;
}

}  // namespace mrp::team
