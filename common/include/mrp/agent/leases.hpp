// How long a robot may stay silent before the others count it as lost. The transport sets its
// liveliness QoS from the same figures the agent core uses for its own silence lease, so both
// sides of the run agree: a live robot loses every message of a lease with probability < 1e-5.
#pragma once

#include <chrono>

namespace mrp::agent {

/// Consecutive periodic messages that must all be lost before a lease expires, for the chance
/// of that to stay below 1e-5 when each is lost with probability `loss`.
int messagesPerLease(double loss, int at_least);

/// The liveliness lease of a robot's state (one sample per tick): a few ticks, more for a large
/// fleet (`max_robots` participants) and under loss (`link_loss`: the worst of the run).
std::chrono::milliseconds livelinessLease(int step_ms, int max_robots, double link_loss);

/// The period of participant announcements (discovery). The participant lease itself is
/// infinite: kills are detected on the state lease, and a finite one made a long partition drop
/// the other side's participants, sometimes on one side only, and the links then stuck
/// (docs/reliability.md, "Stuck links").
std::chrono::milliseconds announcePeriod(int step_ms, int max_robots);

}  // namespace mrp::agent
