// Samples from a rogue or buggy participant are rejected with a reason, never trusted.
#include <gtest/gtest.h>

#include "mrp/dds/validation.hpp"
#include "mrp/dds/wire.hpp"

namespace mrp::dds {
namespace {

class SampleValidation : public ::testing::Test {
 protected:
  // 4 x 2 map, cell 5 blocked.
  Grid grid_{4, 2, {1, 1, 1, 1, 1, 0, 1, 1}};
  agent::FleetIds fleet_{{1, 2, 3}};
  SampleLimits limits_{&grid_, &fleet_, 16, 100};

  static mrp::msg::Reservation reservation(RobotId id, std::vector<std::int32_t> cells,
                                           int first_tick = 0) {
    mrp::msg::Reservation r;
    r.robot_id(id);
    r.plan_version(1);
    r.first_tick(first_tick);
    r.cells(std::move(cells));
    return r;
  }
};

TEST_F(SampleValidation, AcceptsAPlausibleReservation) {
  EXPECT_FALSE(checkReservation(reservation(1, {0, 1, 2, 2, 6}), limits_, 0));
}

TEST_F(SampleValidation, RejectsBadReservations) {
  EXPECT_EQ(checkReservation(reservation(9, {0, 1}), limits_, 0), "unknown robot id");
  EXPECT_EQ(checkReservation(reservation(1, {}), limits_, 0), "empty plan");
  EXPECT_EQ(checkReservation(reservation(1, std::vector<std::int32_t>(17, 0)), limits_, 0),
            "oversized plan");
  EXPECT_EQ(checkReservation(reservation(1, {0, 1}, 500), limits_, 0), "implausible first tick");
  EXPECT_EQ(checkReservation(reservation(1, {0, 1}, -3), limits_, 0), "implausible first tick");
  EXPECT_EQ(checkReservation(reservation(1, {0, 1, 5}), limits_, 0),
            "cell outside the map or blocked");
  EXPECT_EQ(checkReservation(reservation(1, {0, 99}), limits_, 0),
            "cell outside the map or blocked");
  EXPECT_EQ(checkReservation(reservation(1, {0, 2}), limits_, 0),
            "plan jumps between non-adjacent cells");
  auto v0 = reservation(1, {0});
  v0.plan_version(0);
  EXPECT_EQ(checkReservation(v0, limits_, 0), "plan version 0");
  const auto entry = [](RobotId id) {
    mrp::msg::BasisEntry b;
    b.robot_id(id);
    b.plan_version(1);
    return b;
  };
  auto basis = reservation(3, {0});
  basis.basis({entry(1), entry(2)});
  EXPECT_FALSE(checkReservation(basis, limits_, 0));
  basis.basis({entry(1), entry(7)});
  EXPECT_EQ(checkReservation(basis, limits_, 0), "unknown robot id in basis");
  basis.basis({entry(3)});
  EXPECT_EQ(checkReservation(basis, limits_, 0), "unknown robot id in basis");
  basis.basis(std::vector<mrp::msg::BasisEntry>(4, entry(1)));
  EXPECT_EQ(checkReservation(basis, limits_, 0), "oversized basis");
}

TEST_F(SampleValidation, RejectsBadStates) {
  mrp::msg::RobotState s;
  s.robot_id(2);
  s.tick(10);
  s.cell(3);
  EXPECT_FALSE(checkState(s, limits_, 10));
  s.tick(5000);
  EXPECT_EQ(checkState(s, limits_, 10), "implausible tick");
  s.tick(10);
  s.cell(5);
  EXPECT_EQ(checkState(s, limits_, 10), "cell outside the map or blocked");
  s.cell(-1);  // not on the map yet is fine
  EXPECT_FALSE(checkState(s, limits_, 10));
  s.step_index(1000);
  EXPECT_EQ(checkState(s, limits_, 10), "implausible step");
  s.step_index(0);
  s.seen_versions(std::vector<mrp::msg::SeenVersion>(10));
  EXPECT_EQ(checkState(s, limits_, 10), "oversized seen list");
  mrp::msg::SeenVersion heard;
  heard.robot_id(1);
  heard.heard_tick(9);
  s.seen_versions({heard});
  EXPECT_FALSE(checkState(s, limits_, 10));
  heard.heard_tick(900);
  s.seen_versions({heard});
  EXPECT_EQ(checkState(s, limits_, 10), "implausible heard tick in seen list");
  heard.heard_tick(-7);
  s.seen_versions({heard});
  EXPECT_EQ(checkState(s, limits_, 10), "implausible heard tick in seen list");
  s.seen_versions({});
  s.robot_id(42);
  EXPECT_EQ(checkState(s, limits_, 10), "unknown robot id");
}

TEST_F(SampleValidation, RejectsBadDeadReports) {
  const auto report = [](RobotId reporter, RobotId dead, std::vector<std::int32_t> cells) {
    mrp::msg::DeadRobot d;
    d.robot_id(dead);
    d.last_tick(4);
    d.step_index(2);
    d.cells(std::move(cells));
    mrp::msg::DeadReport r;
    r.reporter(reporter);
    r.dead().push_back(std::move(d));
    return r;
  };
  EXPECT_FALSE(checkDeadReport(report(1, 2, {0, 1, 2}), limits_, 10, 4));
  EXPECT_EQ(checkDeadReport(report(9, 2, {0}), limits_, 10, 4), "unknown robot id");
  EXPECT_EQ(checkDeadReport(report(1, 9, {0}), limits_, 10, 4), "unknown robot id in dead list");
  EXPECT_EQ(checkDeadReport(report(1, 1, {0}), limits_, 10, 4), "unknown robot id in dead list");
  EXPECT_EQ(checkDeadReport(report(1, 2, {0, 5}), limits_, 10, 4),
            "cell outside the map or blocked");
  EXPECT_EQ(checkDeadReport(report(1, 2, {0, -1}), limits_, 10, 4),
            "cell outside the map or blocked");
  EXPECT_EQ(checkDeadReport(report(1, 2, {0, 1, 2, 3, 4}), limits_, 10, 4), "oversized dead cells");
  auto far = report(1, 2, {0});
  far.dead()[0].last_tick(5000);
  EXPECT_EQ(checkDeadReport(far, limits_, 10, 4), "implausible tick");
  auto step = report(1, 2, {0});
  step.dead()[0].step_index(1000);
  EXPECT_EQ(checkDeadReport(step, limits_, 10, 4), "implausible step");
  auto many = report(1, 2, {0});
  many.dead().resize(4);
  EXPECT_EQ(checkDeadReport(many, limits_, 10, 4), "oversized dead list");
}

TEST_F(SampleValidation, ObservationsNameCellsOfTheMapFromAFleetRobot) {
  // An explorer does not know which cells are free: any cell of the map's size will do, even
  // one the true map blocks (cell 5), but nothing outside it.
  agent::ObservationMsg o{2, 1, 5, {0, 1}, {5}};
  const agent::ObservationMsg back = fromWire(toWire(o));
  EXPECT_EQ(back.robot, 2u);
  EXPECT_EQ(back.seq, 1u);
  EXPECT_EQ(back.from, 5);
  EXPECT_EQ(back.free, (std::vector<Cell>{0, 1}));
  EXPECT_EQ(back.blocked, (std::vector<Cell>{5}));
  EXPECT_FALSE(agent::checkObservation(back, limits_));
  EXPECT_EQ(agent::checkObservation({9, 1, 0, {}, {}}, limits_), "unknown robot id");
  EXPECT_EQ(agent::checkObservation({2, 0, 0, {}, {}}, limits_), "observation sequence 0");
  EXPECT_EQ(agent::checkObservation({2, 1, 8, {}, {}}, limits_), "cell outside the map");
  EXPECT_EQ(agent::checkObservation({2, 1, 0, {0, -1}, {}}, limits_), "cell outside the map");
  EXPECT_EQ(agent::checkObservation({2, 1, 0, {}, {8}}, limits_), "cell outside the map");
  EXPECT_EQ(agent::checkObservation({2, 1, 0, std::vector<Cell>(9, 0), {}}, limits_),
            "oversized observation");
}

TEST_F(SampleValidation, APerceptionSeesFleetRobotsInFreeCellsOnly) {
  // Robot 1's view: robot 2 in cell 0, robot 3 dead in cell 6 or 7 (its report was late).
  team::PerceptionSample p{1, {4, {{2, {0}, true}, {3, {6, 7}, false}}}};
  const team::PerceptionSample back = fromWire(toWire(p));
  EXPECT_EQ(back.observer, 1u);
  EXPECT_EQ(back.seen.tick, 4);
  ASSERT_EQ(back.seen.robots.size(), 2u);
  EXPECT_EQ(back.seen.robots[1].cells, (std::vector<Cell>{6, 7}));
  EXPECT_FALSE(back.seen.robots[1].alive);
  EXPECT_FALSE(team::checkPerception(back, grid_, fleet_));
  const auto bad = [&](team::PerceptionSample q) {
    return team::checkPerception(q, grid_, fleet_).value_or("");
  };
  EXPECT_EQ(bad({9, {4, {}}}), "perception for a robot not in the fleet");
  EXPECT_EQ(bad({1, {-2, {}}}), "perception of a tick before -1");
  EXPECT_EQ(bad({1, {4, {{9, {0}, true}}}}), "perception of a robot not in the fleet");
  EXPECT_EQ(bad({1, {4, {{1, {0}, true}}}}), "perception that sees the observer itself");
  EXPECT_EQ(bad({1, {4, {{2, {0}, true}, {2, {1}, true}}}}), "perception that sees a robot twice");
  EXPECT_EQ(bad({1, {4, {{2, {}, true}}}}), "perception with no cell, or too many, for a robot");
  EXPECT_EQ(bad({1, {4, {{2, {5}, true}}}}),
            "perception with a cell off the map or on an obstacle");
  EXPECT_EQ(bad({1, {4, {{2, {8}, true}}}}),
            "perception with a cell off the map or on an obstacle");
  EXPECT_EQ(team::checkPerception({1, {4, {{2, {0, 1, 2}, true}}}}, grid_, fleet_, 2),
            "perception with no cell, or too many, for a robot");
}

}  // namespace
}  // namespace mrp::dds
