#include "mrp/agent/leases.hpp"

#include <algorithm>
#include <cmath>

namespace mrp::agent {

int messagesPerLease(double loss, int at_least) {
  if (loss <= 0.0) return at_least;
  if (loss >= 0.95) loss = 0.95;
  return std::max(at_least, static_cast<int>(std::ceil(std::log(1e-5) / std::log(loss))));
}

std::chrono::milliseconds livelinessLease(int step_ms, int max_robots, double link_loss) {
  // A state sample goes out every tick: under loss, enough ticks that not all of them are lost.
  return std::chrono::milliseconds(
      std::max({3 * step_ms, 500 + 20 * max_robots, messagesPerLease(link_loss, 3) * step_ms}));
}

std::chrono::milliseconds announcePeriod(int step_ms, int max_robots) {
  return std::chrono::milliseconds(std::max(5 * step_ms, 1000 + 100 * max_robots) / 4);
}

}  // namespace mrp::agent
