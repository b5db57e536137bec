// `mrp-bench teams`: a team scenario in one process (docs/teams.md, "Figures"): each team's
// arrival against its leader alone, formation error, members that lost sight of their team.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace mrp::bench {

struct TeamsArgs {
  std::string scenario;
  std::vector<std::string> kills;  // ID:TICK
  bool kill_leaders_halfway = false;
  double perception_loss = 0.0;
  std::uint64_t seed = 1;
  std::string svg;
  std::string paths;
};

CLI::App* addTeamsCommand(CLI::App& app, TeamsArgs& a);
/// One JSON line per team of the scenario on stdout; exit status 0, 1 if a robot collided or
/// a team did not arrive.
int runTeams(const TeamsArgs& a);

}  // namespace mrp::bench
