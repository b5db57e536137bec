#include "mrp/dds/participant.hpp"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <algorithm>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <filesystem>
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

/// Loads the run's XML profile and the one FASTRTPS_DEFAULT_PROFILES_FILE names (Fast DDS
/// would skip a broken file with a log line only); their default profiles become the base QoS.
void loadProfiles(const NetworkSettings& network) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const auto load = [&](const std::string& file, const std::string& from) {
    if (!std::filesystem::is_regular_file(file))
      throw InputError(file + " (" + from + "): no such Fast DDS XML profile");
    if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK)
      throw InputError(file + " (" + from + "): not a valid Fast DDS XML profile");
  };
  if (const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE"); env != nullptr && *env)
    load(env, "FASTRTPS_DEFAULT_PROFILES_FILE");
  if (!network.profile.empty()) load(network.profile.string(), "the run's profile");
  if (factory->load_profiles() != ReturnCode_t::RETCODE_OK)
    throw InputError("Fast DDS could not load its XML profiles");
}

eprosima::fastrtps::rtps::Locator_t ipv4Locator(const std::string& ip, std::uint32_t port) {
  eprosima::fastrtps::rtps::Locator_t locator;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(locator, ip);
  locator.port = port;
  return locator;
}

/// Every client of a Discovery Server must know each server's GUID prefix: the default one
/// of `fastdds discovery -i ID` for the i-th server.
void addDiscoveryServers(fdds::DomainParticipantQos& qos, const std::vector<std::string>& servers) {
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
  for (std::size_t id = 0; id < servers.size(); ++id) {
    if (servers[id].empty()) continue;
    const auto colon = servers[id].find(':');
    eprosima::fastrtps::rtps::RemoteServerAttributes server;
    eprosima::fastdds::rtps::get_server_client_default_guidPrefix(static_cast<int>(id),
                                                                  server.guidPrefix);
    server.metatrafficUnicastLocatorList.push_back(
        ipv4Locator(servers[id].substr(0, colon),
                    static_cast<std::uint32_t>(std::stoi(servers[id].substr(colon + 1)))));
    discovery.m_DiscoveryServers.push_back(server);
  }
}

/// What a participant announces of its fleet (user data), and the partition its endpoints use.
std::vector<eprosima::fastrtps::rtps::octet> fleetUserData(const std::string& fleet_name) {
  const std::string text = "mrp-fleet=" + fleet_name;
  return {text.begin(), text.end()};
}
std::string fleetPartition(const std::string& fleet_name) {
  return "mrp-fleet/" + fleet_name;
}

/// Counts the Discovery Servers found, by their GUID prefixes, the remote participants dropped
/// (a lease that ran out) or removed (a participant that left), and those of other fleets.
class ParticipantWatch : public fdds::DomainParticipantListener {
 public:
  ParticipantWatch(std::size_t servers, std::vector<eprosima::fastrtps::rtps::octet> user_data,
                   std::shared_ptr<DiscoveryCounts> counts)
      : user_data_(std::move(user_data)), counts_(std::move(counts)) {
    for (std::size_t id = 0; id < servers; ++id) {
      eprosima::fastrtps::rtps::GuidPrefix_t prefix;
      eprosima::fastdds::rtps::get_server_client_default_guidPrefix(static_cast<int>(id), prefix);
      prefixes_.push_back(prefix);
    }
  }
  void on_participant_discovery(
      fdds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    if (info.status == Status::DROPPED_PARTICIPANT || info.status == Status::REMOVED_PARTICIPANT)
      ++counts_->participants_dropped;
    if (info.status != Status::DISCOVERED_PARTICIPANT) return;
    const auto& prefix = info.info.m_guid.guidPrefix;
    if (std::find(prefixes_.begin(), prefixes_.end(), prefix) != prefixes_.end()) {
      ++counts_->servers_heard;
    } else if (info.info.m_userData.data_vec() != user_data_) {
      ++counts_->foreign_participants;
    }
  }

 private:
  std::vector<eprosima::fastrtps::rtps::GuidPrefix_t> prefixes_;
  std::vector<eprosima::fastrtps::rtps::octet> user_data_;
  std::shared_ptr<DiscoveryCounts> counts_;
};

}  // namespace

Participant::Participant(const ParticipantConfig& config) : config_(config) {
  const NetworkSettings& network = config.network;
  // Fast DDS 2.9 turns every participant with simple discovery into a client of the servers
  // this variable names (ROS 2 shells set it). The run's settings already decided whether to
  // use them (mrp::resolveNetwork): a second opinion inside Fast DDS would override ours.
  ::unsetenv("ROS_DISCOVERY_SERVER");
  loadProfiles(network);
  // Our own samples must not come back synchronously inside write(): callers hold their locks
  // while publishing, so same-process delivery goes through the transport like any other.
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name(config.name);
  if (config.participant_id >= 0) qos.wire_protocol().participant_id = config.participant_id;
  // Kills are detected on the state topic's liveliness, so the participant lease is infinite
  // and its announcements rare: a partition never drops a participant (mrp/agent/leases.hpp).
  qos.wire_protocol().builtin.discovery_config.leaseDuration = eprosima::fastrtps::c_TimeInfinite;
  qos.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod =
      millis(static_cast<int>(agent::announcePeriod(config.step_ms, config.max_robots).count()));
  if (network.discovery != Discovery::Profile) configureTransport(qos);
  qos.user_data().data_vec(fleetUserData(network.fleet_name));
  discovery_listener_ = std::make_unique<ParticipantWatch>(
      network.discovery == Discovery::Server ? network.servers.size() : 0,
      qos.user_data().data_vec(), discovery_counts_);
  participant_ = check(
      factory->create_participant(config.domain, qos, discovery_listener_.get(),
                                  fdds::StatusMask::none()),
      "a participant on domain " + std::to_string(config.domain) + " (" + network.describe() + ")");
  // Our writers filter for the remote readers that ask for it (writer-side filtering).
  static MarketInboxFilterFactory market_inbox_factory;
  if (participant_->register_content_filter_factory(
          kMarketInboxFilterClass, &market_inbox_factory) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("Fast DDS could not register the market inbox filter");
  }
  // Other fleets on the domain are not matched: every endpoint is in the fleet's partition,
  // unless an XML profile chose the partitions itself.
  const auto inFleet = [&](auto qos) {
    if (qos.partition().size() == 0)
      qos.partition().push_back(fleetPartition(network.fleet_name).c_str());
    return qos;
  };
  const fdds::PublisherQos publisher_qos = inFleet(participant_->get_default_publisher_qos());
  const fdds::SubscriberQos subscriber_qos = inFleet(participant_->get_default_subscriber_qos());
  publisher_ = check(participant_->create_publisher(publisher_qos), "a publisher");
  subscriber_ = check(participant_->create_subscriber(subscriber_qos), "a subscriber");
}

void Participant::configureTransport(fdds::DomainParticipantQos& qos) {
  const NetworkSettings& network = config_.network;
  // UDP only: no shared-memory files are left behind by killed processes, processes in
  // separate network namespaces of one machine cannot bypass their links through /dev/shm,
  // and injected loss hits a real transport. On test hosts the runner injects faults in the
  // kernel instead (docs/networking.md).
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.clear();
  TransportFaults faults;
  if (network.hosts == Hosts::One) {
    faults.loss = config_.loss;
    faults.seed = config_.loss_seed;
    faults.link_down = config_.link_down;
  }
  // Unicast ports say whose a destination is: PB + DG * domain + {d1, d3} + PG * id.
  const auto& ports = qos.wire_protocol().port;
  const std::uint32_t first_port =
      ports.portBase + ports.domainIDGain * static_cast<std::uint32_t>(config_.domain);
  faults.first_unicast_port = first_port + ports.offsetd1;
  faults.port_gain = ports.participantIDGain;
  const bool loopback = network.discovery == Discovery::Loopback;
  qos.transport().user_transports.push_back(
      udpTransport(faults, loopback ? std::vector<std::string>{"127.0.0.1"} : network.interfaces,
                   config_.max_robots, loss_counters_));
  auto& builtin = qos.wire_protocol().builtin;
  builtin.initialPeersList.clear();
  builtin.discovery_config.m_DiscoveryServers.clear();
  builtin.discovery_config.discoveryProtocol =
      eprosima::fastrtps::rtps::DiscoveryProtocol_t::SIMPLE;
  // One initial peer per participant id and host, with its metatraffic port spelled out (RTPS
  // port mapping: PB + DG * domain + d1 + PG * id). A port-less peer relies on the transport's
  // maxInitialPeersRange, which Fast DDS's test transport ignores (it keeps the default 4), so
  // under injected loss robots with ids above 3 never announced themselves to each other.
  // Loopback has no multicast; without initial peers Fast DDS announces by multicast.
  std::vector<std::string> hosts = network.peers;
  if (loopback) hosts = {"127.0.0.1"};
  if (network.discovery == Discovery::Loopback || network.discovery == Discovery::Peers) {
    for (const std::string& host : hosts) {
      for (int id = 0; id < config_.max_robots; ++id)
        builtin.initialPeersList.push_back(
            ipv4Locator(host, first_port + ports.offsetd1 +
                                  ports.participantIDGain * static_cast<std::uint32_t>(id)));
    }
  }
  if (network.discovery == Discovery::Server) addDiscoveryServers(qos, network.servers);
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
  fdds::Topic* topic = check(participant_->create_topic(name, support.get_type_name(),
                                                        participant_->get_default_topic_qos()),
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
  if (info.per_kind) {
    const int instances = config_.max_robots * 4;  // mrp::msg::FleetKind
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
  fdds::DataWriterQos qos = publisher_->get_default_datawriter_qos();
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
  fdds::DataReaderQos qos = subscriber_->get_default_datareader_qos();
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

fdds::DataWriter* Participant::fleetWriter() {
  std::lock_guard lock(fleet_writer_mutex_);
  if (fleet_writer_ == nullptr)
    fleet_writer_ =
        createWriter(topic<mrp::msg::FleetMessage>(), Topic<mrp::msg::FleetMessage>::info);
  return fleet_writer_;
}

void Participant::deleteReader(fdds::DataReader* reader) {
  subscriber_->delete_datareader(reader);
}

}  // namespace mrp::dds
