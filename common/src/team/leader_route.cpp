#include "mrp/team/leader_route.hpp"

#include "mrp/distance_table.hpp"
#include "mrp/reservation_table.hpp"
#include "mrp/single_agent_planner.hpp"

namespace mrp::team {

LeaderPlan planLeaderRoute(const Grid& grid, Cell start, const std::vector<Cell>& waypoints,
                           const std::vector<Path>& above) {
  ReservationTable table(grid);
  for (const Path& p : above)
    table.reservePath(p);
  LeaderPlan out;
  out.path = {start};
  for (const Cell w : waypoints) {
    const DistanceTable h(grid, w);
    if (!h.reachable(out.path.back())) return {};
    const SingleAgentQuery q{out.path.back(), w, static_cast<int>(out.path.size()) - 1};
    const SingleAgentResult leg = planSipp(table, h, q);
    if (!leg.solved()) return {};
    out.path.insert(out.path.end(), leg.path.begin() + 1, leg.path.end());
  }
  // The turns: where the direction of travel changes (waits left out), then the goal.
  std::vector<Cell> moves{out.path.front()};
  for (const Cell c : out.path)
    if (c != moves.back()) moves.push_back(c);
  for (std::size_t k = 1; k + 1 < moves.size(); ++k) {
    const long in = static_cast<long>(moves[k]) - static_cast<long>(moves[k - 1]);
    const long on = static_cast<long>(moves[k + 1]) - static_cast<long>(moves[k]);
    if (in != on) out.route.push_back(moves[k]);
  }
  out.route.push_back(out.path.back());
  return out;
}

}  // namespace mrp::team
