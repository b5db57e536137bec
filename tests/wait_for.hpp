// Awaiting a condition in tests: poll it, never sleep a fixed time.
#pragma once

#include <chrono>
#include <thread>

namespace mrp_test {

/// Polls `pred` until it holds (true) or `limit` has passed (false).
template <class Pred>
bool waitFor(Pred pred, std::chrono::seconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // polling a condition
  }
  return true;
}

}  // namespace mrp_test
