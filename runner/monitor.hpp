// What the runner hears on the DDS topics, kept as the agents keep it (mrp::PeerView), and the
// run control it publishes (GO, STOP). With teams it is also the world model that plays the
// robots' sensors (mrp/team/perception_server.hpp): their state reports in, their views out.
#pragma once

#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "Control.h"
#include "Perception.h"
#include "Reservation.h"
#include "RobotState.h"
#include "mrp/agent/fleet_ids.hpp"
#include "mrp/dds/participant.hpp"
#include "mrp/dds/validation.hpp"
#include "mrp/start_gate.hpp"
#include "mrp/team/perception_server.hpp"
#include "mrp/tick_clock.hpp"
#include "run_options.hpp"

namespace mrp::runner {

class Monitor {
 public:
  explicit Monitor(const ResolvedRun& run);

  /// `f(const FleetPeers&)` under the lock, without copying the views.
  template <class F>
  auto withPeers(F&& f) const {
    std::lock_guard lock(mutex_);
    return f(peers_);
  }
  FleetPeers peers() const;
  int discoveryServersHeard() const { return participant_.discoveryServersHeard(); }
  /// Participants of other fleets seen on the run's domain (mrp::dds::Participant).
  int foreignParticipants() const { return participant_.foreignParticipants(); }
  /// Samples that failed the checks every agent applies.
  std::int64_t rejected() const;

  /// Tick 0 starts at `epoch` for everyone.
  void go(Time epoch);
  void stop();

  /// Teams: robot `id` died in `cell`, where its body stays in every later view.
  void died(RobotId id, Cell cell);
  /// Teams: sends the views that fell due without a report (called every poll).
  void servePerceptions();
  /// Teams: the world model's counts (views on time, at the deadline, lost), for the report.
  nlohmann::json perceptionCounts() const;

 private:
  mutable std::mutex mutex_;
  agent::FleetIds fleet_;
  Grid grid_;
  dds::SampleLimits limits_;
  FleetPeers peers_;
  std::int64_t rejected_ = 0;
  dds::Participant participant_;
  dds::Writer<msg::Control> control_;
  std::unique_ptr<dds::FleetSubscription> fleet_sub_;  // states and reservations
  // Teams only.
  void publishDueViews();  // with mutex_ held
  std::unique_ptr<team::PerceptionServer> world_;
  dds::Writer<msg::Perception> perception_;
  std::mt19937_64 rng_;
  double perception_loss_ = 0.0;
  std::int64_t views_sent_ = 0;
  std::int64_t views_lost_ = 0;
};

}  // namespace mrp::runner
