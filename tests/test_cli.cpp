// The executables as a user meets them: help, exit codes, one-line errors, JSON reports.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "mrp/corpus/hard_instances.hpp"
#include "mrp/run_settings.hpp"
#include "mrp/scenario_writer.hpp"

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("mrp_cli_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }

  static std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  Outcome run(const std::string& command) {
    const fs::path out = dir_ / "stdout";
    const fs::path err = dir_ / "stderr";
    const std::string full = command + " >" + out.string() + " 2>" + err.string() + " </dev/null";
    const int status = std::system(full.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }

  fs::path dir_;
};

std::size_t lines(const std::string& s) {
  std::size_t n = 0;
  for (const char c : s)
    n += c == '\n';
  return n;
}

TEST_F(Cli, PlanSolvesTheLectureExampleAndWritesReportAndPicture) {
  const fs::path report = dir_ / "report.json";
  const fs::path svg = dir_ / "plan.svg";
  const auto r = run(std::string(MRP_PLAN_EXE) +
                     " " MRP_SOURCE_DIR "/scenarios/lecture-example.yaml --report " +
                     report.string() + " --svg " + svg.string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(slurp(report));
  EXPECT_EQ(j["solved"], true);
  EXPECT_EQ(j["valid"], true);
  EXPECT_EQ(j["conflicts"], 0);
  EXPECT_EQ(j["sum_of_costs"], 15);
  EXPECT_EQ(j["robots"].size(), 2u);
  const std::string picture = slurp(svg);
  EXPECT_NE(picture.find("<svg"), std::string::npos);
  EXPECT_NE(picture.find("<animate"), std::string::npos);
}

TEST_F(Cli, BadScenarioGivesOneLineErrorAndExitCode2) {
  const fs::path bad = write("dup.yaml", R"(map:
  rows: ["...."]
robots:
  - {id: 1, start: [0, 0], goal: [3, 0]}
  - {id: 1, start: [1, 0], goal: [2, 0]}
)");
  for (const std::string exe : {MRP_PLAN_EXE " ", MRP_AGENT_EXE " --robot 1 --scenario ",
                                MRP_COORDINATOR_EXE " --scenario "}) {
    const auto r = run(exe + bad.string());
    EXPECT_EQ(r.exit_code, 2) << exe << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("dup.yaml:5"), std::string::npos) << r.err;
  }
}

TEST_F(Cli, AStrayDiscoveryServerVariableIsAOneLineErrorNotATimeout) {
  // ROS 2 shells set it, and mrp follows it (docs/networking.md). With no server there, nothing
  // is ever discovered: the runner says so at once instead of at the start timeout.
  const Outcome r = run("ROS_DISCOVERY_SERVER=127.0.0.1:11811 " MRP_RUN_EXE " " MRP_SOURCE_DIR
                        "/scenarios/lecture-example.yaml --quiet --domain 93");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("no Discovery Server answered at 127.0.0.1:11811 within 10 s"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("or unset ROS_DISCOVERY_SERVER"), std::string::npos) << r.err;
}

TEST_F(Cli, MissingScenarioFileIsAnError) {
  const auto r = run(std::string(MRP_PLAN_EXE) + " " + (dir_ / "nope.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("nope.yaml"), std::string::npos) << r.err;
}

TEST_F(Cli, UnsolvableScenarioExitsNonZeroWithTheReason) {
  // Robot 1 parks on the only cell robot 2 must cross.
  const fs::path f = write("stuck.yaml", R"(map:
  rows: ["..."]
robots:
  - {id: 1, start: [0, 0], goal: [1, 0]}
  - {id: 2, start: [2, 0], goal: [0, 0]}
)");
  const auto r = run(std::string(MRP_PLAN_EXE) + " " + f.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("robot 2"), std::string::npos) << r.out;
}

constexpr const char* kExecutables[] = {MRP_PLAN_EXE,        MRP_BENCH_EXE,  MRP_AGENT_EXE,
                                        MRP_COORDINATOR_EXE, MRP_CORPUS_EXE, MRP_SIM_EXE,
                                        MRP_RUN_EXE,         MRP_ROGUE_EXE};

TEST_F(Cli, ExecutablesAnswerHelp) {
  for (const char* exe : kExecutables) {
    const auto r = run(std::string(exe) + " --help");
    EXPECT_EQ(r.exit_code, 0) << exe;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << exe << r.out;
  }
}

TEST_F(Cli, EveryExecutableRejectsAnUnknownFlagInOneLineWithExitCode2) {
  for (const char* exe : kExecutables) {
    const auto r = run(std::string(exe) + " --no-such-flag");
    EXPECT_EQ(r.exit_code, 2) << exe << r.err;
    EXPECT_EQ(lines(r.err), 1u) << exe << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << exe << r.err;
  }
}

TEST_F(Cli, CorpusWritesScenariosThatLoadBackAndRunInTheSimulator) {
  const fs::path out = dir_ / "corpus";
  const auto r = run(std::string(MRP_CORPUS_EXE) + " --family head-on-swap,dead-ends --seeds 3-4 " +
                     "--out " + out.string() + " --cbs-nodes 500");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto index = nlohmann::json::parse(slurp(out / "index.json"));
  ASSERT_EQ(index["instances"].size(), 4u);
  for (const auto& i : index["instances"]) {
    const auto family = mrp::corpus::parseFamily(i["family"].get<std::string>());
    ASSERT_TRUE(family) << i;
    const mrp::Scenario generated = mrp::corpus::generateHard(*family, i["seed"]);
    const mrp::Scenario written = mrp::loadScenario(out / i["file"].get<std::string>());
    EXPECT_EQ(mrp::firstDifference(generated, written), "") << i;
    EXPECT_EQ(i["name"], generated.name);
    for (const char* key : {"solvable", "solvability", "cbs_sum_of_costs", "cbs_makespan",
                            "best_sum_of_costs", "lower_bound", "robots", "late_robots", "tasks"})
      EXPECT_TRUE(i.contains(key)) << key;
  }
  const fs::path file = out / index["instances"][0]["file"].get<std::string>();
  const auto sim = run(std::string(MRP_SIM_EXE) + " " + file.string() + " --quiet --report " +
                       (dir_ / "sim.json").string());
  EXPECT_TRUE(sim.exit_code == 0 || sim.exit_code == 1) << sim.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "sim.json"))["collisions"], 0);
}

TEST_F(Cli, CorpusRejectsBadInputInOneLineWithExitCode2) {
  const std::string exe = std::string(MRP_CORPUS_EXE) + " --out " + (dir_ / "c").string();
  for (const auto& [args, what] : std::vector<std::pair<std::string, std::string>>{
           {" --family corridors", "unknown family 'corridors'"},
           {" --seeds 5-2", "ends before it begins"},
           {" --seeds x", "'x' is not a seed"},
           {" --seeds 1-", "'' is not a seed"},
           {" --cbs-nodes 0", "--cbs-nodes"}}) {
    const auto r = run(exe + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  }
  const auto no_out = run(std::string(MRP_CORPUS_EXE) + " --seeds 1");
  EXPECT_EQ(no_out.exit_code, 2);
  EXPECT_NE(no_out.err.find("--out"), std::string::npos) << no_out.err;
}

TEST_F(Cli, SimulatorNamesWhyARunStoppedAndWhoDidNotArrive) {
  // Robot 2 launches onto robot 1's goal: it never enters, and the run ends at its tick limit,
  // which leaves room for the late launch (2 x (3 + 4) + 40 + 2).
  const fs::path onto_goal = write("onto-goal.yaml", R"(map:
  rows: ["....."]
robots:
  - {id: 1, start: [0, 0], goal: [4, 0]}
  - {id: 2, start: [4, 0], goal: [0, 0], launch_tick: 3}
)");
  auto r = run(std::string(MRP_SIM_EXE) + " " + onto_goal.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  // (Robot 1 steps off robot 2's start in a joint repair, so it does not arrive either.)
  EXPECT_NE(r.out.find("failure  tick limit 56 reached; "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("robot 2 did not arrive: never entered the map at (4,0), goal (0,0)"),
            std::string::npos)
      << r.out;
  // Robot 2 enters but robot 1 parks in its corridor: nothing moves after a few ticks, and the
  // idle limit ends the run long before the scenario's tick limit.
  const fs::path corridor = write("corridor.yaml", R"(map:
  rows: [".........."]
robots:
  - {id: 1, start: [0, 0], goal: [5, 0]}
  - {id: 2, start: [9, 0], goal: [0, 0], launch_tick: 3}
max_ticks: 1000
)");
  r = run(std::string(MRP_SIM_EXE) + " " + corridor.string() + " --quiet --report " +
          (dir_ / "r.json").string());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("failure  no robot moved and no task was done for 81 ticks"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("robot 2 did not arrive: at (6,0), goal (0,0), waited"), std::string::npos)
      << r.out;
  EXPECT_LT(nlohmann::json::parse(slurp(dir_ / "r.json"))["final_tick"], 200);
}

TEST_F(Cli, AgentRejectsUnknownRobot) {
  const auto r = run(std::string(MRP_AGENT_EXE) + " --scenario " MRP_SOURCE_DIR
                                                  "/scenarios/lecture-example.yaml --robot 9");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no robot with id 9"), std::string::npos) << r.err;
}

TEST_F(Cli, BenchPrintsOneJsonLinePerTeamSize) {
  write("m.map", "type octile\nheight 4\nwidth 6\nmap\n..@@..\n......\n..@@..\n..@@..\n");
  write("m.scen",
        "version 1\n0\tm.map\t6\t4\t0\t2\t5\t0\t7\n0\tm.map\t6\t4\t0\t0\t5\t2\t7\n"
        "0\tm.map\t6\t4\t1\t3\t4\t3\t5\n");
  const auto r = run(std::string(MRP_BENCH_EXE) + " mapf --map " + (dir_ / "m.map").string() +
                     " --scen " + (dir_ / "m.scen").string() + " --agents 1,2,3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  int k = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["K"], ++k);
    for (const char* key : {"map", "scen", "solver", "solved", "runtime_s", "sum_of_costs",
                            "makespan", "expansions"}) {
      EXPECT_TRUE(j.contains(key)) << key;
    }
    EXPECT_EQ(j["solved"], true);
  }
  EXPECT_EQ(k, 3);
}

TEST_F(Cli, BenchRejectsKLargerThanScen) {
  write("m.map", "type octile\nheight 1\nwidth 3\nmap\n...\n");
  write("m.scen", "version 1\n0\tm.map\t3\t1\t0\t0\t2\t0\t2\n");
  const auto r = run(std::string(MRP_BENCH_EXE) + " mapf --map " + (dir_ / "m.map").string() +
                     " --scen " + (dir_ / "m.scen").string() + " --agents 5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
}

TEST_F(Cli, BenchExploresAScenariosTeamAndRejectsOtherScenariosInOneLine) {
  write("e.yaml",
        "name: e\nmap:\n  rows: [\"....\", \".@..\", \"....\"]\nexplore: {sensor_range: 1}\n"
        "robots:\n  - {id: 1, start: [0, 0]}\n  - {id: 2, start: [1, 0]}\n");
  auto r = run(std::string(MRP_BENCH_EXE) + " explore --robots 2 --scenario " +
               (dir_ / "e.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int runs = 0;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line); ++runs) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["robots"], 2);
    EXPECT_EQ(j["range"], 1);
    EXPECT_EQ(j["complete"], true);
  }
  EXPECT_EQ(runs, 2);  // uncoordinated and DGM
  write("g.yaml",
        "name: g\nmap:\n  rows: [\"..\"]\nrobots:\n  - {id: 1, start: [0, 0], goal: [1, 0]}\n");
  for (const std::string args :
       {" explore", " explore --robots 3 --scenario e.yaml", " explore --scenario g.yaml"}) {
    r = run("cd " + dir_.string() + " && " + MRP_BENCH_EXE + args);
    EXPECT_EQ(r.exit_code, 2) << args << r.err;
    EXPECT_EQ(lines(r.err), 1u) << args << r.err;
  }
}

TEST_F(Cli, BenchRunsATeamScenarioAndTeamOptionsAreCheckedInOneLine) {
  write("t.yaml",
        "name: t\nmap:\n  rows: [\"........\", \"........\", \"........\"]\n"
        "robots:\n  - {id: 1, start: [1, 1], goal: [6, 1]}\n  - {id: 2, start: [0, 0]}\n"
        "teams:\n  - {leader: 1, members: [2], sensor_range: 2}\n");
  auto r = run("cd " + dir_.string() + " && " + MRP_BENCH_EXE + " teams --scenario t.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["collisions"], 0);
  EXPECT_EQ(j["arrived"], 2);
  EXPECT_GT(j["arrival_tick"].get<int>(), 0);
  for (const std::string& args :
       {std::string(MRP_BENCH_EXE) + " teams --scenario t.yaml --kill 7:3",
        std::string(MRP_BENCH_EXE) + " teams --scenario t.yaml --kill 1",
        std::string(MRP_RUN_EXE) + " t.yaml --partition 1/2:0:5",
        std::string(MRP_RUN_EXE) + " t.yaml --coordinator",
        std::string(MRP_RUN_EXE) + " " MRP_SOURCE_DIR "/scenarios/lecture-example.yaml --comm-off",
        std::string(MRP_RUN_EXE) + " " MRP_SOURCE_DIR
                                   "/scenarios/lecture-example.yaml --perception-loss 0.2",
        std::string(MRP_SIM_EXE) + " t.yaml"}) {
    r = run("cd " + dir_.string() + " && " + args);
    EXPECT_EQ(r.exit_code, 2) << args << r.err;
    EXPECT_EQ(lines(r.err), 1u) << args << r.err;
  }
}

TEST_F(Cli, AgentAndCoordinatorRejectABadRunFileInOneLine) {
  const fs::path bad = write("run.json", "{\"step_ms\": 200}");
  for (const std::string exe : {MRP_AGENT_EXE " --robot 1 --run ", MRP_COORDINATOR_EXE " --run "}) {
    const auto r = run(exe + bad.string());
    EXPECT_EQ(r.exit_code, 2) << exe << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("run.json: has no 'scenario'"), std::string::npos) << r.err;
  }
}

TEST_F(Cli, AgentRejectsARobotOutsideTheRunsFleet) {
  mrp::RunOverrides first_robot;
  first_robot.fleet = 1;
  first_robot.log_dir = dir_;
  const auto settings = mrp::resolveRunSettings(
      mrp::loadScenario(MRP_SOURCE_DIR "/scenarios/lecture-example.yaml"), first_robot);
  mrp::saveRunSettings(settings, dir_ / "run.json");
  const auto r =
      run(std::string(MRP_AGENT_EXE) + " --robot 2 --run " + (dir_ / "run.json").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("no robot with id 2"), std::string::npos) << r.err;
}

TEST_F(Cli, ABadFleetNameIsAOneLineErrorForEveryProcess) {
  const std::string scenario = MRP_SOURCE_DIR "/scenarios/lecture-example.yaml";
  for (const std::string& command :
       {std::string(MRP_RUN_EXE) + " " + scenario + " --quiet --fleet-name 'a/b'",
        std::string(MRP_AGENT_EXE) + " --robot 1 --scenario " + scenario + " --fleet-name 'a/b'"}) {
    const auto r = run(command);
    EXPECT_EQ(r.exit_code, 2) << command << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("--fleet-name: fleet name 'a/b' must be 1 to 63"), std::string::npos)
        << r.err;
  }
}

TEST_F(Cli, TheRunsSettingsComeFromOneSource) {
  const std::string scenario = MRP_SOURCE_DIR "/scenarios/lecture-example.yaml";
  const fs::path settings = write("run.json", "{}");
  for (const std::string& args : std::vector<std::string>{
           " --robot 1", " --robot 1 --run " + settings.string() + " --scenario " + scenario,
           " --robot 1 --run " + settings.string() + " --domain 3"}) {
    const auto r = run(MRP_AGENT_EXE + args);
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_NE(r.err.find("--run"), std::string::npos) << args << r.err;
  }
}

TEST_F(Cli, LogLevelIsOneOfTheNamedLevels) {
  const std::string plan =
      std::string(MRP_PLAN_EXE) + " " MRP_SOURCE_DIR "/scenarios/lecture-example.yaml";
  const auto bad = run(plan + " --log-level loud");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--log-level"), std::string::npos) << bad.err;
  const auto quiet = run(plan + " --log-level off");
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_NE(quiet.out.find("sum of costs 15"), std::string::npos) << quiet.out;
}

}  // namespace
