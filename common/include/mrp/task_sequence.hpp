// The cost of one robot doing an ordered list of tasks, and the insertion heuristic that the
// market's bids are made of: a robot's marginal cost for a task is the least length its route
// grows by when the task is inserted at the best position, and an owner's price is what its
// route shrinks by without the task. Pure functions over BFS distance tables, so an agent over
// DDS computes exactly the bids the in-process auction simulator does.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "mrp/distance_table.hpp"
#include "mrp/task.hpp"

namespace mrp {

using TaskCost = std::int64_t;
/// Cost of a route with a leg that has no path; large but far from overflow when summed.
inline constexpr TaskCost kInfeasibleTaskCost = std::numeric_limits<TaskCost>::max() / 1024;

enum class TaskObjective {
  /// Number of moves of the route: start -> (pickup ->) delivery -> next task ...; release
  /// ticks are ignored. The lecture's cost, and the default.
  PathLength,
  /// Tick at which the robot finishes its last task, waiting at a task's first cell until the
  /// task's release tick (summed over robots: the sum of costs of docs/design.md section 1).
  FinishTime,
};

/// Route costs from BFS distances (one table per target cell, cached and shared).
class TaskCostModel {
 public:
  explicit TaskCostModel(DistanceCache& distances,
                         TaskObjective objective = TaskObjective::PathLength)
      : distances_(&distances), objective_(objective) {}

  TaskObjective objective() const { return objective_; }
  /// Moves from `from` to `to`; kInfeasibleTaskCost when `to` cannot be reached.
  TaskCost legCost(Cell from, Cell to) const;
  /// Cost of the robot at `start` doing `tasks` in this order (0 for no task); each task it
  /// cannot reach adds kInfeasibleTaskCost and is skipped.
  TaskCost routeCost(Cell start, std::span<const Task> tasks) const;

 private:
  DistanceCache* distances_;
  TaskObjective objective_;
};

/// Where a task goes into a route and what it adds to the route's cost.
struct TaskInsertion {
  std::size_t position = 0;  // index the task will have in the route
  TaskCost added_cost = kInfeasibleTaskCost;
};

/// Cheapest insertion of `task` into `route` (ties: the earliest position).
TaskInsertion bestInsertion(const TaskCostModel& model, Cell start, std::span<const Task> route,
                            const Task& task);
/// How much cheaper `route` gets without its task at `index` (the rest keeps its order).
TaskCost removalSaving(const TaskCostModel& model, Cell start, std::span<const Task> route,
                       std::size_t index);

/// An order for `tasks` by the insertion heuristic: the cheaper of the given order and of
/// inserting the tasks one by one at their cheapest positions, then improved by moving single
/// tasks to their best position while that helps. Never costs more than the given order.
std::vector<Task> orderByInsertion(const TaskCostModel& model, Cell start,
                                   std::span<const Task> tasks);

/// The tasks one robot owns, in the order it will do them, and their cost: what an agent keeps
/// and bids from. Holds a pointer to the model, which must outlive it.
class TaskBundle {
 public:
  TaskBundle(const TaskCostModel& model, Cell start, std::vector<Task> route = {});

  Cell start() const { return start_; }
  const std::vector<Task>& route() const { return route_; }
  std::size_t size() const { return route_.size(); }
  TaskCost cost() const { return cost_; }
  /// Index of the task in the route, or size() if the bundle does not hold it.
  std::size_t find(TaskId id) const;
  bool contains(TaskId id) const { return find(id) < size(); }

  /// Marginal cost of taking `task` (the bid before epsilon).
  TaskInsertion insertion(const Task& task) const;
  /// What giving up the task at `index` saves (the price before epsilon).
  TaskCost removalSaving(std::size_t index) const;

  void insert(const Task& task, std::size_t position);
  /// Removes and returns the task at `index`; the others keep their order.
  Task removeAt(std::size_t index);
  /// Re-orders the route by orderByInsertion; returns how much the cost dropped (>= 0).
  TaskCost reorder();
  /// The model's distances changed (cells blocked for ever): recomputes the cost and re-orders.
  void refresh();

 private:
  const TaskCostModel* model_;
  Cell start_;
  std::vector<Task> route_;
  TaskCost cost_ = 0;
};

}  // namespace mrp
