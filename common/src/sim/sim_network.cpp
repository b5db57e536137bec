#include "mrp/sim/sim_network.hpp"

#include <algorithm>

namespace mrp::sim {

namespace {

template <class T>
constexpr std::size_t topicOf() {
  return agent::Message(T{}).index();
}

}  // namespace

SimNetwork::SimNetwork(int endpoints, NetworkOptions options)
    : endpoints_(endpoints),
      options_(options),
      rng_(options.seed),
      alive_(static_cast<std::size_t>(endpoints), false),
      died_at_(static_cast<std::size_t>(endpoints), Time::max()),
      history_(static_cast<std::size_t>(endpoints) * kTopics),
      channel_(static_cast<std::size_t>(endpoints) * kTopics * static_cast<std::size_t>(endpoints),
               Time::min()),
      discovered_(options.discovery > Duration(0)
                      ? static_cast<std::size_t>(endpoints) * static_cast<std::size_t>(endpoints)
                      : 0,
                  Time::min()) {}

Time SimNetwork::rounded(Time t) const {
  const auto grain = options_.grain.count();
  if (grain <= 1) return t;
  const auto us = t.time_since_epoch().count();
  return Time(Duration((us + grain - 1) / grain * grain));
}

Time& SimNetwork::channelClock(Endpoint from, std::size_t topic, Endpoint to) {
  const auto n = static_cast<std::size_t>(endpoints_);
  return channel_[(static_cast<std::size_t>(from) * kTopics + topic) * n +
                  static_cast<std::size_t>(to)];
}

std::uint64_t SimNetwork::keyOf(const agent::Message& m) const {
  // Keys within one writer's topic (the history is per writer): DDS keys less the writer's id.
  if (const auto* c = std::get_if<agent::ControlMsg>(&m))
    return static_cast<std::uint64_t>(c->command);
  if (const auto* k = std::get_if<MarketMessage>(&m))
    return static_cast<std::uint64_t>(k->task) * 8 + static_cast<std::uint64_t>(k->kind);
  if (const auto* o = std::get_if<agent::ObservationMsg>(&m)) return o->seq;
  return 0;  // one instance per robot: its own
}

void SimNetwork::join(Endpoint e, Time now) {
  alive_[static_cast<std::size_t>(e)] = true;
  if (!discovered_.empty()) {
    std::uniform_int_distribution<std::int64_t> after(0, options_.discovery.count());
    for (Endpoint w = 0; w < endpoints_; ++w) {
      if (w == e) continue;
      discoveredAt(w, e) = discoveredAt(e, w) = now + Duration(after(rng_));
    }
  }
  // TRANSIENT_LOCAL: the latest sample of every key of every live writer.
  for (Endpoint w = 0; w < endpoints_; ++w) {
    if (w == e || !alive(w)) continue;
    for (std::size_t topic = 0; topic < kTopics; ++topic) {
      for (const auto& [key, sample] : history_[static_cast<std::size_t>(w) * kTopics + topic]) {
        if (!addressee_ || addressee_(*sample->message).value_or(e) == e) transmit(sample, e, now);
      }
    }
  }
}

void SimNetwork::kill(Endpoint e, Time now) {
  alive_[static_cast<std::size_t>(e)] = false;
  died_at_[static_cast<std::size_t>(e)] = now;
  for (std::size_t topic = 0; topic < kTopics; ++topic)
    history_[static_cast<std::size_t>(e) * kTopics + topic].clear();
  for (Endpoint r = 0; r < endpoints_; ++r) {
    if (r != e && alive(r)) liveliness_[rounded(now + options_.liveliness_lease)].push_back({r, e});
  }
}

void SimNetwork::send(Endpoint from, const agent::Message& m, Time now) {
  if (!alive(from)) return;
  auto sample = std::make_shared<Sample>();
  sample->message = std::make_shared<const agent::Message>(m);
  sample->from = from;
  sample->topic = m.index();
  sample->key = keyOf(m);
  sample->written = now;
  ++stats_.sent;
  ++stats_.sent_by_topic[sample->topic];
  auto& latest = history_[static_cast<std::size_t>(from) * kTopics + sample->topic][sample->key];
  if (latest) latest->superseded_at = now;
  latest = sample;
  const std::optional<Endpoint> only = addressee_ ? addressee_(m) : std::nullopt;
  for (Endpoint to = 0; to < endpoints_; ++to) {
    if (to != from && alive(to) && (!only || *only == to)) transmit(sample, to, now);
  }
}

void SimNetwork::transmit(const std::shared_ptr<Sample>& sample, Endpoint to, Time now) {
  // Every transmission until one gets through: the first now, the repairs a heartbeat apart.
  // Deciding them all at once keeps the channel in order (a later sample waits for a gap).
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  const double loss =
      sender_loss_.empty() ? options_.loss : sender_loss_[static_cast<std::size_t>(sample->from)];
  Time at = now;
  for (;;) {
    ++stats_.transmissions;
    if (!discovered_.empty() && at < discoveredAt(sample->from, to)) {
      ++stats_.undiscovered;
    } else if (link_down_ && link_down_(sample->from, to, at)) {
      ++stats_.cut;
    } else if (loss > 0.0 && coin(rng_) < loss) {
      ++stats_.lost;
    } else {
      break;
    }
    // The reader asks again after the writer's next heartbeat (its phase is random), and the
    // writer answers: a round trip later.
    at += Duration(std::uniform_int_distribution<std::int64_t>(1, options_.repair.count())(rng_)) +
          2 * delay();
  }
  const Duration one_way = delay();
  Time& channel = channelClock(sample->from, sample->topic, to);
  const Time arrival = std::max(rounded(at + one_way), channel);
  channel = arrival;
  queue_[arrival].push_back({sample, to, at});
}

Duration SimNetwork::delay() {
  const auto spread = (options_.max_delay - options_.min_delay).count();
  return options_.min_delay +
         Duration(spread > 0 ? std::uniform_int_distribution<std::int64_t>(0, spread)(rng_) : 0);
}

Time SimNetwork::nextEvent() const {
  Time next = Time::max();
  if (!queue_.empty()) next = queue_.begin()->first;
  if (!liveliness_.empty()) next = std::min(next, liveliness_.begin()->first);
  return next;
}

void SimNetwork::deliverDue(Time now, const Deliver& deliver, const WriterLost& lost) {
  while (!queue_.empty() && queue_.begin()->first <= now) {
    auto node = queue_.extract(queue_.begin());
    const Time at = node.key();
    // Reader by reader (a stable counting sort keeps each channel in order): a reader's view of
    // the fleet stays in the cache while it takes the samples of a whole fleet.
    const std::vector<Transmission>& due = node.mapped();
    std::vector<std::size_t>& start = sort_start_;
    start.assign(static_cast<std::size_t>(endpoints_) + 1, 0);
    for (const Transmission& t : due)
      ++start[static_cast<std::size_t>(t.to) + 1];
    for (std::size_t k = 1; k < start.size(); ++k)
      start[k] += start[k - 1];
    sorted_.resize(due.size());
    for (const Transmission& t : due)
      sorted_[start[static_cast<std::size_t>(t.to)]++] = &t;
    for (const Transmission* transmission : sorted_) {
      const Transmission& t = *transmission;
      const Sample& s = *t.sample;
      if (!alive(t.to)) continue;
      // The writer's history no longer held it when the repair went out, or the writer was
      // dead by then: the reader gets a gap instead.
      if (s.superseded_at <= t.sent_at || died_at_[static_cast<std::size_t>(s.from)] <= t.sent_at) {
        ++stats_.superseded;
        continue;
      }
      ++stats_.deliveries;
      deliver(t.to, *s.message, agent::Sender{writerId(s.from, s.topic), false}, at);
    }
  }
  while (!liveliness_.empty() && liveliness_.begin()->first <= now) {
    auto node = liveliness_.extract(liveliness_.begin());
    for (const auto& [to, dead] : node.mapped()) {
      if (alive(to)) lost(to, writerId(dead, topicOf<agent::StateMsg>()), node.key());
    }
  }
}

}  // namespace mrp::sim
