// mrp-rogue: a misbehaving participant for tests. It joins a run's domain and publishes garbage
// reservations and states (unknown ids, cells outside the map or blocked, ticks far away,
// oversized plans, forged ids of live robots with implausible content) and dead reports (a
// stranger reporting, a robot reporting itself dead, cells off the map, oversized cell lists,
// a forged reporter placing a live robot), and mrp/fleet samples whose key belies their content
// (another robot's state, a state keyed as a repair) for a while.
#include <CLI/CLI.hpp>
#include <chrono>
#include <thread>

#include "DeadReport.h"
#include "Reservation.h"
#include "RobotState.h"
#include "mrp/dds/participant.hpp"
#include "mrp/guarded_main.hpp"
#include "mrp/log_level_option.hpp"
#include "mrp/parse_command_line.hpp"
#include "mrp/run_source_option.hpp"
#include "mrp/scenario.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Publish garbage on an mrp domain (for robustness tests)"};
  mrp::addLogLevelOption(app, "mrp-rogue");
  mrp::RunSource source;
  auto* run_option = mrp::addRunSourceOptions(app, source);
  double seconds = 10.0;
  app.add_option("--seconds", seconds, "How long to keep publishing")->capture_default_str();
  // Liveliness leases scale with the fleet size, and a writer offering a longer lease than the
  // readers request does not match: use the run's fleet size.
  app.add_option("--fleet", source.by_hand.fleet,
                 "Only the first N robots of the scenario take part (with --scenario)")
      ->excludes(run_option);
  if (const auto code = mrp::parseCommandLine(app, argc, argv)) return *code;
  return mrp::guardedMain([&] {
    const mrp::Run run = source.load();
    const mrp::Scenario& scenario = run.scenario;
    mrp::dds::ParticipantConfig pc;
    pc.domain = run.settings.domain;
    pc.name = "mrp_rogue";
    pc.step_ms = scenario.step_ms;
    pc.max_robots = static_cast<int>(scenario.robots.size()) + 8;
    pc.network = run.settings.network;
    // Fast DDS picks a free participant id, within the range the robots probe.
    mrp::dds::Participant participant(pc);
    const auto reservations = participant.createWriter<mrp::msg::Reservation>();
    const auto states = participant.createWriter<mrp::msg::RobotState>();
    const auto dead_reports = participant.createWriter<mrp::msg::DeadReport>();
    const auto fleet = participant.createWriter<mrp::msg::FleetMessage>();  // raw samples
    mrp::Cell blocked = mrp::kNoCell;
    for (mrp::Cell c = 0; c < scenario.grid.size() && blocked == mrp::kNoCell; ++c) {
      if (!scenario.grid.passable(c)) blocked = c;
    }
    const mrp::RobotId live = scenario.robots.front().id;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int round = 0;
    while (std::chrono::steady_clock::now() < until) {
      const auto reservation = [&](mrp::RobotId id, std::vector<std::int32_t> cells, int first_tick,
                                   std::vector<mrp::msg::BasisEntry> basis = {}) {
        mrp::msg::Reservation r;
        r.robot_id(id);
        r.priority(0);  // claims the highest priority
        r.plan_version(1000 + static_cast<std::uint32_t>(round));
        r.first_tick(first_tick);
        r.cells(std::move(cells));
        r.basis(std::move(basis));
        reservations.write(r);
      };
      mrp::msg::BasisEntry stranger;
      stranger.robot_id(9999);
      stranger.plan_version(1);
      reservation(9999, {0, 1, 2}, 0);                               // unknown robot
      reservation(live, {-5, 1000000}, 0);                           // outside the map
      if (blocked != mrp::kNoCell) reservation(live, {blocked}, 0);  // on an obstacle
      reservation(live, {0}, 100000000);                             // far in the future
      reservation(live, {scenario.grid.cellOf(scenario.robots.front().start)}, 0,
                  std::vector<mrp::msg::BasisEntry>(5000, stranger));  // a basis of strangers
      reservation(live, std::vector<std::int32_t>(200000, 0), 0);      // oversized
      mrp::msg::RobotState s;
      s.robot_id(live);  // forged id of a live robot
      s.tick(100000000);
      s.cell(-7);
      states.write(s);
      s.robot_id(4242);
      s.tick(0);
      s.cell(0);
      states.write(s);
      mrp::msg::FleetMessage belied = mrp::dds::onFleet(s);
      belied.robot_id(live);  // a live robot's key on a stranger's state
      fleet.write(belied);
      belied = mrp::dds::onFleet(s);
      belied.kind(mrp::msg::FleetKind::FLEET_REPAIR);  // a state keyed as a repair
      fleet.write(belied);
      const auto dead_report = [&](mrp::RobotId reporter, mrp::RobotId dead,
                                   std::vector<std::int32_t> cells) {
        mrp::msg::DeadRobot d;
        d.robot_id(dead);
        d.last_tick(0);
        d.cells(std::move(cells));
        mrp::msg::DeadReport r;
        r.reporter(reporter);
        r.dead().push_back(std::move(d));
        dead_reports.write(r);
      };
      const mrp::RobotId other = scenario.robots.back().id;
      const std::int32_t start = scenario.grid.cellOf(scenario.robots.back().start);
      dead_report(9999, other, {start});                                 // unknown reporter
      dead_report(live, live, {start});                                  // itself dead
      dead_report(live, other, {-3});                                    // off the map
      dead_report(live, other, std::vector<std::int32_t>(5000, start));  // oversized
      // Forged but plausible: only adds cells to avoid if that robot is ever taken for dead.
      dead_report(live, other, {start});
      ++round;
      if (round % 20 == 0) {
        eprosima::fastdds::dds::PublicationMatchedStatus matched;
        reservations.entity()->get_publication_matched_status(matched);
        spdlog::info("round {}, matched readers {}", round, matched.current_count);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return 0;
  });
}
