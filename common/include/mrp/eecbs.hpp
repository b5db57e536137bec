// EECBS: Explicit Estimation CBS (Li, Ruml and Koenig, "EECBS: A Bounded-Suboptimal Search for
// Multi-Agent Path Finding", AAAI 2021). Bounded-suboptimal: the sum of costs it returns is at
// most w times the optimum.
//
// The low level is focal search (paths within w of each agent's lower bound, fewest conflicts
// with the other paths). The high level is explicit estimation search over three lists:
// CLEANUP by f = lb + h (lb: the sum of the low-level lower bounds, h: the WDG heuristic on
// them, admissible), OPEN by f^ = g + h^ (g: the sum of costs, h^: an inadmissible estimate of
// the cost still to pay), and FOCAL, the nodes of OPEN with f^ <= w * min f^, by d, the number
// of conflicting pairs. It expands the best of FOCAL if its g <= w * min f, else the best of
// OPEN if its g <= w * min f, else the best of CLEANUP to raise the bound; only the last get
// the (costly) WDG heuristic. h^ = d * c, with c the cost a conflict adds, learned online from
// the one-step errors of each expansion's best child (the "global" variant). Conflicts are
// classified and split with the optimal solver's reasoning (target, corridor, rectangle), for
// agents whose paths are shortest ones where it needs MDDs.
#pragma once

#include "mrp/cbs.hpp"

namespace mrp {

/// solveCbs with CbsOptions::eecbs(w): the plan's sum of costs is <= w * optimal, and
/// stats.lower_bound is a proven lower bound on the optimum.
inline CbsResult solveEecbs(const Instance& instance, DistanceCache& distances, double w,
                            const Deadline& deadline = Deadline::never()) {
  return solveCbs(instance, distances, CbsOptions::eecbs(w), deadline);
}

}  // namespace mrp
