// Noticing that a live peer's plans stop reaching us (docs/reliability.md, "Stuck links"). A
// peer's state says which plan version it published last; DDS delivers that reservation within
// a few heartbeats, even under heavy loss. A peer that reports a version we never get, for far
// longer than that, while its states keep coming, means our link to its reservation writer is
// stuck (once in some 150 runs, after a partition longer than the participant lease, Fast DDS
// 2.9 rediscovered a participant and matched its state writer but delivered no reservation
// again). The remedy is a fresh reader: new endpoints are matched from scratch, and the writer
// sends its latest sample to them (transient-local). Clock-free: the caller passes the time.
#pragma once

#include <map>

#include "mrp/agent/peer_table.hpp"
#include "mrp/tick_clock.hpp"

namespace mrp::agent {

class DeliveryWatch {
 public:
  /// `patience`: how long a reported plan may be missing before the link counts as stuck.
  explicit DeliveryWatch(Duration patience) : patience_(patience), backoff_(patience) {}

  /// True when our subscriptions should be renewed now: a peer heard within `recent` reported a
  /// plan we do not hold for `patience` (after a renewal, the patience doubles, up to 8 times).
  bool renewDue(const PeerTable& peers, Time now, Duration recent);
  int renewals() const { return renewals_; }

 private:
  Duration patience_;
  Duration backoff_;
  std::map<RobotId, Time> missing_since_;
  int renewals_ = 0;
};

}  // namespace mrp::agent
