// The one place where DDS entities and their QoS are made (docs/design.md section 3): a
// participant, and typed writers and subscriptions for mrp's topics (mrp/dds/topics.hpp). Agent,
// coordinator and runner all use it.
#pragma once

#include <atomic>
#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "mrp/dds/fault_transport.hpp"
#include "mrp/dds/topics.hpp"
#include "mrp/network_settings.hpp"

namespace mrp::dds {

struct ParticipantConfig {
  int domain = 0;
  std::string name = "mrp";
  /// Length of one tick: liveliness leases and heartbeats are set to a few ticks.
  int step_ms = 200;
  /// Instances per keyed topic (one per robot; Fast DDS defaults to 10) and the number of
  /// participant ids probed on loopback during discovery.
  int max_robots = 64;
  /// Tasks of the market: its topic keeps one instance per sender, task and message kind.
  int max_tasks = 64;
  /// Observation deltas one robot may write in a run (exploration: twice the map's cells).
  int max_observations = 64;
  /// Participant id, which fixes the UDP ports (7400 + 250 * domain + 10 + 2 * id): processes
  /// started at the same instant could otherwise pick the same id and share ports, and then some
  /// pairs never hear each other. -1: let Fast DDS pick. At most 110 (ports of the next domain).
  int participant_id = -1;
  /// Drop each outgoing RTPS message with this probability (fault injection below DDS
  /// reliability: lost samples are repaired by heartbeats and acknacks, as on a lossy network).
  double loss = 0.0;
  std::uint64_t loss_seed = 1;
  /// The worst loss probability of any robot's messages in the run: leases are lengthened so
  /// that a live robot loses every message of a lease with probability below 1e-5.
  double link_loss = 0.0;
  /// Fault injection: true while nothing may be sent to the participant with this id (a
  /// partition). Called on Fast DDS threads for every outgoing message.
  std::function<bool(int participant_id)> link_down;
  /// Discovery, interfaces and profile of the run (docs/networking.md). On test hosts
  /// (Hosts::Netns) the runner injects loss and partitions in the kernel, and the two fields
  /// above are ignored.
  NetworkSettings network;
};

using Handle = eprosima::fastrtps::rtps::InstanceHandle_t;

/// What participant discovery has seen since the start (Fast DDS threads count, anyone reads).
struct DiscoveryCounts {
  std::atomic<int> servers_heard{0};         // the run's Discovery Servers found
  std::atomic<int> participants_dropped{0};  // remote participants dropped or removed
  std::atomic<int> foreign_participants{0};  // participants of other fleets on the domain
};

/// A writer of one wire type: of its own topic, or of mrp/fleet for the robot-to-robot types
/// (all of a participant's share one DataWriter there).
template <class Msg>
class Writer {
 public:
  Writer() = default;
  explicit Writer(eprosima::fastdds::dds::DataWriter* writer) : writer_(writer) {}
  explicit operator bool() const { return writer_ != nullptr; }
  /// False if Fast DDS refused the sample (its resource limits).
  bool write(const Msg& m) const {
    if constexpr (OnFleetTopic<Msg>) {
      mrp::msg::FleetMessage f = onFleet(m);
      return writer_->write(&f);
    } else {
      return writer_->write(const_cast<Msg*>(&m));
    }
  }
  Handle handle() const { return writer_->get_instance_handle(); }
  /// The DDS entity, for its status (matched readers) in tests and tools.
  eprosima::fastdds::dds::DataWriter* entity() const { return writer_; }

 private:
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

class Participant {
 public:
  /// Throws std::runtime_error if Fast DDS refuses an entity.
  explicit Participant(const ParticipantConfig& config);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  const ParticipantConfig& config() const { return config_; }
  /// How long a writer may stay silent before it counts as lost: a few ticks, more for a
  /// large fleet.
  int livelinessLeaseMs() const;
  const LossCounters& lossCounters() const { return *loss_counters_; }
  /// With server discovery: how many of the run's Discovery Servers this participant has found.
  int discoveryServersHeard() const { return discovery_counts_->servers_heard.load(); }
  /// Remote participants Fast DDS dropped (lease) or removed (left) since the start.
  int participantsDropped() const { return discovery_counts_->participants_dropped.load(); }
  /// Participants on the domain that announced another fleet name (or none): kept apart by
  /// the fleet's partition, but sharing the domain's discovery traffic.
  int foreignParticipants() const { return discovery_counts_->foreign_participants.load(); }

  /// RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 per key, with liveliness and fast heartbeats.
  /// The robot-to-robot types share the participant's one writer of mrp/fleet.
  template <class Msg>
  Writer<Msg> createWriter() {
    if constexpr (OnFleetTopic<Msg>) {
      return Writer<Msg>(fleetWriter());
    } else {
      return Writer<Msg>(createWriter(topic<Msg>(), Topic<Msg>::info));
    }
  }
  /// `market_inbox_of`: a market reader for this robot, which gets the bids and declines
  /// addressed to it only (mrp/dds/market_inbox_filter.hpp).
  template <class Msg>
  eprosima::fastdds::dds::DataReader* createReader(
      eprosima::fastdds::dds::DataReaderListener* listener,
      std::optional<std::uint32_t> market_inbox_of = std::nullopt) {
    return createReader(topic<Msg>(), Topic<Msg>::info, listener, market_inbox_of);
  }
  void deleteReader(eprosima::fastdds::dds::DataReader* reader);

 private:
  /// The topic of a wire type, registered on first use.
  template <class Msg>
  eprosima::fastdds::dds::Topic* topic() {
    return topic(Topic<Msg>::info.name, [] { return new typename Topic<Msg>::Type(); });
  }
  eprosima::fastdds::dds::Topic* topic(
      const char* name, const std::function<eprosima::fastdds::dds::TopicDataType*()>& type);
  eprosima::fastdds::dds::DataWriter* createWriter(eprosima::fastdds::dds::Topic* topic,
                                                   const TopicInfo& info);
  eprosima::fastdds::dds::DataReader* createReader(
      eprosima::fastdds::dds::Topic* topic, const TopicInfo& info,
      eprosima::fastdds::dds::DataReaderListener* listener,
      std::optional<std::uint32_t> market_inbox_of);
  template <class Qos>
  void applyCommonQos(Qos& qos, const TopicInfo& info) const;
  void configureTransport(eprosima::fastdds::dds::DomainParticipantQos& qos);
  eprosima::fastdds::dds::DataWriter* fleetWriter();

  ParticipantConfig config_;
  std::shared_ptr<LossCounters> loss_counters_ = std::make_shared<LossCounters>();
  std::shared_ptr<DiscoveryCounts> discovery_counts_ = std::make_shared<DiscoveryCounts>();
  std::unique_ptr<eprosima::fastdds::dds::DomainParticipantListener> discovery_listener_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex topics_mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::mutex fleet_writer_mutex_;
  eprosima::fastdds::dds::DataWriter* fleet_writer_ = nullptr;  // made on first use
  eprosima::fastdds::dds::ContentFilteredTopic* market_inbox_ = nullptr;
  std::uint32_t market_inbox_of_ = 0;
};

/// Takes every sample of one topic as it arrives and hands valid ones to `on_sample` (on a
/// Fast DDS thread); `on_writer_lost` is told the handle of a writer whose liveliness expired
/// or that went away (its participant left or its lease expired).
enum class WriterLoss { LivelinessLost, Unmatched };

template <class Msg>
class Subscription : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using SampleCallback = std::function<void(const Msg&, const Handle& writer)>;
  using LostCallback = std::function<void(const Handle& writer, WriterLoss why)>;

  Subscription(Participant& participant, SampleCallback on_sample, LostCallback on_writer_lost = {},
               std::optional<std::uint32_t> market_inbox_of = std::nullopt)
      : on_sample_(std::move(on_sample)), on_lost_(std::move(on_writer_lost)) {
    reader_ = participant.createReader<Msg>(this, market_inbox_of);
    participant_ = &participant;
  }
  // The reader goes first: Fast DDS calls its listener until the reader is deleted (writers
  // leaving at the end of a run do call it), and a listener freed before its reader was a
  // use-after-free that hung mrp-run on exit once in 100 soak runs.
  ~Subscription() override {
    if (reader_ == nullptr) return;
    reader_->set_listener(nullptr);
    participant_->deleteReader(reader_);
  }
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;
  /// No more callbacks; the reader stays until this is destroyed.
  void mute() { reader_->set_listener(nullptr); }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    Msg msg;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&msg, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) on_sample_(msg, info.publication_handle);
    }
  }

  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& s) override {
    if (s.not_alive_count_change > 0 && on_lost_)
      on_lost_(s.last_publication_handle, WriterLoss::LivelinessLost);
  }

  // A writer also goes when its participant's lease expires.
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
    if (s.current_count_change < 0 && on_lost_)
      on_lost_(s.last_publication_handle, WriterLoss::Unmatched);
  }

 private:
  SampleCallback on_sample_;
  LostCallback on_lost_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  Participant* participant_ = nullptr;
};

/// What a reader of mrp/fleet hands on: each kind to its own callback (none: not wanted).
struct FleetCallbacks {
  template <class Msg>
  using On = std::function<void(const Msg&, const Handle& writer)>;
  On<mrp::msg::RobotState> state;
  On<mrp::msg::Reservation> reservation;
  On<mrp::msg::DeadReport> dead_report;
  On<mrp::msg::Repair> repair;
  Subscription<mrp::msg::FleetMessage>::LostCallback writer_lost;
};

/// One reader of mrp/fleet for all four kinds. A sample whose key does not say what it holds
/// (another kind, or another robot's id inside) is dropped and counted: a well-formed writer
/// never sends one.
class FleetSubscription {
 public:
  FleetSubscription(Participant& participant, FleetCallbacks callbacks)
      : callbacks_(std::move(callbacks)),
        subscription_(
            participant, [this](const auto& f, const Handle& w) { deliver(f, w); },
            callbacks_.writer_lost) {}
  /// Samples dropped because their key and content disagree.
  std::int64_t mismatched() const { return mismatched_.load(); }
  void mute() { subscription_.mute(); }

 private:
  void deliver(const mrp::msg::FleetMessage& f, const Handle& writer) {
    if (f.body()._d() != f.kind()) {
      ++mismatched_;
      return;
    }
    switch (f.kind()) {
      case mrp::msg::FleetKind::FLEET_STATE:
        return hand(callbacks_.state, f, writer);
      case mrp::msg::FleetKind::FLEET_RESERVATION:
        return hand(callbacks_.reservation, f, writer);
      case mrp::msg::FleetKind::FLEET_DEAD_REPORT:
        return hand(callbacks_.dead_report, f, writer);
      case mrp::msg::FleetKind::FLEET_REPAIR:
        return hand(callbacks_.repair, f, writer);
    }
    ++mismatched_;  // a kind this build does not know
  }
  template <class Msg>
  void hand(const FleetCallbacks::On<Msg>& on, const mrp::msg::FleetMessage& f,
            const Handle& writer) {
    const Msg& m = FleetKind<Msg>::get(f.body());
    if (FleetKind<Msg>::robot(m) != f.robot_id()) {
      ++mismatched_;
      return;
    }
    if (on) on(m, writer);
  }

  FleetCallbacks callbacks_;
  std::atomic<std::int64_t> mismatched_{0};
  Subscription<mrp::msg::FleetMessage> subscription_;
};

}  // namespace mrp::dds
