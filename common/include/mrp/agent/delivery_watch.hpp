// Noticing that our link to a peer is stuck (docs/reliability.md, "Stuck links"). After a
// partition longer than a finite participant lease (it is infinite now), Fast DDS 2.9
// rediscovered the far side's participants one by one, and for some pairs the matching of their
// endpoints never completed.
// Two signs of it, both needing news that reaches us by other paths:
// - a peer whose states come reports a plan version we never get, for far longer than DDS takes
//   to deliver it even under heavy loss (once in some 150 runs: the state writer was matched
//   again, the reservation writer not);
// - a peer silent to us, that others report hearing more than a lease after we last did (once
//   in some 300 runs: two robots heard nothing of each other while all the others heard both).
// The remedy is fresh readers: new endpoints are matched from scratch, and each writer sends
// its latest sample to them (transient-local). Clock-free: the caller passes the time.
#pragma once

#include <map>

#include "mrp/agent/peer_table.hpp"
#include "mrp/tick_clock.hpp"

namespace mrp::agent {

class DeliveryWatch {
 public:
  /// `patience`: how long a sign must last before the link counts as stuck.
  explicit DeliveryWatch(Duration patience) : patience_(patience), backoff_(patience) {}

  /// True when our subscriptions should be renewed now: a sign above lasted `patience` (after a
  /// renewal, the patience doubles, up to 8 times). `recent`: how long ago a peer's state counts
  /// as news of now; `lease_ticks`: ticks a live peer may stay silent to us (the silence lease).
  bool renewDue(const PeerTable& peers, Time now, Duration recent, int lease_ticks);
  int renewals() const { return renewals_; }

 private:
  Duration patience_;
  Duration backoff_;
  std::map<RobotId, Time> missing_since_;
  int renewals_ = 0;
};

/// True if a peer heard within `recent` reports a state of `p` newer by more than `lease_ticks`
/// than the newest we received: `p` talks to others, not to us.
bool othersHearWhatWeDoNot(const PeerTable& peers, const PeerView& p, Time now, Duration recent,
                           int lease_ticks);

}  // namespace mrp::agent
