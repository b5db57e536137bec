#include "mrp/dds/participant.hpp"

#include <fastrtps/utils/IPLocator.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <algorithm>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <stdexcept>

#include "mrp/agent/leases.hpp"
#include "mrp/dds/market_inbox_filter.hpp"
#include "mrp/input_error.hpp"

namespace mrp::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

namespace {

Duration_t millis(int ms) {
  return Duration_t(ms / 1000, static_cast<std::uint32_t>(ms % 1000) * 1000000u);
}

template <class T>
T* check(T* entity, const std::string& what) {
  if (entity == nullptr) throw std::runtime_error("Fast DDS could not create " + what);
  return entity;
}

}  // namespace

Participant::Participant(const ParticipantConfig& config) : config_(config) {
  // Fast DDS 2.9 makes every participant with simple discovery a client of the servers this
  // variable names (as ROS 2 sets up its shells). Ours find each other by unicast on loopback:
  // as clients they would wait for a server, and the run would time out without saying why.
  if (const char* servers = std::getenv("ROS_DISCOVERY_SERVER"); servers != nullptr && *servers)
    throw InputError(std::string("ROS_DISCOVERY_SERVER is set to '") + servers +
                     "': mrp does not use a Fast DDS Discovery Server; unset it to run");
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
  TransportFaults faults;
  faults.loss = config.loss;
  faults.seed = config.loss_seed;
  faults.link_down = config.link_down;
  {
    // Unicast ports say whose a destination is: PB + DG * domain + {d1, d3} + PG * id.
    const auto& ports = qos.wire_protocol().port;
    faults.first_unicast_port =
        ports.portBase + ports.domainIDGain * config.domain + ports.offsetd1;
    faults.port_gain = ports.participantIDGain;
  }
  qos.transport().user_transports.push_back(
      loopbackTransport(faults, config.max_robots, loss_counters_));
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

int Participant::livelinessLeaseMs() const {
  return static_cast<int>(
      agent::livelinessLease(config_.step_ms, config_.max_robots, config_.link_loss).count());
}

fdds::Topic* Participant::topic(const char* name,
                                const std::function<fdds::TopicDataType*()>& type) {
  std::lock_guard lock(topics_mutex_);
  if (const auto it = topics_.find(name); it != topics_.end()) return it->second;
  fdds::TypeSupport support(type());
  if (support.register_type(participant_) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error(std::string("Fast DDS could not register type for ") + name);
  fdds::Topic* topic =
      check(participant_->create_topic(name, support.get_type_name(), fdds::TOPIC_QOS_DEFAULT),
            std::string("topic ") + name);
  topics_[name] = topic;
  return topic;
}

template <class Qos>
void Participant::applyCommonQos(Qos& qos, const TopicInfo& info) const {
  // Every mrp topic keeps the latest sample per robot, reliably, for late joiners too.
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 1;
  qos.resource_limits().max_instances = config_.max_robots;
  qos.resource_limits().max_samples_per_instance = 1;
  qos.resource_limits().max_samples = config_.max_robots;
  if (info.per_task) {
    // One instance per sender, task and message kind (mrp/market's key).
    const int instances = config_.max_robots * std::max(1, config_.max_tasks) * 5;
    qos.resource_limits().max_instances = instances;
    qos.resource_limits().max_samples = instances;
  }
  if (info.per_sequence) {
    const int instances = config_.max_robots * std::max(1, config_.max_observations);
    qos.resource_limits().max_instances = instances;
    qos.resource_limits().max_samples = instances;
  }
  // Robots write their state every tick, so each state writer asserts its own liveliness.
  // AUTOMATIC liveliness is not usable for this in Fast DDS 2.9: any live writer of the same
  // kind keeps every remote writer alive (eProsima/Fast-DDS#4373, fixed in 2.10.4 and 2.13), so
  // a killed robot would never be reported. Only the state topic's liveliness is watched: a
  // finite lease on the others would make every participant announce AUTOMATIC liveliness to
  // every other one several times a lease (at N = 100, some 30000 datagrams a second).
  qos.liveliness().kind =
      info.watch_liveliness ? fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS : fdds::AUTOMATIC_LIVELINESS_QOS;
  qos.liveliness().lease_duration =
      info.watch_liveliness ? millis(livelinessLeaseMs()) : eprosima::fastrtps::c_TimeInfinite;
}

fdds::DataWriter* Participant::createWriter(fdds::Topic* topic, const TopicInfo& info) {
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  applyCommonQos(qos, info);
  // The default 3 s heartbeat would make a lost sample wait 3 s for its repair; one tick keeps
  // repairs within a tick without flooding a large fleet with heartbeats.
  qos.reliable_writer_qos().times.heartbeatPeriod = millis(std::max(50, config_.step_ms));
  qos.liveliness().announcement_period =
      info.watch_liveliness ? millis(livelinessLeaseMs() / 4) : eprosima::fastrtps::c_TimeInfinite;
  if (info.per_task) {
    // Every robot's market reader has a filter (Fast DDS evaluates at most 32 by default).
    qos.writer_resource_limits().reader_filters_allocation =
        eprosima::fastrtps::ResourceLimitedContainerConfig(
            0, static_cast<std::size_t>(config_.max_robots) + 1, 1);
  }
  return check(publisher_->create_datawriter(topic, qos), std::string("a writer on ") + info.name);
}

fdds::DataReader* Participant::createReader(fdds::Topic* topic, const TopicInfo& info,
                                            fdds::DataReaderListener* listener,
                                            std::optional<std::uint32_t> market_inbox_of) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  applyCommonQos(qos, info);
  // Room for samples that arrive while an earlier one is being repaired: a reliable reader
  // holds them until the gap is filled, and with one slot per robot it stalls under loss.
  qos.resource_limits().max_samples_per_instance = 8;
  qos.resource_limits().max_samples = 8 * qos.resource_limits().max_instances;
  fdds::StatusMask mask = fdds::StatusMask::data_available();
  mask << fdds::StatusMask::liveliness_changed() << fdds::StatusMask::subscription_matched();
  fdds::TopicDescription* description = topic;
  if (market_inbox_of) {
    if (!info.per_task) throw std::invalid_argument("an inbox is for the market only");
    if (market_inbox_ != nullptr && market_inbox_of_ != *market_inbox_of)
      throw std::invalid_argument("a participant has one market inbox, of one robot");
    if (market_inbox_ == nullptr) {
      market_inbox_of_ = *market_inbox_of;
      market_inbox_ = check(participant_->create_contentfilteredtopic(
                                std::string(info.name) + "/inbox", topic, kMarketInboxExpression,
                                {std::to_string(*market_inbox_of)}, kMarketInboxFilterClass),
                            "the market inbox filter");
    }
    description = market_inbox_;
  }
  return check(subscriber_->create_datareader(description, qos, listener, mask),
               std::string("a reader on ") + info.name);
}

void Participant::deleteReader(fdds::DataReader* reader) {
  subscriber_->delete_datareader(reader);
}

}  // namespace mrp::dds
