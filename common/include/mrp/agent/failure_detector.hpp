// Failure detection with quorum and dead reports (docs/architecture.md, "Fencing"). A peer silent
// for a lease is declared dead, but only while we hear a quorum of the fleet (mrp/quorum.hpp; a
// robot cut off by a partition cannot tell the far side from the dead), and only once every peer
// that holds more news of it than we do has reported where it believes the silent robot may be.
// Silent peers are reported after half a lease already, so two robots never wait for each
// other's report. Clock-free: the caller passes the time.
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "mrp/agent/messages.hpp"
#include "mrp/agent/peer_table.hpp"
#include "mrp/quorum.hpp"

namespace mrp::agent {

class FailureDetector {
 public:
  /// `liveliness_lease`: the transport's lease on state samples (mrp/agent/leases.hpp).
  FailureDetector(RobotId self, Quorum quorum, std::chrono::milliseconds liveliness_lease);

  /// How long a peer may stay silent before it counts as dead. Before the start (`started`
  /// false) a false death costs much and a real one little (nobody moves): longer then.
  Duration silenceLease(bool started) const;
  /// True while the robots we heard from recently (us included) are a quorum (mrp/quorum.hpp).
  bool hearsMajority(const PeerTable& peers, Time now, bool started) const;

  /// Declares dead the peers silent for a lease, when the quorum and report rules allow it.
  /// Returns those newly declared (their view says alive = false, marked changed).
  std::vector<RobotId> detect(PeerTable& peers, Time now, bool started);
  /// The transport reports a writer gone: true if that makes `id` dead now (same rules).
  bool writerLost(PeerTable& peers, RobotId id, Time now, bool started);
  /// Where we believe the silent peers may be, when that changed since the last report.
  std::optional<DeadReportMsg> report(const PeerTable& peers, Time now, bool started);

  /// Silent peers whose death had to wait for the report of a peer with more news of them.
  const std::set<RobotId>& deathsAwaitingReports() const { return deaths_awaiting_reports_; }

  /// What detect() and report() depend on besides the time: news of robot `id` (a plan or a
  /// state), a dead report, a death undone. Between such news and the next deadline (a peer's
  /// silence crossing half a lease or a lease) they have nothing new to say, and are skipped.
  void noteNews(RobotId id) {
    if (silent_.count(id)) dirty_ = true;
  }
  void noteChange() { dirty_ = true; }
  /// True if detect() and report() may say something new at `now`.
  bool mustLook(Time now, bool started) const {
    return dirty_ || !heard_majority_ || awaiting_ || started != started_ || now >= next_deadline_;
  }

 private:
  bool othersReportedWhatTheyKnow(const PeerTable& peers, const PeerView& dead, Time now,
                                  bool started);
  void declareDead(PeerTable& peers, PeerView& p);
  /// hearsMajority, and since when we hear the majority again (a heal: majority_since_).
  bool noteMajority(const PeerTable& peers, Time now, bool started);

  RobotId self_;
  Quorum quorum_;
  std::chrono::milliseconds liveliness_lease_;
  bool heard_majority_ = false;
  Time majority_since_{};
  std::set<RobotId> deaths_awaiting_reports_;
  /// What the last dead report said of each silent peer: its last tick and our news of it.
  std::vector<std::pair<RobotId, std::pair<int, SeenOf>>> reported_silent_;
  // When to look again (mustLook).
  Time next_deadline_{};
  bool dirty_ = true;
  bool started_ = false;
  bool awaiting_ = false;  // a peer past its lease waits for a report: any news may free it
  std::set<RobotId> silent_;
};

}  // namespace mrp::agent
