// robot_agent: one process per robot. This version loads the scenario, plans its own path alone
// and shows the reservation it would publish; the DDS exchange with its peers comes next.
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "ReservationPubSubTypes.h"
#include "mrp/input_error.hpp"
#include "mrp/scenario.hpp"
#include "mrp/single_agent_planner.hpp"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"mrp robot agent: plans and executes one robot's path, coordinating over DDS"};
  std::string scenario_file;
  mrp::RobotId robot_id = 0;
  int domain = 0;
  bool print_reservation = false;
  app.add_option("--scenario", scenario_file, "Scenario YAML file")->required();
  app.add_option("--robot", robot_id, "This robot's id in the scenario")->required();
  app.add_option("--domain", domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_flag("--print-reservation", print_reservation,
               "Plan alone (no peers) and print the reservation this robot would publish");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  const mrp::Scenario scenario = mrp::loadScenario(scenario_file);
  const int index = scenario.indexOf(robot_id);
  if (index < 0) {
    throw mrp::InputError(scenario_file + ": no robot with id " + std::to_string(robot_id));
  }
  if (!print_reservation) {
    std::cerr << "error: DDS execution is not built yet; use --print-reservation\n";
    return 1;
  }
  const mrp::Instance instance = scenario.instance();
  const mrp::Agent& self = instance.agents[static_cast<std::size_t>(index)];
  mrp::ReservationTable empty(instance.grid);
  mrp::DistanceTable h(instance.grid, self.goal);
  const mrp::SingleAgentResult plan = mrp::planSipp(empty, h, {self.start, self.goal, 0});

  mrp::msg::Reservation reservation;
  reservation.robot_id(robot_id);
  reservation.priority(robot_id);
  reservation.plan_version(1);
  reservation.first_tick(plan.start_tick);
  reservation.cells(std::vector<int32_t>(plan.path.begin(), plan.path.end()));
  mrp::msg::ReservationPubSubType type;
  const auto wire_bytes = type.getSerializedSizeProvider(&reservation)();
  std::cout << nlohmann::json{{"robot_id", reservation.robot_id()},
                              {"plan_version", reservation.plan_version()},
                              {"first_tick", reservation.first_tick()},
                              {"cells", reservation.cells()},
                              {"serialized_bytes", wire_bytes}}
                   .dump()
            << "\n";
  return plan.solved() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
