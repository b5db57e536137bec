#include "mrp/dds/participant.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <algorithm>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <mutex>
#include <random>
#include <stdexcept>

#include "ControlPubSubTypes.h"
#include "CoordinationPubSubTypes.h"
#include "DeadReportPubSubTypes.h"
#include "MarketPubSubTypes.h"
#include "ReservationPubSubTypes.h"
#include "RobotStatePubSubTypes.h"
#include "mrp/agent/leases.hpp"
#include "mrp/dds/market_inbox_filter.hpp"

namespace mrp::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

namespace {

Duration_t millis(int ms) {
  return Duration_t(ms / 1000, static_cast<std::uint32_t>(ms % 1000) * 1000000u);
}

// The kernel's default 208 KiB socket buffer overflows when a fleet of 100 starts: a third of
// all datagrams were dropped there (RcvbufErrors in /proc/net/snmp), and each drop costs a
// repair. Linux caps the request at net.core.rmem_max / wmem_max (docs/benchmarks.md).
constexpr std::uint32_t kSocketBufferBytes = 4u << 20;

template <class T>
T* check(T* entity, const std::string& what) {
  if (entity == nullptr) throw std::runtime_error("Fast DDS could not create " + what);
  return entity;
}

}  // namespace

Participant::Participant(const ParticipantConfig& config) : config_(config) {
  // Our own samples must not come back synchronously inside write(): callers hold their locks
  // while publishing, so same-process delivery goes through the transport like any other.
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  qos.name(config.name);
  if (config.participant_id >= 0) qos.wire_protocol().participant_id = config.participant_id;
  // Kills are detected on the state topic's liveliness, not on this participant lease, so its
  // announcements can be rare (mrp/agent/leases.hpp).
  const agent::DiscoveryTiming timing =
      agent::discoveryTiming(config.step_ms, config.max_robots, config.link_loss);
  qos.wire_protocol().builtin.discovery_config.leaseDuration =
      millis(static_cast<int>(timing.lease.count()));
  qos.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod =
      millis(static_cast<int>(timing.announce_period.count()));
  // UDP on loopback only: no traffic leaves the host, no shared-memory files are left behind
  // by killed processes, and injected loss hits a real transport. Discovery is unicast to the
  // well-known ports of every participant id on 127.0.0.1 (loopback has no multicast).
  qos.transport().use_builtin_transports = false;
  const auto on_loopback = [&](eprosima::fastdds::rtps::SocketTransportDescriptor& transport) {
    transport.interfaceWhiteList = {"127.0.0.1"};
    transport.receiveBufferSize = kSocketBufferBytes;
    transport.sendBufferSize = kSocketBufferBytes;
    transport.maxInitialPeersRange = static_cast<std::uint32_t>(config.max_robots);
  };
  if (config.loss > 0.0 || config.link_down) {
    // Fast DDS's test transport drops whole RTPS messages before they reach the socket, so
    // reliability has to repair them. (Its dropDataMessagesPercentage stalls reliable
    // delivery; a random messages_filter_ does not.)
    auto lossy = std::make_shared<eprosima::fastdds::rtps::test_UDPv4TransportDescriptor>();
    on_loopback(*lossy);
    auto rng = std::make_shared<std::pair<std::mutex, std::mt19937_64>>();
    rng->second.seed(config.loss_seed);
    const double p = config.loss;
    auto counters = loss_counters_;
    lossy->messages_filter_ = [rng, p, counters](eprosima::fastrtps::rtps::CDRMessage_t&) {
      ++counters->sent;
      if (p <= 0.0) return false;
      std::lock_guard lock(rng->first);
      const bool drop = std::uniform_real_distribution<double>(0.0, 1.0)(rng->second) < p;
      if (drop) ++counters->dropped;
      return drop;
    };
    if (config.link_down) {
      // Unicast ports say whose a destination is: PB + DG * domain + {d1, d3} + PG * id.
      const auto& ports = qos.wire_protocol().port;
      const std::uint32_t base =
          ports.portBase + ports.domainIDGain * config.domain + ports.offsetd1;
      const std::uint32_t gain = ports.participantIDGain;
      lossy->locator_filter_ = [base, gain, counters, down = config.link_down](
                                   const eprosima::fastdds::rtps::Locator& to) {
        if (to.port < base) return false;
        const bool drop = down(static_cast<int>((to.port - base) / gain));
        if (drop) ++counters->partitioned;
        return drop;
      };
    }
    qos.transport().user_transports.push_back(lossy);
  } else {
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    on_loopback(*udp);
    qos.transport().user_transports.push_back(udp);
  }
  // One initial peer per participant id, with its metatraffic port spelled out (RTPS port
  // mapping: PB + DG * domain + d1 + PG * id). A port-less peer relies on the transport's
  // maxInitialPeersRange, which Fast DDS's test transport ignores (it keeps the default 4), so
  // under injected loss robots with ids above 3 never announced themselves to each other.
  const auto& ports = qos.wire_protocol().port;
  for (int id = 0; id < config.max_robots; ++id) {
    eprosima::fastrtps::rtps::Locator_t peer;
    eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
    peer.port = ports.portBase + ports.domainIDGain * static_cast<std::uint32_t>(config.domain) +
                ports.offsetd1 + ports.participantIDGain * static_cast<std::uint32_t>(id);
    qos.wire_protocol().builtin.initialPeersList.push_back(peer);
  }
  participant_ =
      check(fdds::DomainParticipantFactory::get_instance()->create_participant(config.domain, qos),
            "a participant on domain " + std::to_string(config.domain));
  const auto make_topic = [&](fdds::TopicDataType* type, const char* name) {
    fdds::TypeSupport support(type);
    if (support.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error(std::string("Fast DDS could not register type for ") + name);
    }
    return check(participant_->create_topic(name, support.get_type_name(), fdds::TOPIC_QOS_DEFAULT),
                 std::string("topic ") + name);
  };
  reservations_ = make_topic(new mrp::msg::ReservationPubSubType(), kReservationTopic);
  states_ = make_topic(new mrp::msg::RobotStatePubSubType(), kStateTopic);
  control_ = make_topic(new mrp::msg::ControlPubSubType(), kControlTopic);
  plan_requests_ = make_topic(new mrp::msg::PlanRequestPubSubType(), kPlanRequestTopic);
  coordinated_plans_ = make_topic(new mrp::msg::CoordinatedPlanPubSubType(), kCoordinatedPlanTopic);
  market_ = make_topic(new mrp::msg::MarketMessagePubSubType(), kMarketTopic);
  dead_reports_ = make_topic(new mrp::msg::DeadReportPubSubType(), kDeadReportTopic);
  // Our writers filter for the remote readers that ask for it (writer-side filtering).
  static MarketInboxFilterFactory market_inbox_factory;
  if (participant_->register_content_filter_factory(
          kMarketInboxFilterClass, &market_inbox_factory) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("Fast DDS could not register the market inbox filter");
  }
  publisher_ = check(participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT), "a publisher");
  subscriber_ =
      check(participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT), "a subscriber");
}

Participant::~Participant() {
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

fdds::LivelinessQosPolicyKind Participant::livelinessKind(const std::string& topic_name) {
  // Robots write their state every tick, so each state writer asserts its own liveliness.
  // AUTOMATIC liveliness is not usable for this in Fast DDS 2.9: any live writer of the same
  // kind keeps every remote writer alive (eProsima/Fast-DDS#4373, fixed in 2.10.4 and 2.13), so
  // a killed robot would never be reported.
  return topic_name == kStateTopic ? fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS
                                   : fdds::AUTOMATIC_LIVELINESS_QOS;
}

int Participant::livelinessLeaseMs() const {
  return static_cast<int>(
      agent::livelinessLease(config_.step_ms, config_.max_robots, config_.link_loss).count());
}

fdds::Topic* Participant::topic(const std::string& name) const {
  if (name == kReservationTopic) return reservations_;
  if (name == kStateTopic) return states_;
  if (name == kControlTopic) return control_;
  if (name == kPlanRequestTopic) return plan_requests_;
  if (name == kCoordinatedPlanTopic) return coordinated_plans_;
  if (name == kMarketTopic) return market_;
  if (name == kDeadReportTopic) return dead_reports_;
  throw std::invalid_argument("unknown topic " + name);
}

template <class Qos>
void Participant::applyCommonQos(Qos& qos, const std::string& topic_name) const {
  // Every mrp topic keeps the latest sample per robot, reliably, for late joiners too.
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 1;
  qos.resource_limits().max_instances = config_.max_robots;
  qos.resource_limits().max_samples_per_instance = 1;
  qos.resource_limits().max_samples = config_.max_robots;
  if (topic_name == kMarketTopic) {
    // One instance per sender, task and message kind (mrp/market's key).
    const int instances = config_.max_robots * std::max(1, config_.max_tasks) * 5;
    qos.resource_limits().max_instances = instances;
    qos.resource_limits().max_samples = instances;
  }
  qos.liveliness().kind = livelinessKind(topic_name);
  // Only the state topic's liveliness is watched. A finite lease on the others would make every
  // participant announce AUTOMATIC liveliness to every other one several times a lease: at
  // N = 100 that was some 30000 datagrams a second for nothing.
  qos.liveliness().lease_duration =
      topic_name == kStateTopic ? millis(livelinessLeaseMs()) : eprosima::fastrtps::c_TimeInfinite;
}

fdds::DataWriter* Participant::createWriter(const std::string& topic_name) {
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  applyCommonQos(qos, topic_name);
  // The default 3 s heartbeat would make a lost sample wait 3 s for its repair; one tick keeps
  // repairs within a tick without flooding a large fleet with heartbeats.
  qos.reliable_writer_qos().times.heartbeatPeriod = millis(std::max(50, config_.step_ms));
  qos.liveliness().announcement_period = topic_name == kStateTopic
                                             ? millis(livelinessLeaseMs() / 4)
                                             : eprosima::fastrtps::c_TimeInfinite;
  if (topic_name == kMarketTopic) {
    // Every robot's market reader has a filter (Fast DDS evaluates at most 32 by default).
    qos.writer_resource_limits().reader_filters_allocation =
        eprosima::fastrtps::ResourceLimitedContainerConfig(
            0, static_cast<std::size_t>(config_.max_robots) + 1, 1);
  }
  return check(publisher_->create_datawriter(topic(topic_name), qos), "a writer on " + topic_name);
}

fdds::DataReader* Participant::createReader(const std::string& topic_name,
                                            fdds::DataReaderListener* listener,
                                            std::optional<std::uint32_t> market_inbox_of) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  applyCommonQos(qos, topic_name);
  // Room for samples that arrive while an earlier one is being repaired: a reliable reader
  // holds them until the gap is filled, and with one slot per robot it stalls under loss.
  qos.resource_limits().max_samples_per_instance = 8;
  qos.resource_limits().max_samples = 8 * qos.resource_limits().max_instances;
  fdds::StatusMask mask = fdds::StatusMask::data_available();
  mask << fdds::StatusMask::liveliness_changed() << fdds::StatusMask::subscription_matched();
  fdds::TopicDescription* description = topic(topic_name);
  if (market_inbox_of) {
    if (topic_name != kMarketTopic) throw std::invalid_argument("an inbox is for the market only");
    if (market_inbox_ != nullptr && market_inbox_of_ != *market_inbox_of)
      throw std::invalid_argument("a participant has one market inbox, of one robot");
    if (market_inbox_ == nullptr) {
      market_inbox_of_ = *market_inbox_of;
      market_inbox_ =
          check(participant_->create_contentfilteredtopic(
                    std::string(kMarketTopic) + "/inbox", market_, kMarketInboxExpression,
                    {std::to_string(*market_inbox_of)}, kMarketInboxFilterClass),
                "the market inbox filter");
    }
    description = market_inbox_;
  }
  return check(subscriber_->create_datareader(description, qos, listener, mask),
               "a reader on " + topic_name);
}

void Participant::deleteReader(fdds::DataReader* reader) {
  subscriber_->delete_datareader(reader);
}

}  // namespace mrp::dds
