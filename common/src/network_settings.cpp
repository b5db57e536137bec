#include "mrp/network_settings.hpp"

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>
#include <charconv>

#include "mrp/input_error.hpp"

namespace mrp {

namespace {

constexpr const char* kDiscoveryNames[] = {"loopback", "multicast", "peers", "server", "profile"};
constexpr const char* kHostsNames[] = {"one", "netns"};

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) {
    if (item.empty()) continue;
    out += (out.empty() ? "" : ", ") + item;
  }
  return out;
}

/// "WHAT: " before a message, nothing when the caller adds its own place (a scenario key).
std::string lead(const std::string& what) {
  return what.empty() ? "" : what + ": ";
}

}  // namespace

const char* discoveryName(Discovery d) {
  return kDiscoveryNames[static_cast<int>(d)];
}

Discovery parseDiscovery(const std::string& name, const std::string& what) {
  for (int i = 0; i < 5; ++i) {
    if (name == kDiscoveryNames[i]) return static_cast<Discovery>(i);
  }
  throw InputError(lead(what) + "unknown discovery '" + name +
                   "' (expected loopback, multicast, peers, server or profile)");
}

const char* hostsName(Hosts h) {
  return kHostsNames[static_cast<int>(h)];
}

Hosts parseHosts(const std::string& name, const std::string& what) {
  if (name == "one") return Hosts::One;
  if (name == "netns") return Hosts::Netns;
  throw InputError(lead(what) + "unknown hosts '" + name + "' (expected one or netns)");
}

std::string NetworkSettings::describe() const {
  std::string out;
  switch (discovery) {
    case Discovery::Loopback:
      out = "unicast on loopback";
      break;
    case Discovery::Multicast:
      out = "multicast";
      break;
    case Discovery::Peers:
      out = "unicast peers " + joined(peers);
      break;
    case Discovery::Server:
      out = "Discovery Server " + serverList();
      break;
    case Discovery::Profile:
      out = "as the profile sets";
      break;
  }
  if (!servers_from.empty()) out += " (from " + servers_from + ")";
  if (!interfaces.empty()) out += " on " + joined(interfaces);
  if (hosts == Hosts::Netns) out += ", one network namespace per process";
  if (!profile.empty()) out += ", profile " + profile.filename().string();
  return out + ", fleet " + fleet_name;
}

std::string NetworkSettings::serverList() const {
  return joined(servers);
}

std::size_t NetworkSettings::firstServerId() const {
  std::size_t id = 0;
  while (id + 1 < servers.size() && servers[id].empty())
    ++id;
  return id;
}

void checkIPv4(const std::string& text, const std::string& what) {
  in_addr address{};
  if (::inet_pton(AF_INET, text.c_str(), &address) != 1)
    throw InputError(lead(what) + "'" + text + "' is not an IPv4 address (like 10.0.0.5)");
}

void checkFleetName(const std::string& name, const std::string& what) {
  const bool fits =
      !name.empty() && name.size() <= 63 && std::all_of(name.begin(), name.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '-';
      });
  if (!fits)
    throw InputError(lead(what) + "fleet name '" + name +
                     "' must be 1 to 63 letters, digits, '.', '_' or '-'");
}

std::string serverAddress(const std::string& text, const std::string& what) {
  const auto colon = text.find(':');
  const std::string ip = text.substr(0, colon);
  checkIPv4(ip, what);
  int port = kDiscoveryServerPort;
  if (colon != std::string::npos) {
    const std::string digits = text.substr(colon + 1);
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), port);
    if (error != std::errc() || end != digits.data() + digits.size() || port < 1 || port > 65535)
      throw InputError(lead(what) + "'" + text + "' has no port from 1 to 65535 after ':'");
  }
  return ip + ":" + std::to_string(port);
}

std::vector<std::string> parseDiscoveryServers(const std::string& text) {
  std::vector<std::string> servers;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = text.find(';', begin);
    const std::string entry = text.substr(begin, end - begin);
    servers.push_back(entry.empty() ? "" : serverAddress(entry, "ROS_DISCOVERY_SERVER"));
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  while (!servers.empty() && servers.back().empty())
    servers.pop_back();
  if (servers.empty())
    throw InputError("ROS_DISCOVERY_SERVER: '" + text + "' names no server (expected IP:PORT)");
  return servers;
}

Hosts hostsOf(const NetworkSpec& scenario, const NetworkSpec& cli) {
  return cli.hosts.value_or(scenario.hosts.value_or(Hosts::One));
}

NetworkSettings resolveNetwork(const NetworkSpec& scenario, const NetworkSpec& cli,
                               const char* ros_discovery_server) {
  NetworkSettings n;
  n.hosts = hostsOf(scenario, cli);
  n.interfaces = cli.interfaces.empty() ? scenario.interfaces : cli.interfaces;
  n.peers = cli.peers.empty() ? scenario.peers : cli.peers;
  n.servers = cli.servers.empty() ? scenario.servers : cli.servers;
  n.profile = cli.profile.empty() ? scenario.profile : cli.profile;
  n.fleet_name = !cli.fleet_name.empty()        ? cli.fleet_name
                 : !scenario.fleet_name.empty() ? scenario.fleet_name
                                                : kDefaultFleetName;
  checkFleetName(n.fleet_name, "network");
  // A list given on the command line says which discovery is meant.
  std::optional<Discovery> chosen = cli.discovery;
  if (!chosen && !cli.peers.empty()) chosen = Discovery::Peers;
  if (!chosen && !cli.servers.empty()) chosen = Discovery::Server;
  if (!chosen) chosen = scenario.discovery;
  const bool from_env = ros_discovery_server != nullptr && *ros_discovery_server != '\0';
  if (!chosen && from_env) {
    chosen = Discovery::Server;
    n.servers = parseDiscoveryServers(ros_discovery_server);
    n.servers_from = "ROS_DISCOVERY_SERVER";
  }
  n.discovery =
      chosen.value_or(n.hosts == Hosts::Netns ? Discovery::Multicast : Discovery::Loopback);
  if (!n.profile.empty()) n.profile = std::filesystem::absolute(n.profile).lexically_normal();
  for (const std::string& a : n.interfaces)
    checkIPv4(a, "network interface");
  for (const std::string& a : n.peers)
    checkIPv4(a, "network peer");
  for (std::string& a : n.servers)
    if (!a.empty()) a = serverAddress(a, "Discovery Server");
  if (n.discovery == Discovery::Loopback && !n.interfaces.empty())
    throw InputError("network: loopback discovery uses 127.0.0.1 only; drop the interfaces");
  if (n.discovery == Discovery::Peers && n.peers.empty())
    throw InputError("network: peers discovery needs the peers' addresses (--peer)");
  if (n.discovery == Discovery::Server && n.servers.empty())
    throw InputError("network: server discovery needs a Discovery Server (--discovery-server)");
  if (n.discovery == Discovery::Profile && n.profile.empty())
    throw InputError("network: profile discovery needs a Fast DDS XML profile (--dds-profile)");
  if (n.hosts == Hosts::Netns && (n.discovery == Discovery::Loopback ||
                                  n.discovery == Discovery::Peers || !n.interfaces.empty()))
    throw InputError(std::string("network: with one namespace per process, discovery is "
                                 "multicast or server, on each host's own address (not ") +
                     (n.interfaces.empty() ? discoveryName(n.discovery) : "interfaces") + ")");
  return n;
}

}  // namespace mrp
