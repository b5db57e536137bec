#include "mrp/dds/fault_transport.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>
#include <mutex>
#include <random>

namespace mrp::dds {

namespace {

// The kernel's default 208 KiB socket buffer overflows when a fleet of 100 starts: a third of
// all datagrams were dropped there (RcvbufErrors in /proc/net/snmp), and each drop costs a
// repair. Linux caps the request at net.core.rmem_max / wmem_max (docs/benchmarks.md).
constexpr std::uint32_t kSocketBufferBytes = 4u << 20;

void configure(eprosima::fastdds::rtps::SocketTransportDescriptor& transport,
               const std::vector<std::string>& addresses, int participants) {
  transport.interfaceWhiteList = addresses;
  transport.receiveBufferSize = kSocketBufferBytes;
  transport.sendBufferSize = kSocketBufferBytes;
  transport.maxInitialPeersRange = static_cast<std::uint32_t>(participants);
}

}  // namespace

std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> udpTransport(
    const TransportFaults& faults, const std::vector<std::string>& addresses, int max_participants,
    std::shared_ptr<LossCounters> counters) {
  if (faults.loss <= 0.0 && !faults.link_down) {
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    configure(*udp, addresses, max_participants);
    return udp;
  }
  // Fast DDS's test transport drops whole RTPS messages before they reach the socket, so
  // reliability has to repair them. (Its dropDataMessagesPercentage stalls reliable delivery;
  // a random messages_filter_ does not.)
  auto lossy = std::make_shared<eprosima::fastdds::rtps::test_UDPv4TransportDescriptor>();
  configure(*lossy, addresses, max_participants);
  auto rng = std::make_shared<std::pair<std::mutex, std::mt19937_64>>();
  rng->second.seed(faults.seed);
  const double p = faults.loss;
  lossy->messages_filter_ = [rng, p, counters](eprosima::fastrtps::rtps::CDRMessage_t&) {
    ++counters->sent;
    if (p <= 0.0) return false;
    std::lock_guard lock(rng->first);
    const bool drop = std::uniform_real_distribution<double>(0.0, 1.0)(rng->second) < p;
    if (drop) ++counters->dropped;
    return drop;
  };
  if (faults.link_down) {
    lossy->locator_filter_ = [base = faults.first_unicast_port, gain = faults.port_gain, counters,
                              down = faults.link_down](const eprosima::fastdds::rtps::Locator& to) {
      if (to.port < base) return false;
      const bool drop = down(static_cast<int>((to.port - base) / gain));
      if (drop) ++counters->partitioned;
      return drop;
    };
  }
  return lossy;
}

}  // namespace mrp::dds
