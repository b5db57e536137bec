// The task market over DDS (docs/market.md): mrp-run launches one robot_agent per robot on
// scenarios/tasks-demo.yaml; the robots trade the tasks and do them. Each test has its own DDS
// domain id (80-89) and checks the logs itself: no collision, every task done exactly once.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "mrp/distance_table.hpp"
#include "mrp/fleet_view.hpp"
#include "mrp/scenario.hpp"
#include "mrp/trajectory_log.hpp"
#include "mrp/validator.hpp"

namespace {

namespace fs = std::filesystem;

class MarketOverDds : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("mrp_market_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    useScenario("tasks-demo.yaml");
  }
  void useScenario(const std::string& name) {
    scenario_path_ = MRP_SOURCE_DIR "/scenarios/" + name;
    scenario_ = mrp::loadScenario(scenario_path_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);  // keep a failed run's logs
  }

  int run(int domain, const std::string& extra) {
    const std::string cmd = std::string(MRP_RUN_EXE) + " " + scenario_path_ + " --quiet --domain " +
                            std::to_string(domain) + " --report " +
                            (dir_ / "report.json").string() + " --log-dir " + logs().string() +
                            " " + extra + " > " + (dir_ / "out.txt").string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    std::ifstream in(dir_ / "report.json");
    if (in) report_ = nlohmann::json::parse(in);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  fs::path logs() const { return dir_ / "logs"; }

  /// Who did each task, from the task logs ("done TASK TICK").
  std::map<std::uint32_t, std::vector<std::uint32_t>> doers() const {
    std::map<std::uint32_t, std::vector<std::uint32_t>> out;
    for (const auto& r : scenario_.robots) {
      std::ifstream in(logs() / ("robot-" + std::to_string(r.id) + ".tasks.log"));
      std::string word;
      std::uint32_t task = 0;
      int tick = 0;
      for (std::string line; std::getline(in, line);) {
        std::istringstream f(line);
        if (f >> word >> task >> tick && word == "done") out[task].push_back(r.id);
      }
    }
    return out;
  }

  /// Every task done exactly once; with `excused`, a task not done may instead be one of them.
  void expectEveryTaskDoneOnce(const std::set<std::uint32_t>& excused = {}) const {
    const auto done = doers();
    for (const auto& t : scenario_.tasks) {
      const auto it = done.find(t.id);
      const std::size_t times = it == done.end() ? 0u : it->second.size();
      if (times == 0 && excused.count(t.id)) continue;
      EXPECT_EQ(times, 1u) << "task " << t.id;
    }
  }

  std::size_t collisionsInLogs() const {
    std::vector<mrp::TrajectoryLog> logs_read;
    int horizon = 0;
    for (const auto& r : scenario_.robots) {
      logs_read.push_back(
          mrp::readTrajectoryLog(logs() / ("robot-" + std::to_string(r.id) + ".log")));
      if (!logs_read.back().entries.empty())
        horizon = std::max(horizon, logs_read.back().entries.back().tick);
    }
    std::vector<mrp::Path> paths;
    for (const auto& log : logs_read)
      paths.push_back(mrp::executedPath(log, horizon));
    return mrp::findConflicts(paths, scenario_.grid.size()).size();
  }

  fs::path dir_;
  std::string scenario_path_;
  mrp::Scenario scenario_;
  nlohmann::json report_;
};

TEST_F(MarketOverDds, WithoutFaultsEveryTaskIsDoneExactlyOnce) {
  EXPECT_EQ(run(80, ""), 0);
  EXPECT_EQ(collisionsInLogs(), 0u);
  expectEveryTaskDoneOnce();
  EXPECT_EQ(report_.value("tasks_done", -1), static_cast<int>(scenario_.tasks.size()));
  EXPECT_EQ(report_.value("tasks_lost", -1), 0);
  EXPECT_EQ(report_.value("tasks_doubled", -1), 0);
  // The market traded: some task was done by a robot other than its initial owner.
  const auto done = doers();
  int moved = 0;
  for (std::size_t k = 0; k < scenario_.tasks.size(); ++k) {
    const auto it = done.find(scenario_.tasks[k].id);
    if (it != done.end() && it->second.front() != scenario_.robots[k % scenario_.robots.size()].id)
      ++moved;
  }
  EXPECT_GT(moved, 0);
}

TEST_F(MarketOverDds, KilledOwnersTasksAreReauctionedAndDoneOnceBySurvivors) {
  // Robot 4 ends up with many tasks in this scenario; robot 1, the lowest live id, reclaims.
  EXPECT_EQ(run(81, "--kill 4:12"), 0);
  EXPECT_EQ(collisionsInLogs(), 0u);
  // A task may be left undone only if the runner says the dead robot made it impossible, and
  // then, by our own check, a cell of it is one the dead robot may hold in the survivors' view
  // (mrp::PeerView::deadCells: kUnconfirmedSteps + 1 steps past its last reported cell, which
  // may be one behind its last logged cell if it died between logging and reporting).
  const mrp::TrajectoryLog dead = mrp::readTrajectoryLog(logs() / "robot-4.log");
  ASSERT_FALSE(dead.entries.empty());
  constexpr int kNear = mrp::kUnconfirmedSteps + 2;
  const mrp::DistanceTable from_dead(scenario_.grid, dead.entries.back().cell);
  std::set<std::uint32_t> excused;
  for (const auto& id : report_.value("tasks_impossible", nlohmann::json::array())) {
    const auto t =
        std::find_if(scenario_.tasks.begin(), scenario_.tasks.end(),
                     [&](const auto& spec) { return spec.id == id.get<std::uint32_t>(); });
    ASSERT_NE(t, scenario_.tasks.end());
    const bool near = from_dead.at(scenario_.grid.cellOf(t->goal)) <= kNear ||
                      (t->pickup && from_dead.at(scenario_.grid.cellOf(*t->pickup)) <= kNear);
    EXPECT_TRUE(near) << "task " << t->id << " called impossible, far from the dead robot";
    excused.insert(t->id);
  }
  expectEveryTaskDoneOnce(excused);
  EXPECT_EQ(report_.value("tasks_lost", -1), 0);
  EXPECT_EQ(report_.value("tasks_doubled", -1), 0);
  std::int64_t reclaimed = 0;
  for (const auto& r : scenario_.robots) {
    std::ifstream in(logs() / ("robot-" + std::to_string(r.id) + ".summary.json"));
    if (!in) continue;  // the killed robot wrote none
    reclaimed += nlohmann::json::parse(in)["market"].value("reclaimed", 0);
  }
  // What robot 4 owned when it died: its last "# route" line, less what it had done. Which tasks
  // it ends up with depends on the trades; a run in which it owned none proves less.
  std::ifstream in(logs() / "robot-4.tasks.log");
  std::vector<std::uint32_t> owned;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# route ", 0) != 0) continue;
    std::istringstream f(line.substr(8));
    int tick = 0;
    f >> tick;
    owned.clear();
    for (std::uint32_t id; f >> id;)
      owned.push_back(id);
  }
  const auto done = doers();
  int orphans = 0;
  for (const std::uint32_t id : owned) {
    const auto it = done.find(id);
    if (it != done.end() && it->second.front() == 4u) continue;
    ++orphans;
    if (excused.count(id)) continue;
    ASSERT_NE(it, done.end()) << "task " << id;
    EXPECT_NE(it->second.front(), 4u);
  }
  std::cout << "robot 4 died owning " << orphans << " undone tasks; survivors reclaimed "
            << reclaimed << "\n";
  if (orphans > 0) {
    EXPECT_GT(reclaimed, 0);
  }
}

TEST_F(MarketOverDds, WithTwentyPercentLossEveryTaskIsDoneExactlyOnce) {
  EXPECT_EQ(run(82, "--loss 0.2"), 0);
  EXPECT_EQ(collisionsInLogs(), 0u);
  expectEveryTaskDoneOnce();
  EXPECT_EQ(report_.value("tasks_lost", -1), 0);
  EXPECT_EQ(report_.value("tasks_doubled", -1), 0);
}

TEST_F(MarketOverDds, RobotWhoseParkingGoalTheDeadCutOffParksOutOfTheWay) {
  // scenarios/market-cut-off-goal.yaml: robot 1 dies at tick 0 in a dead-end corridor and cuts
  // robot 2 off from its goal. Robot 2 has to stop short of it without standing for ever on
  // robot 3's goal, the last cell before the dead ones.
  useScenario("market-cut-off-goal.yaml");
  EXPECT_EQ(run(83, "--kill 1:0"), 0);
  EXPECT_EQ(collisionsInLogs(), 0u);
  expectEveryTaskDoneOnce();
  ASSERT_TRUE(report_.contains("robots"));
  std::map<std::uint32_t, std::string> status;
  for (const auto& r : report_["robots"])
    status[r["id"].get<std::uint32_t>()] = r["status"].get<std::string>();
  EXPECT_EQ(status[1], "killed");
  EXPECT_EQ(status[2], "goal_unreachable");
  // Which cells die with robot 1 depends on its plan at tick 0. If it held task 0 then (the
  // market had not traded it to robot 2 yet under load), it was heading west and robot 3's goal
  // (6, 1) died with it; otherwise robot 3 must arrive there, past robot 2 parked short of its
  // own goal.
  std::ifstream summary(logs() / "robot-3.summary.json");
  const auto dead = nlohmann::json::parse(summary)["dead_cells"];
  const mrp::Cell robot_3_goal = scenario_.grid.cellOf(mrp::Point{6, 1});
  const bool goal_dead = std::find(dead.begin(), dead.end(), robot_3_goal) != dead.end();
  EXPECT_EQ(status[3], goal_dead ? "goal_unreachable" : "arrived") << dead.dump();
}

TEST_F(MarketOverDds, RobotsWithoutGoalsDoEveryTaskAndParkAtTheirStart) {
  useScenario("tasks-no-goals.yaml");
  EXPECT_EQ(run(84, ""), 0);
  EXPECT_EQ(collisionsInLogs(), 0u);
  expectEveryTaskDoneOnce();
  EXPECT_EQ(report_.value("tasks_done", -1), static_cast<int>(scenario_.tasks.size()));
  for (const auto& r : scenario_.robots) {
    const mrp::TrajectoryLog log =
        mrp::readTrajectoryLog(logs() / ("robot-" + std::to_string(r.id) + ".log"));
    ASSERT_FALSE(log.entries.empty()) << "robot " << r.id;
    EXPECT_EQ(log.entries.back().cell, scenario_.grid.cellOf(r.start)) << "robot " << r.id;
  }
}

}  // namespace
