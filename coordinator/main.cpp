// coordinator: the optional central planner (docs/design.md section 6). Collects plan requests over
// DDS, solves them jointly under a deadline (mrp/central_planner.hpp: CBS or EECBS while the
// fleet is small enough, else LaCAM), publishes each robot's
// plan, and stays (so late readers still get the plans) until the runner's STOP or a signal.
// Robots that hear nothing in time plan by themselves, so the coordinator may fail at any point.
#include <CLI/CLI.hpp>
#include <condition_variable>
#include <csignal>
#include <map>
#include <mutex>
#include <thread>

#include "Control.h"
#include "Coordination.h"
#include "mrp/central_planner.hpp"
#include "mrp/dds/participant.hpp"
#include "mrp/dds/validation.hpp"
#include "mrp/guarded_main.hpp"
#include "mrp/input_error.hpp"
#include "mrp/log_level_option.hpp"
#include "mrp/parse_command_line.hpp"
#include "mrp/run_source_option.hpp"
#include "mrp/scenario.hpp"
#include "mrp/tick_clock.hpp"

namespace {

std::atomic<bool> g_stop{false};
void onSignal(int) {
  g_stop = true;
}

struct Options {
  mrp::RunSource source;
  int collect_ms = -1;
  int deadline_ms = -1;
  double w = 1.0;
  std::string solver = "auto";
};

/// What the DDS callbacks learn, under one lock.
struct Inbox {
  std::mutex mutex;
  std::condition_variable changed;
  std::map<mrp::RobotId, mrp::msg::PlanRequest> requests;
  std::chrono::steady_clock::time_point first_request{};
  bool stop = false;
  int rejected = 0;
};

/// What it is doing, at level info: the runner reads it (it kills a coordinator "solving").
void say(const std::string& line) {
  spdlog::info(line);
}

int run(const Options& opt) {
  const mrp::Run run = opt.source.load();
  const mrp::Scenario& scenario = run.scenario;
  const int collect_ms = opt.collect_ms >= 0 ? opt.collect_ms : scenario.coordinator.collect_ms;
  const int deadline_ms = opt.deadline_ms >= 0 ? opt.deadline_ms : scenario.coordinator.deadline_ms;
  const mrp::Instance fleet_instance = scenario.instance();
  const std::size_t n = fleet_instance.agents.size();
  std::vector<mrp::RobotId> ids;
  for (const auto& a : fleet_instance.agents)
    ids.push_back(a.id);
  const mrp::agent::FleetIds fleet(std::move(ids));
  const mrp::dds::SampleLimits limits{&fleet_instance.grid, &fleet, 1, 0};

  mrp::dds::ParticipantConfig pc;
  pc.domain = run.settings.domain;
  pc.name = "mrp_coordinator";
  pc.step_ms = scenario.step_ms;
  pc.max_robots = static_cast<int>(n) + 8;
  pc.network = run.settings.network;
  if (n + 1 <= 110) pc.participant_id = static_cast<int>(n) + 1;  // after the robots' ids
  mrp::dds::Participant participant(pc);
  const auto plans_writer = participant.createWriter<mrp::msg::CoordinatedPlan>();
  Inbox inbox;
  mrp::dds::Subscription<mrp::msg::PlanRequest> requests(
      participant, [&](const auto& r, const auto&) {
        std::lock_guard lock(inbox.mutex);
        if (mrp::dds::checkPlanRequest(r, limits)) {
          ++inbox.rejected;
          return;
        }
        if (inbox.requests.empty()) inbox.first_request = std::chrono::steady_clock::now();
        inbox.requests[r.robot_id()] = r;
        inbox.changed.notify_all();
      });
  mrp::dds::Subscription<mrp::msg::Control> control(participant, [&](const auto& c, const auto&) {
    if (c.command() != mrp::msg::STOP) return;
    std::lock_guard lock(inbox.mutex);
    inbox.stop = true;
    inbox.changed.notify_all();
  });
  const auto stopped = [&] { return inbox.stop || g_stop.load(); };
  const auto poll = std::chrono::milliseconds(100);  // signals cannot notify a condition

  // Collect: every robot of the fleet, or whoever asked within collect_ms of the first request.
  std::map<mrp::RobotId, mrp::msg::PlanRequest> collected;
  {
    std::unique_lock lock(inbox.mutex);
    while (!stopped()) {
      if (inbox.requests.size() == n) break;
      if (!inbox.requests.empty() && std::chrono::steady_clock::now() - inbox.first_request >=
                                         std::chrono::milliseconds(collect_ms)) {
        break;
      }
      inbox.changed.wait_for(lock, poll);
    }
    collected = inbox.requests;
  }
  if (stopped()) return 0;
  say("collected " + std::to_string(collected.size()) + " of " + std::to_string(n) +
      " plan requests");

  mrp::Instance instance{fleet_instance.grid, {}};
  for (const auto& [id, r] : collected)
    instance.agents.push_back({id, r.start(), r.goal()});
  say("solving " + std::to_string(instance.agents.size()) + " robots");
  // Fault injection for tests: a solver that is slow, so the runner can kill it mid-solve.
  for (int waited = 0; waited < run.settings.coordinator.stall_ms && !g_stop; waited += 50)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  mrp::DistanceCache distances(instance.grid);
  mrp::CentralOptions options;
  options.solver = mrp::parseCentralSolver(opt.solver);
  options.w = opt.w;
  const mrp::CentralPlan result = mrp::planCentrally(
      instance, distances, options, mrp::Deadline::inSeconds(deadline_ms / 1000.0));
  if (!result.plan.solved()) {
    say(std::string("no solution (") + mrp::toString(result.plan.status) + ") within " +
        std::to_string(deadline_ms) + " ms: robots plan by themselves");
  } else {
    const auto solution_id = static_cast<std::uint32_t>(mrp::unixMs(mrp::wallClock()) & 0x7fffffff);
    for (std::size_t i = 0; i < instance.agents.size(); ++i) {
      mrp::msg::CoordinatedPlan plan;
      plan.robot_id(instance.agents[i].id);
      plan.solution_id(solution_id);
      plan.robots_in_solution(static_cast<std::uint32_t>(instance.agents.size()));
      plan.sum_of_costs(result.plan.sum_of_costs);
      const mrp::Path& path = result.plan.paths[i];
      plan.cells(std::vector<std::int32_t>(path.begin(), path.end()));
      plans_writer.write(plan);
    }
    say("published " + std::to_string(instance.agents.size()) + " plans, sum of costs " +
        std::to_string(result.plan.sum_of_costs) + ", makespan " +
        std::to_string(result.plan.makespan) + ", solved in " +
        std::to_string(result.plan.stats.runtime_s) + " s by " + result.solver);
  }
  std::unique_lock lock(inbox.mutex);
  while (!stopped())
    inbox.changed.wait_for(lock, poll);
  if (inbox.rejected > 0) say("rejected " + std::to_string(inbox.rejected) + " plan requests");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "mrp coordinator: collects plan requests over DDS and publishes joint plans (CBS-optimal "
      "when it finishes in time)"};
  Options opt;
  mrp::addLogLevelOption(app, "coordinator");
  auto* run_option = mrp::addRunSourceOptions(app, opt.source);
  app.add_option("--fleet", opt.source.by_hand.fleet,
                 "Only the first N robots of the scenario take part (with --scenario)")
      ->check(CLI::PositiveNumber)
      ->excludes(run_option);
  app.add_option("--collect-ms", opt.collect_ms,
                 "Solve this long after the first request even if robots are missing "
                 "(default: the scenario's coordinator.collect_ms)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--deadline-ms", opt.deadline_ms,
                 "Solver deadline (default: the scenario's coordinator.deadline_ms)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--w", opt.w, "Suboptimality bound: > 1 solves with EECBS instead of CBS")
      ->check(CLI::Range(1.0, 100.0));
  app.add_option("--solver", opt.solver,
                 "auto: CBS (EECBS with --w) for half the deadline, then LaCAM; cbs: only CBS "
                 "(EECBS); lacam: only LaCAM")
      ->check(CLI::IsMember({"auto", "cbs", "lacam"}))
      ->capture_default_str();
  if (const auto code = mrp::parseCommandLine(app, argc, argv)) return *code;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  return mrp::guardedMain([&] { return run(opt); });
}
