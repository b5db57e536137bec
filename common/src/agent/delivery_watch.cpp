#include "mrp/agent/delivery_watch.hpp"

#include <algorithm>

namespace mrp::agent {

bool othersHearWhatWeDoNot(const PeerTable& peers, const PeerView& p, Time now, Duration recent,
                           int lease_ticks) {
  const int ours = p.has_state ? p.state_tick : -1;
  for (const PeerView& q : peers.all()) {
    if (q.id == p.id || !q.alive || !q.has_state || now - q.last_heard > recent) continue;
    const SeenOf* seen = q.seenOf(p.id);
    if (seen != nullptr && seen->heard_tick > ours + lease_ticks) return true;
  }
  return false;
}

bool DeliveryWatch::renewDue(const PeerTable& peers, Time now, Duration recent, int lease_ticks) {
  bool stuck = false;
  for (const PeerView& p : peers.all()) {
    const bool heard = p.has_state && now - p.last_heard <= recent;
    // Only a peer silent to us is looked up in the others' lists: the check stays linear in
    // the fleet while every link works.
    const bool missing = heard ? p.alive && p.reported_latest_version > p.latestVersion()
                               : othersHearWhatWeDoNot(peers, p, now, recent, lease_ticks);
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
