// Fault injection below DDS (docs/reliability.md): the UDP transport, and when a run
// injects loss or partitions, Fast DDS's test transport dropping whole RTPS messages before
// they reach the socket, so that reliability has to repair them as on a lossy network.
#pragma once

#include <fastdds/rtps/transport/TransportDescriptorInterface.h>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mrp::dds {

/// Counts of RTPS messages that went through the lossy transport.
struct LossCounters {
  std::atomic<std::int64_t> sent{0};
  std::atomic<std::int64_t> dropped{0};
  std::atomic<std::int64_t> partitioned{0};  // dropped because the link was down
};

struct TransportFaults {
  /// Drop each outgoing RTPS message with this probability, seeded.
  double loss = 0.0;
  std::uint64_t seed = 1;
  /// True while nothing may be sent to the participant with this id (a partition). Called on
  /// Fast DDS threads for every outgoing message.
  std::function<bool(int participant_id)> link_down;
  /// Unicast ports say whose a destination is: first port of participant 0, and the gain.
  std::uint32_t first_unicast_port = 0;
  std::uint32_t port_gain = 2;
};

/// UDP on the interfaces of `addresses` (empty: every interface), with `max_participants`
/// initial peers' ports probed, big socket buffers, and the faults (none: the plain UDP
/// transport).
std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> udpTransport(
    const TransportFaults& faults, const std::vector<std::string>& addresses, int max_participants,
    std::shared_ptr<LossCounters> counters);

}  // namespace mrp::dds
