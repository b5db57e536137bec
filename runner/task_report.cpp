#include "task_report.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "mrp/auction.hpp"
#include "mrp/distance_table.hpp"
#include "mrp/hungarian.hpp"
#include "mrp/task_sequence.hpp"

namespace mrp::runner {

namespace fs = std::filesystem;

namespace {

struct Completion {
  int tick = 0;
  std::uint32_t task = 0;
};

/// Robot id -> its "done" lines in the order written.
std::map<RobotId, std::vector<Completion>> completionsByRobot(const fs::path& log_dir) {
  std::map<RobotId, std::vector<Completion>> out;
  if (!fs::is_directory(log_dir)) return out;
  for (const auto& entry : fs::directory_iterator(log_dir)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with("robot-") || !name.ends_with(".tasks.log")) continue;
    RobotId robot = 0;
    try {
      robot = static_cast<RobotId>(std::stoul(name.substr(6)));
    } catch (const std::exception&) {
      continue;  // not one of ours
    }
    std::ifstream in(entry.path());
    std::string word;
    Completion c;
    for (std::string line; std::getline(in, line);) {
      std::istringstream fields(line);
      if (fields >> word >> c.task >> c.tick && word == "done") out[robot].push_back(c);
    }
  }
  return out;
}

}  // namespace

std::map<std::uint32_t, int> taskCompletions(const fs::path& log_dir) {
  std::map<std::uint32_t, int> done;
  for (const auto& [robot, list] : completionsByRobot(log_dir)) {
    for (const Completion& c : list)
      ++done[c.task];
  }
  return done;
}

nlohmann::json marketFigures(const Scenario& scenario, const fs::path& log_dir) {
  // Robots in id order, as the market's initial allocation counts them (MarketNode); team
  // robots do no tasks.
  std::vector<RobotSpec> robots;
  for (const RobotSpec& r : scenario.robots)
    if (scenario.teamOf(r.id) == nullptr) robots.push_back(r);
  std::sort(robots.begin(), robots.end(),
            [](const RobotSpec& a, const RobotSpec& b) { return a.id < b.id; });
  std::vector<Cell> starts;
  for (const RobotSpec& r : robots)
    starts.push_back(scenario.grid.cellOf(r.start));
  const std::vector<Task> tasks = scenarioTasks(scenario);
  DistanceCache distances(scenario.grid);
  const TaskCostModel model(distances);

  std::map<std::uint32_t, Task> by_id;
  for (const Task& t : tasks)
    by_id[t.id] = t;
  TaskCost executed = 0;
  const auto done = completionsByRobot(log_dir);
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const auto it = done.find(robots[r].id);
    if (it == done.end()) continue;
    std::vector<Completion> list = it->second;
    std::stable_sort(list.begin(), list.end(),
                     [](const Completion& a, const Completion& b) { return a.tick < b.tick; });
    std::vector<Task> route;
    for (const Completion& c : list)
      if (by_id.count(c.task)) route.push_back(by_id.at(c.task));
    executed += model.routeCost(starts[r], route);
  }

  std::vector<std::size_t> initial_owner;
  for (std::size_t k = 0; k < tasks.size(); ++k)
    initial_owner.push_back(k % robots.size());
  const AuctionResult in_process =
      simulateAuction(distances, starts, tasks, initial_owner, /*epsilon=*/0.5);
  nlohmann::json out{{"executed_cost", executed},
                     {"initial_cost", in_process.initial_cost},
                     {"in_process_cost", in_process.total_cost},
                     {"in_process_rounds", in_process.rounds},
                     {"in_process_trades", in_process.trades}};
  if (tasks.size() == robots.size()) {
    std::vector<std::vector<std::int64_t>> cost(robots.size());
    for (std::size_t r = 0; r < robots.size(); ++r) {
      for (const Task& t : tasks)
        cost[r].push_back(model.routeCost(starts[r], std::span<const Task>(&t, 1)));
    }
    out["optimum"] = solveAssignment(cost).total_cost;
  }

  std::int64_t trades = 0;
  std::int64_t messages = 0;
  std::int64_t rounds = 0;
  std::int64_t quiet_ms = -1;
  for (const RobotSpec& r : robots) {
    std::ifstream in(log_dir / ("robot-" + std::to_string(r.id) + ".summary.json"));
    if (!in) continue;
    const auto summary = nlohmann::json::parse(in, nullptr, false);
    if (summary.is_discarded() || !summary.contains("market")) continue;
    const auto& m = summary["market"];
    trades += m.value("sold", 0);
    messages += m.value("sent_total", 0);
    rounds = std::max<std::int64_t>(rounds, m.value("passes", 0));
    quiet_ms = std::max<std::int64_t>(quiet_ms, m.value("first_quiet_ms", -1));
  }
  out["trades"] = trades;
  out["messages"] = messages;
  out["rounds_max"] = rounds;
  out["slowest_quiet_s"] = quiet_ms < 0 ? -1.0 : static_cast<double>(quiet_ms) / 1000.0;
  return out;
}

}  // namespace mrp::runner
