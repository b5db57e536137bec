#include "mrp/agent/route_legs.hpp"

#include <algorithm>

#include "mrp/single_agent_planner.hpp"

namespace mrp::agent {

SingleAgentResult planLegs(const ReservationTable& table, Cell anchor, int anchor_tick,
                           const std::vector<Cell>& legs, DistanceCache& to,
                           const Deadline& deadline, std::size_t* failed_leg) {
  SingleAgentResult out;
  out.start_tick = anchor_tick;
  Cell from = anchor;
  for (std::size_t k = 0; k < legs.size(); ++k) {
    const DistanceTable& h = to.get(legs[k]);
    const int tick = anchor_tick + static_cast<int>(std::max<std::size_t>(out.path.size(), 1)) - 1;
    SingleAgentResult seg = h.reachable(from) ? planSipp(table, h, {from, legs[k], tick}, deadline)
                                              : SingleAgentResult{};
    out.stats.expansions += seg.stats.expansions;
    if (!seg.solved()) {
      out.status = seg.status;
      if (failed_leg != nullptr) *failed_leg = k;
      return out;
    }
    if (!out.path.empty()) seg.path.erase(seg.path.begin());
    out.path.insert(out.path.end(), seg.path.begin(), seg.path.end());
    from = legs[k];
  }
  out.status = PlanStatus::Solved;
  out.arrival_tick = anchor_tick + static_cast<int>(out.path.size()) - 1;
  return out;
}

}  // namespace mrp::agent
