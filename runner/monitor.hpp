// What the runner hears on the DDS topics, kept as the agents keep it (mrp::PeerView), and the
// run control it publishes (GO, STOP).
#pragma once

#include <memory>
#include <mutex>
#include <set>

#include "Control.h"
#include "Reservation.h"
#include "RobotState.h"
#include "mrp/agent/fleet_ids.hpp"
#include "mrp/dds/participant.hpp"
#include "mrp/dds/validation.hpp"
#include "mrp/start_gate.hpp"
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
  /// Samples that failed the checks every agent applies.
  std::int64_t rejected() const;

  /// Tick 0 starts at `epoch` for everyone.
  void go(Time epoch);
  void stop();

 private:
  mutable std::mutex mutex_;
  agent::FleetIds fleet_;
  Grid grid_;
  dds::SampleLimits limits_;
  FleetPeers peers_;
  std::int64_t rejected_ = 0;
  dds::Participant participant_;
  dds::Writer<msg::Control> control_;
  std::unique_ptr<dds::Subscription<msg::Reservation>> reservations_;
  std::unique_ptr<dds::Subscription<msg::RobotState>> states_;
};

}  // namespace mrp::runner
