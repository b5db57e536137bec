#include "mrp/task_sequence.hpp"

#include <algorithm>
#include <limits>

namespace mrp {

TaskCost TaskCostModel::legCost(Cell from, Cell to) const {
  const DistanceTable& table = distances_->get(to);
  return table.reachable(from) ? table.at(from) : kInfeasibleTaskCost;
}

TaskCost TaskCostModel::routeCost(Cell start, std::span<const Task> tasks) const {
  // A task the robot cannot reach costs kInfeasibleTaskCost and is skipped, as its plan skips
  // it. Each such task then saves that much when it goes: a robot cut off from several tasks
  // sells every one to a robot that reaches it (when the whole route cost "infeasible", losing
  // one of two unreachable tasks saved nothing, and the robot kept both for good).
  constexpr TaskCost kMost = std::numeric_limits<TaskCost>::max() / 2;
  TaskCost t = 0;
  TaskCost skipped = 0;
  Cell at = start;
  for (const Task& task : tasks) {
    const TaskCost to_first = legCost(at, task.firstCell());
    const TaskCost carry = to_first < kInfeasibleTaskCost && task.hasPickup()
                               ? legCost(task.pickup, task.delivery)
                               : 0;
    if (to_first >= kInfeasibleTaskCost || carry >= kInfeasibleTaskCost) {
      skipped = std::min(kMost, skipped + kInfeasibleTaskCost);
      continue;
    }
    t += to_first;
    if (objective_ == TaskObjective::FinishTime) t = std::max<TaskCost>(t, task.release_tick);
    t += carry;
    at = task.delivery;
  }
  return std::min(kMost, t + skipped);
}

TaskInsertion bestInsertion(const TaskCostModel& model, Cell start, std::span<const Task> route,
                            const Task& task) {
  // Full re-evaluation per position: with release ticks (FinishTime) a change early in the route
  // shifts every later wait, so leg deltas alone are not exact. Routes are short.
  const TaskCost base = model.routeCost(start, route);
  std::vector<Task> trial(route.begin(), route.end());
  trial.insert(trial.begin(), task);
  TaskInsertion best;
  for (std::size_t pos = 0; pos <= route.size(); ++pos) {
    if (pos > 0) std::swap(trial[pos - 1], trial[pos]);  // moves the task one slot later
    const TaskCost added = model.routeCost(start, trial) - base;
    if (added < best.added_cost) best = {pos, added};
  }
  return best;
}

TaskCost removalSaving(const TaskCostModel& model, Cell start, std::span<const Task> route,
                       std::size_t index) {
  std::vector<Task> rest(route.begin(), route.end());
  rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(index));
  return model.routeCost(start, route) - model.routeCost(start, rest);
}

std::vector<Task> orderByInsertion(const TaskCostModel& model, Cell start,
                                   std::span<const Task> tasks) {
  std::vector<Task> inserted;
  for (const Task& task : tasks) {
    const TaskInsertion ins = bestInsertion(model, start, inserted, task);
    inserted.insert(inserted.begin() + static_cast<std::ptrdiff_t>(ins.position), task);
  }
  std::vector<Task> route(tasks.begin(), tasks.end());
  TaskCost cost = model.routeCost(start, route);
  if (const TaskCost c = model.routeCost(start, inserted); c < cost) {
    route = std::move(inserted);
    cost = c;
  }
  // Relocation moves: each accepted move strictly lowers an integer cost, so this ends.
  for (bool improved = true; improved;) {
    improved = false;
    for (std::size_t i = 0; i < route.size(); ++i) {
      std::vector<Task> rest = route;
      const Task task = rest[i];
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
      const TaskInsertion ins = bestInsertion(model, start, rest, task);
      const TaskCost moved = model.routeCost(start, rest) + ins.added_cost;
      if (moved < cost) {
        rest.insert(rest.begin() + static_cast<std::ptrdiff_t>(ins.position), task);
        route = std::move(rest);
        cost = moved;
        improved = true;
      }
    }
  }
  return route;
}

TaskBundle::TaskBundle(const TaskCostModel& model, Cell start, std::vector<Task> route)
    : model_(&model), start_(start), route_(std::move(route)) {
  cost_ = model_->routeCost(start_, route_);
}

std::size_t TaskBundle::find(TaskId id) const {
  const auto it =
      std::find_if(route_.begin(), route_.end(), [id](const Task& t) { return t.id == id; });
  return static_cast<std::size_t>(it - route_.begin());
}

TaskInsertion TaskBundle::insertion(const Task& task) const {
  return bestInsertion(*model_, start_, route_, task);
}

TaskCost TaskBundle::removalSaving(std::size_t index) const {
  return mrp::removalSaving(*model_, start_, route_, index);
}

void TaskBundle::insert(const Task& task, std::size_t position) {
  route_.insert(route_.begin() + static_cast<std::ptrdiff_t>(position), task);
  cost_ = model_->routeCost(start_, route_);
}

Task TaskBundle::removeAt(std::size_t index) {
  const Task task = route_[index];
  route_.erase(route_.begin() + static_cast<std::ptrdiff_t>(index));
  cost_ = model_->routeCost(start_, route_);
  return task;
}

void TaskBundle::refresh() {
  cost_ = model_->routeCost(start_, route_);
  reorder();
}

TaskCost TaskBundle::reorder() {
  const TaskCost before = cost_;
  route_ = orderByInsertion(*model_, start_, route_);
  cost_ = model_->routeCost(start_, route_);
  return before - cost_;
}

}  // namespace mrp
