// EECBS against the optimal CBS as the oracle on instances too large for joint A* (the tiny
// ones are in test_cbs.cpp): every plan valid, within w of the optimum, and its lower bound
// below it; and the parts of EECBS (its three lists, its reasoning) must be exercised.
#include <gtest/gtest.h>

#include <random>

#include "mrp/cbs.hpp"
#include "mrp/eecbs.hpp"
#include "mrp/movingai.hpp"
#include "mrp/validator.hpp"
#include "plan_check.hpp"
#include "random_instances.hpp"

namespace mrp {
namespace {

std::string check(const Instance& instance, const MultiAgentResult& r) {
  return test::planError(instance, r);
}

struct Tally {
  int compared = 0;
  std::int64_t from_cleanup = 0;
  std::int64_t from_open_or_focal = 0;
  std::int64_t symmetry_splits = 0;  // target, rectangle and corridor
  std::int64_t above_optimum = 0;    // runs whose cost is not the optimum
};

/// Solves `instance` with CBS (the oracle) and with EECBS for several w; false if CBS ran
/// over its node budget (the instance says nothing then).
bool compareWithOptimum(const Instance& instance, Tally& tally, const std::string& where) {
  DistanceCache d(instance.grid);
  CbsOptions optimal;
  optimal.max_hl_nodes = 5000;
  const CbsResult opt = solveCbs(instance, d, optimal);
  if (opt.plan.status == PlanStatus::Timeout) return false;
  EXPECT_TRUE(opt.plan.solved()) << where;
  if (!opt.plan.solved()) return false;
  ++tally.compared;
  const auto optimum = static_cast<double>(opt.plan.sum_of_costs);
  for (const double w : {1.02, 1.2, 1.5}) {
    CbsOptions options = CbsOptions::eecbs(w);
    options.max_hl_nodes = 20000;
    const CbsResult r = solveCbs(instance, d, options);
    EXPECT_TRUE(r.plan.solved()) << where << " w " << w << " " << toString(r.plan.status);
    if (!r.plan.solved()) continue;
    EXPECT_EQ(check(instance, r.plan), "") << where << " w " << w;
    EXPECT_LE(static_cast<double>(r.plan.sum_of_costs), w * optimum + 1e-9) << where << " w " << w;
    EXPECT_GE(r.plan.sum_of_costs, opt.plan.sum_of_costs) << where << " w " << w;
    EXPECT_LE(r.stats.lower_bound, opt.plan.sum_of_costs) << where << " w " << w;
    EXPECT_LE(r.stats.root_lower_bound, opt.plan.sum_of_costs) << where << " w " << w;
    // The plan is proven within w of the bound it reports, not only of the optimum.
    EXPECT_LE(static_cast<double>(r.plan.sum_of_costs),
              w * static_cast<double>(r.stats.lower_bound) + 1e-9)
        << where << " w " << w;
    tally.from_cleanup += r.stats.expanded_cleanup;
    tally.from_open_or_focal += r.stats.expanded_open + r.stats.expanded_focal;
    tally.above_optimum += r.plan.sum_of_costs > opt.plan.sum_of_costs;
    for (const auto kind :
         {cbs::ConflictKind::Target, cbs::ConflictKind::Rectangle, cbs::ConflictKind::Corridor}) {
      tally.symmetry_splits += r.stats.conflicts_split[static_cast<std::size_t>(kind)];
    }
  }
  return true;
}

TEST(Eecbs, WithinTheBoundOfTheOptimumOnDenseRandomInstances) {
  const Grid grid =
      loadMovingAiMap(std::string(MRP_SOURCE_DIR) + "/scenarios/maps/random-16-16.map");
  std::mt19937_64 rng(7);
  Tally tally;
  for (int iter = 0; tally.compared < 40 && iter < 200; ++iter) {
    std::uniform_int_distribution<std::size_t> agents(8, 24);
    const Instance instance = test::randomInstance(grid, agents(rng), rng);
    compareWithOptimum(instance, tally, "random-16-16 iter " + std::to_string(iter));
  }
  EXPECT_GE(tally.compared, 40);
  // All three lists take part, the reasoning fires, and the bound is used (not just optima).
  EXPECT_GT(tally.from_cleanup, 0);
  EXPECT_GT(tally.from_open_or_focal, 0);
  EXPECT_GT(tally.symmetry_splits, 0);
  EXPECT_GT(tally.above_optimum, 0);
  std::cout << "compared " << tally.compared << ", expanded from CLEANUP " << tally.from_cleanup
            << ", from OPEN or FOCAL " << tally.from_open_or_focal << ", symmetry splits "
            << tally.symmetry_splits << ", runs above the optimum " << tally.above_optimum << "\n";
}

TEST(Eecbs, WithinTheBoundInRoomsAndWarehouses) {
  std::mt19937_64 rng(11);
  Tally tally;
  const Grid warehouse = test::warehouseGrid(3, 3, 4);
  for (int iter = 0; tally.compared < 40 && iter < 200; ++iter) {
    const Grid grid = iter % 2 == 0 ? test::roomsGrid(3, 3, 4, rng) : warehouse;
    std::uniform_int_distribution<std::size_t> agents(6, 12);
    const Instance instance = test::randomInstance(grid, agents(rng), rng);
    compareWithOptimum(
        instance, tally,
        (iter % 2 == 0 ? "rooms" : "warehouse") + std::string(" iter ") + std::to_string(iter));
  }
  EXPECT_GE(tally.compared, 40);
  EXPECT_GT(tally.symmetry_splits, 0);
  std::cout << "compared " << tally.compared << ", symmetry splits " << tally.symmetry_splits
            << ", runs above the optimum " << tally.above_optimum << "\n";
}

TEST(Eecbs, SolveEecbsIsSolveCbsWithItsOptions) {
  std::mt19937_64 rng(3);
  const Grid grid = test::randomGrid(10, 10, 0.2, rng);
  const Instance instance = test::randomInstance(grid, 8, rng);
  DistanceCache d(grid);
  const CbsResult a = solveEecbs(instance, d, 1.3);
  const CbsResult b = solveCbs(instance, d, CbsOptions::eecbs(1.3));
  ASSERT_TRUE(a.plan.solved());
  EXPECT_EQ(a.plan.paths, b.plan.paths);  // deterministic
  EXPECT_EQ(check(instance, a.plan), "");
}

}  // namespace
}  // namespace mrp
