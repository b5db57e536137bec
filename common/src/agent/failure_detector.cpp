#include "mrp/agent/failure_detector.hpp"

#include <algorithm>

namespace mrp::agent {

FailureDetector::FailureDetector(RobotId self, Quorum quorum,
                                 std::chrono::milliseconds liveliness_lease)
    : self_(self), quorum_(quorum), liveliness_lease_(liveliness_lease) {}

Duration FailureDetector::silenceLease(bool started) const {
  if (started) return liveliness_lease_;
  // Before the start: three leases, and at least 100 ms per robot beyond 2 s (discovery and
  // the first plans of 50 processes starve some of them for seconds on 2 cores).
  const auto fleet = static_cast<std::int64_t>(quorum_.fleet_size);
  return std::max<Duration>(3 * liveliness_lease_, std::chrono::milliseconds(2000 + 100 * fleet));
}

bool FailureDetector::hearsMajority(const PeerTable& peers, Time now, bool started) const {
  // "Recently" is half a lease (at least 1.5 ticks): when a partition starts, the peers across
  // it fall silent within a tick of each other, so when the first of them has been silent for
  // a lease the others have been silent for longer than that too.
  const auto recent = silenceLease(started) / 2;
  std::size_t heard = 1;  // us
  bool with_smallest = quorum_.isSmallest(self_);
  for (const PeerView& p : peers.all()) {
    if (p.alive && p.has_state && now - p.last_heard <= recent) {
      ++heard;
      with_smallest = with_smallest || quorum_.isSmallest(p.id);
    }
  }
  return quorum_.heldBy(heard, with_smallest);
}

bool FailureDetector::noteMajority(const PeerTable& peers, Time now, bool started) {
  const bool majority = hearsMajority(peers, now, started);
  if (majority && !heard_majority_) majority_since_ = now;
  heard_majority_ = majority;
  return majority;
}

void FailureDetector::declareDead(PeerTable& peers, PeerView& p) {
  p.alive = false;
  peers.markChanged(p.id);
}

std::vector<RobotId> FailureDetector::detect(PeerTable& peers, Time now, bool started) {
  // The transport's liveliness alone is not enough (Fast DDS 2.9 does not report a killed
  // writer's lost liveliness while any other writer of the same kind is alive,
  // eProsima/Fast-DDS#4373), so the lease is also kept here, on the arrival times of state
  // samples, which every robot sends each tick.
  const auto lease = silenceLease(started);
  // Deaths are declared only while we hear a majority of the fleet. A robot cut off from it
  // cannot tell a partition from deaths, and it would place the robots of the other side at
  // the cells it last heard of, while they go on moving. When the majority is heard again,
  // every silent peer gets a fresh lease: its reports may still be on their way, and until they
  // come it is alive for us, so fencing holds us where it may be (it must confirm our moves).
  const bool majority = noteMajority(peers, now, started);
  std::vector<RobotId> dead;
  Time next = Time::max();
  dirty_ = false;
  started_ = started;
  awaiting_ = false;
  for (PeerView& p : peers.all()) {
    const RobotId id = p.id;
    if (!p.alive || !p.has_state) continue;
    const Time since = std::max(p.last_heard, majority_since_);
    if (majority && now - since > lease) {
      if (othersReportedWhatTheyKnow(peers, p, now, started)) {
        declareDead(peers, p);
        dead.push_back(id);
        continue;
      }
      awaiting_ = true;
    }
    // The next moments this peer's silence crosses half a lease (report, majority) or a lease.
    for (const Time at : {p.last_heard + lease / 2, since + lease}) {
      if (at >= now) next = std::min(next, at + Duration(1));
    }
  }
  next_deadline_ = next;
  return dead;
}

bool FailureDetector::writerLost(PeerTable& peers, RobotId id, Time now, bool started) {
  PeerView& p = peers.peer(id);
  if (!p.alive) return false;
  // Cut off from the majority, we would take a partition for deaths (detect). Just back in
  // touch with it, a writer lost during the partition may be alive and on its way back (Fast
  // DDS rediscovers the far side's participants one by one): like every silent peer then, it
  // gets a fresh lease in detect() (once, robot 1 declared a live robot 4 dead a tick after a
  // partition healed, and took it back three ticks later).
  const bool majority = noteMajority(peers, now, started);
  if (!majority || now - majority_since_ <= silenceLease(started) ||
      !othersReportedWhatTheyKnow(peers, p, now, started))
    return false;
  declareDead(peers, p);
  dirty_ = true;
  return true;
}

bool FailureDetector::othersReportedWhatTheyKnow(const PeerTable& peers, const PeerView& dead,
                                                 Time now, bool started) {
  // A peer that heard it later, or received a plan of it that we never did, knows better where
  // it stopped (after a partition, only the robots of its side do): wait for its report. Those
  // reports cover every place it may be, for every robot it moved with the confirmations of
  // (any two majorities share a robot, and fencing bounds it by what that robot confirmed).
  const auto recent = silenceLease(started) / 2;
  const SeenOf ours = dead.knowledge();
  for (const PeerView& p : peers.all()) {
    const RobotId id = p.id;
    if (id == dead.id || !p.alive || !p.has_state || now - p.last_heard > recent) continue;
    const SeenOf* seen = p.seenOf(dead.id);
    if (seen == nullptr || knowsAsMuch(ours, *seen)) continue;
    const ReportedDeath* report = dead.reported_dead.find(id);
    // A report made on an older state than our last one still counts: under loss, a reporter
    // may have missed the robot's last state but received its last plan, which we missed.
    if (report == nullptr || !knowsAsMuch(report->knowledge, *seen)) {
      deaths_awaiting_reports_.insert(dead.id);
      return false;
    }
  }
  return true;
}

std::optional<DeadReportMsg> FailureDetector::report(const PeerTable& peers, Time now,
                                                     bool started) {
  // Silent for half a lease is reported already, before we take it for dead: a peer that
  // waits for our report before it declares a death must not wait for us while we wait for it.
  const auto recent = silenceLease(started) / 2;
  std::vector<std::pair<RobotId, std::pair<int, SeenOf>>> silent;
  for (const PeerView& p : peers.all()) {
    const RobotId id = p.id;
    if (p.has_state && (!p.alive || now - p.last_heard > recent))
      silent.push_back({id, {p.state_tick, p.knowledge()}});
  }
  silent_.clear();
  for (const auto& [id, news] : silent)
    silent_.insert(id);
  if (silent == reported_silent_) return std::nullopt;
  reported_silent_ = std::move(silent);
  DeadReportMsg out;
  out.reporter = self_;
  for (const auto& [id, news] : reported_silent_) {
    DeadRobotEntry d;
    d.robot = id;
    d.last_tick = news.first;
    d.knowledge = news.second;
    d.cells = peers.find(id)->deadCellsFromOurNews();
    out.dead.push_back(std::move(d));
  }
  return out;
}

}  // namespace mrp::agent
