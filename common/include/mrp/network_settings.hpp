// How the processes of a run find each other and which links they use (docs/networking.md):
// discovery by unicast on loopback (one host, the default), by multicast on a LAN, by a list of
// unicast peers, or through Fast DDS Discovery Servers; which interfaces; a Fast DDS XML
// profile; and whether every process has a network namespace of its own (test hosts).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mrp {

enum class Discovery {
  Loopback,   // unicast to every participant id's port on 127.0.0.1; nothing leaves the host
  Multicast,  // the RTPS default on a LAN: announcements to 239.255.0.1
  Peers,      // unicast announcements to the listed hosts (networks without multicast)
  Server,     // clients of Fast DDS Discovery Servers (fastdds discovery, ROS_DISCOVERY_SERVER)
  Profile,    // transports and discovery exactly as the XML profile sets them
};

/// "loopback", "multicast", "peers", "server", "profile".
const char* discoveryName(Discovery d);
/// Throws InputError naming `what` for an unknown name.
Discovery parseDiscovery(const std::string& name, const std::string& what);

/// Where the processes run: all on this host, or each in a network namespace of its own on one
/// virtual LAN that mrp-run makes (a bridge and veth pairs; root only).
enum class Hosts { One, Netns };
const char* hostsName(Hosts h);
Hosts parseHosts(const std::string& name, const std::string& what);

/// The default port of a Discovery Server (fastdds discovery, ROS_DISCOVERY_SERVER).
inline constexpr int kDiscoveryServerPort = 11811;

/// The fleet name of processes started by hand without one (mrp-run names each run it launches).
inline constexpr const char* kDefaultFleetName = "mrp";

/// What a scenario's `network` section or a command line says; unset fields say nothing.
struct NetworkSpec {
  std::optional<Discovery> discovery;
  std::vector<std::string> interfaces;  // IPv4 addresses
  std::vector<std::string> peers;       // IPv4 addresses
  std::vector<std::string> servers;     // "IP:PORT", the i-th is server id i
  std::filesystem::path profile;        // absolute once read
  std::optional<Hosts> hosts;
  std::string fleet_name;  // "": unset
};

/// The network of a run, as every process of it uses it.
struct NetworkSettings {
  Discovery discovery = Discovery::Loopback;
  std::vector<std::string> interfaces;  // empty: every interface (loopback mode: 127.0.0.1)
  std::vector<std::string> peers;
  std::vector<std::string> servers;  // "IP:PORT"; "" skips a server id (ROS_DISCOVERY_SERVER)
  /// "ROS_DISCOVERY_SERVER" when the servers came from that variable.
  std::string servers_from;
  std::filesystem::path profile;  // "": none (Fast DDS still loads FASTRTPS_DEFAULT_PROFILES_FILE)
  Hosts hosts = Hosts::One;
  /// The fleet's own DDS partition and participant user data: runs of other fleets on the same
  /// domain and network are neither matched nor mixed up with this one, only counted.
  std::string fleet_name = kDefaultFleetName;
  bool operator==(const NetworkSettings&) const = default;

  /// One line for the progress line and logs, e.g. "multicast on 10.0.0.5" or
  /// "Discovery Server 127.0.0.1:11811 (from ROS_DISCOVERY_SERVER)".
  std::string describe() const;
  /// The servers given, "IP:PORT, IP:PORT" (skipped ids left out).
  std::string serverList() const;
  /// The id of the first server given (an empty entry skips an id).
  std::size_t firstServerId() const;
};

/// Throws InputError naming `what` unless `text` is a dotted IPv4 address.
void checkIPv4(const std::string& text, const std::string& what);
/// Throws InputError naming `what` unless `name` is 1 to 63 letters, digits, '.', '_' or '-'.
void checkFleetName(const std::string& name, const std::string& what);
/// "IP[:PORT]" -> "IP:PORT" (port 11811 if none); throws InputError naming `what`.
std::string serverAddress(const std::string& text, const std::string& what);
/// The servers a ROS_DISCOVERY_SERVER value names: "IP[:PORT];IP[:PORT];..." where the i-th
/// entry is server id i and an empty entry skips an id. Throws InputError.
std::vector<std::string> parseDiscoveryServers(const std::string& text);

/// Where the processes run: the command line's choice over the scenario's, else one host.
Hosts hostsOf(const NetworkSpec& scenario, const NetworkSpec& command_line);

/// The run's network: the command line over the scenario; without a discovery choice from
/// either, ROS_DISCOVERY_SERVER's servers (`ros_discovery_server`, may be null), else multicast
/// between namespace hosts, else loopback; the fleet name "mrp" unless one is given. Throws
/// InputError for choices that do not fit.
NetworkSettings resolveNetwork(const NetworkSpec& scenario, const NetworkSpec& command_line,
                               const char* ros_discovery_server);

}  // namespace mrp
