// mrp/fleet (idl/Fleet.idl) between two DDS participants in one process, on domain 101: the four
// robot-to-robot kinds go out through one writer and come in through one reader, each kind to
// its own callback, and samples whose key belies their content are dropped and counted.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <vector>

#include "mrp/dds/participant.hpp"

namespace {

namespace msg = mrp::msg;
using mrp::dds::Handle;

mrp::dds::ParticipantConfig config(int id) {
  mrp::dds::ParticipantConfig c;
  c.domain = 101;
  c.name = "fleet-topic-test-" + std::to_string(id);
  c.participant_id = id;
  c.max_robots = 4;
  return c;
}

struct Received {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::pair<std::string, std::uint32_t>> samples;  // kind, robot
  std::set<Handle> writers;
  template <class Msg>
  auto record(const std::string& kind) {
    return [this, kind](const Msg& m, const Handle& writer) {
      std::lock_guard lock(mutex);
      samples.emplace_back(kind, mrp::dds::FleetKind<Msg>::robot(m));
      writers.insert(writer);
      changed.notify_all();
    };
  }
};

TEST(FleetTopic, FourKindsShareOneWriterAndOneReaderAndBeliedKeysAreDropped) {
  mrp::dds::Participant robot(config(1));
  const auto states = robot.createWriter<msg::RobotState>();
  const auto reservations = robot.createWriter<msg::Reservation>();
  const auto dead_reports = robot.createWriter<msg::DeadReport>();
  const auto repairs = robot.createWriter<msg::Repair>();
  EXPECT_EQ(states.entity(), reservations.entity());
  EXPECT_EQ(states.entity(), dead_reports.entity());
  EXPECT_EQ(states.entity(), repairs.entity());
  const auto raw = robot.createWriter<msg::FleetMessage>();
  EXPECT_NE(raw.entity(), states.entity());

  msg::RobotState s;
  s.robot_id(1);
  ASSERT_TRUE(states.write(s));
  msg::Reservation r;
  r.robot_id(1);
  ASSERT_TRUE(reservations.write(r));
  msg::DeadReport d;
  d.reporter(1);
  ASSERT_TRUE(dead_reports.write(d));
  msg::Repair p;
  p.resolver_id(1);
  ASSERT_TRUE(repairs.write(p));
  // Robot 1's key on robot 2's state; a state keyed as a repair.
  s.robot_id(2);
  msg::FleetMessage belied = mrp::dds::onFleet(s);
  belied.robot_id(1);
  ASSERT_TRUE(raw.write(belied));
  belied = mrp::dds::onFleet(s);
  belied.kind(msg::FleetKind::FLEET_REPAIR);
  ASSERT_TRUE(raw.write(belied));

  // Transient-local: the reader made afterwards gets the latest of every instance.
  mrp::dds::Participant peer(config(2));
  Received got;
  mrp::dds::FleetCallbacks on;
  on.state = got.record<msg::RobotState>("state");
  on.reservation = got.record<msg::Reservation>("reservation");
  on.dead_report = got.record<msg::DeadReport>("dead report");
  on.repair = got.record<msg::Repair>("repair");
  mrp::dds::FleetSubscription fleet(peer, on);
  std::unique_lock lock(got.mutex);
  const bool all = got.changed.wait_for(lock, std::chrono::seconds(20), [&] {
    return got.samples.size() >= 4 && fleet.mismatched() >= 2;
  });
  ASSERT_TRUE(all) << got.samples.size() << " samples, " << fleet.mismatched() << " mismatched";
  const std::set<std::pair<std::string, std::uint32_t>> kinds(got.samples.begin(),
                                                              got.samples.end());
  EXPECT_EQ(kinds, (std::set<std::pair<std::string, std::uint32_t>>{
                       {"state", 1}, {"reservation", 1}, {"dead report", 1}, {"repair", 1}}));
  EXPECT_EQ(got.samples.size(), 4u);
  EXPECT_EQ(got.writers.size(), 1u);  // all four from one writer
  EXPECT_EQ(fleet.mismatched(), 2);
}

}  // namespace
