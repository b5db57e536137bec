// coordinator: the optional central planner (Conflict-Based Search over DDS plan requests).
// This version answers --help and checks a scenario; the CBS solver and DDS shell come later.
#include <CLI/CLI.hpp>
#include <iostream>

#include "RobotStatePubSubTypes.h"
#include "mrp/input_error.hpp"
#include "mrp/scenario.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mrp coordinator: collects plan requests over DDS and publishes optimal plans"};
  std::string scenario_file;
  int domain = 0;
  app.add_option("--scenario", scenario_file, "Scenario YAML file")->required();
  app.add_option("--domain", domain, "DDS domain id")->check(CLI::Range(0, 232));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    const mrp::Scenario scenario = mrp::loadScenario(scenario_file);
    // The state type is registered by the DDS shell; constructing it here proves the link.
    mrp::msg::RobotStatePubSubType state_type;
    std::cout << "scenario " << scenario.name << ": " << scenario.robots.size()
              << " robots; topic type " << state_type.getName() << "\n";
    std::cerr << "error: the coordinator's CBS solver is not built yet\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
