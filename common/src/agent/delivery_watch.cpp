#include "mrp/agent/delivery_watch.hpp"

#include <algorithm>

namespace mrp::agent {

bool DeliveryWatch::renewDue(const PeerTable& peers, Time now, Duration recent) {
  bool stuck = false;
  for (const PeerView& p : peers.all()) {
    const bool missing = p.alive && p.has_state && now - p.last_heard <= recent &&
                         p.reported_latest_version > p.latestVersion();
    if (!missing) {
      missing_since_.erase(p.id);
      continue;
    }
    const Time since = missing_since_.try_emplace(p.id, now).first->second;
    stuck = stuck || now - since >= backoff_;
  }
  if (!stuck) return false;
  ++renewals_;
  // A renewal takes a round of discovery: every peer gets that long again.
  for (auto& [id, since] : missing_since_)
    since = now;
  backoff_ = std::min(2 * backoff_, 8 * patience_);
  return true;
}

}  // namespace mrp::agent
