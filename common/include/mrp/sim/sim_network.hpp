// A simulated DDS network for the in-process fleet simulator, with the delivery guarantees mrp's
// topics have over Fast DDS (RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 per key):
// - every sample is delivered to every other endpoint after a seeded random delay, in order per
//   writer and reader (a reliable reader holds later samples until a gap is repaired);
// - a sample lost on a link (probability `loss`, or the link is down: a partition) is sent again
//   after the writer's next heartbeat and the reader's request, until it arrives, unless the
//   writer has written a newer sample of the same key by then (its history keeps one per key):
//   the reader then never gets it;
// - market bids and declines reach only the robot they are addressed to (the inbox filter);
// - an endpoint that joins late receives every live writer's latest sample of each key;
// - two endpoints hear nothing of each other until they have discovered each other, each pair
//   at its own time after the later one joined (options.discovery);
// - a dead endpoint sends and receives nothing more; what it already sent still arrives, and
//   its state writer's liveliness is reported lost after the liveliness lease.
// Samples of different writers or topics may be reordered.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "mrp/agent/messages.hpp"
#include "mrp/tick_clock.hpp"

namespace mrp::sim {

struct NetworkOptions {
  /// One-way delay of each sample on each link, uniform in [min_delay, max_delay].
  Duration min_delay = std::chrono::microseconds(200);
  Duration max_delay = std::chrono::milliseconds(3);
  /// Deliveries are rounded up to this grain, so that a fleet's samples arrive in batches.
  Duration grain = std::chrono::milliseconds(1);
  /// Probability that one transmission of a sample on one link is lost.
  double loss = 0.0;
  /// The reliable writer's heartbeat period: a lost sample is asked for again after the next
  /// heartbeat (a random phase of it) and sent again a round trip later.
  Duration repair = std::chrono::milliseconds(200);
  /// How long a dead writer's liveliness takes to be reported lost.
  Duration liveliness_lease = std::chrono::seconds(1);
  /// Two endpoints exchange nothing until they have discovered each other: uniform in
  /// [0, discovery] after the later of them joined, drawn per pair (DDS discovery of each
  /// remote participant takes its own time). Samples sent before are repaired after it, as on
  /// a link that was down: a late joiner hears the fleet robot by robot.
  Duration discovery = Duration(0);
  std::uint64_t seed = 1;
};

/// The kinds of sample, one DDS topic each (the index of mrp::agent::Message).
inline constexpr std::size_t kTopics = std::variant_size_v<agent::Message>;

struct NetworkStats {
  std::int64_t sent = 0;        // samples written
  std::int64_t deliveries = 0;  // samples handed to a reader
  std::int64_t transmissions = 0;
  std::int64_t lost = 0;          // transmissions lost to `loss`
  std::int64_t cut = 0;           // transmissions lost to a link that was down
  std::int64_t undiscovered = 0;  // transmissions before the two endpoints discovered each other
  std::int64_t superseded = 0;    // never delivered: a newer sample of the key came first
  std::array<std::int64_t, kTopics> sent_by_topic{};
};

class SimNetwork {
 public:
  using Endpoint = int;
  /// True while nothing from `from` reaches `to` at `now` (a partition).
  using LinkDown = std::function<bool(Endpoint from, Endpoint to, Time now)>;
  /// A delivery: to, from, the sample, the writer's identity.
  using Deliver =
      std::function<void(Endpoint to, const agent::Message& m, const agent::Sender& from, Time at)>;
  using WriterLost = std::function<void(Endpoint to, std::uint64_t writer, Time at)>;

  /// The only endpoint a sample goes to (market bids and declines), nullopt: everyone.
  using Addressee = std::function<std::optional<Endpoint>(const agent::Message& m)>;

  SimNetwork(int endpoints, NetworkOptions options);

  void setLinkDown(LinkDown f) { link_down_ = std::move(f); }
  void setAddressee(Addressee f) { addressee_ = std::move(f); }
  /// Per endpoint, the loss of its outgoing transmissions (default: options.loss for all).
  void setSenderLoss(std::vector<double> loss) { sender_loss_ = std::move(loss); }
  /// The endpoint takes part from `now` on (late joiners get the writers' histories).
  void join(Endpoint e, Time now);
  /// The endpoint is gone at `now` (a killed process).
  void kill(Endpoint e, Time now);
  bool alive(Endpoint e) const { return alive_[static_cast<std::size_t>(e)]; }

  /// `from` writes `m` at `now`.
  void send(Endpoint from, const agent::Message& m, Time now);
  /// The time of the next delivery or liveliness report (Time::max() if none).
  Time nextEvent() const;
  /// Hands over everything due by `now`, in time order.
  void deliverDue(Time now, const Deliver& deliver, const WriterLost& lost);

  /// The writer identity of endpoint `e`'s writer of topic `topic` (what receivers see).
  static std::uint64_t writerId(Endpoint e, std::size_t topic) {
    return static_cast<std::uint64_t>(e) * kTopics + topic + 1;
  }
  const NetworkStats& stats() const { return stats_; }

 private:
  struct Sample {
    std::shared_ptr<const agent::Message> message;
    Endpoint from = 0;
    std::size_t topic = 0;
    std::uint64_t key = 0;
    Time written{};
    /// When the writer wrote a newer sample of the key (its history then drops this one).
    Time superseded_at = Time::max();
  };
  struct Transmission {
    std::shared_ptr<Sample> sample;
    Endpoint to = 0;
    Time sent_at{};  // the transmission that got through
  };

  Time rounded(Time t) const;
  /// One link's one-way delay, drawn.
  Duration delay();
  /// Schedules the delivery of `sample` to `to`, written at `now`.
  void transmit(const std::shared_ptr<Sample>& sample, Endpoint to, Time now);
  std::uint64_t keyOf(const agent::Message& m) const;
  Time& channelClock(Endpoint from, std::size_t topic, Endpoint to);
  Time& discoveredAt(Endpoint a, Endpoint b) {
    return discovered_[static_cast<std::size_t>(a) * static_cast<std::size_t>(endpoints_) +
                       static_cast<std::size_t>(b)];
  }

  int endpoints_;
  NetworkOptions options_;
  std::mt19937_64 rng_;
  LinkDown link_down_;
  Addressee addressee_;
  std::vector<double> sender_loss_;
  std::vector<bool> alive_;
  std::vector<Time> died_at_;
  // Events by time: transmissions (attempts and arrivals) and liveliness reports.
  std::map<Time, std::vector<Transmission>> queue_;
  std::map<Time, std::vector<std::pair<Endpoint, Endpoint>>> liveliness_;  // (to, dead writer)
  // Per writer, topic and key: the latest sample (TRANSIENT_LOCAL history) and its sequence.
  std::vector<std::map<std::uint64_t, std::shared_ptr<Sample>>> history_;
  // Per (writer, topic, reader): the time of the last delivery, for in-order delivery.
  std::vector<Time> channel_;
  // Per (endpoint, endpoint): when they discovered each other (empty without options.discovery).
  std::vector<Time> discovered_;
  // Scratch space of deliverDue.
  std::vector<std::size_t> sort_start_;
  std::vector<const Transmission*> sorted_;
  NetworkStats stats_;
};

}  // namespace mrp::sim
