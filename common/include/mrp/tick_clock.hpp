// The shared tick clock of docs/design.md section 1: tick k lasts `step` from a common epoch T0
// that the runner hands to every process. Code that knows the time receives it as a `Time`; the
// agent core and the simulator never read a clock themselves (processes pass the wall clock,
// the simulator a virtual one).
#pragma once

#include <chrono>
#include <cstdint>

namespace mrp {

/// A point in time on the Unix epoch's timeline, in microseconds. Processes use the wall clock;
/// the simulator starts its virtual clock anywhere on the same timeline.
using Time = std::chrono::sys_time<std::chrono::microseconds>;
using Duration = std::chrono::microseconds;

/// The wall clock as a Time (for process adapters only; cores take the time as an argument).
inline Time wallClock() {
  return std::chrono::time_point_cast<Duration>(std::chrono::system_clock::now());
}

/// Milliseconds since the Unix epoch, as the wire carries an epoch.
inline std::uint64_t unixMs(Time t) {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count());
}
inline Time fromUnixMs(std::uint64_t ms) {
  return Time(std::chrono::milliseconds(static_cast<std::int64_t>(ms)));
}
/// A GO's epoch more than a day from `now` is garbage, not a run.
inline bool plausibleEpoch(std::uint64_t epoch_ms, Time now) {
  constexpr std::uint64_t kDayMs = 86400000ull;
  const std::uint64_t now_ms = unixMs(now);
  return epoch_ms + kDayMs >= now_ms && epoch_ms <= now_ms + kDayMs;
}

class TickClock {
 public:
  TickClock() = default;
  TickClock(Time epoch, std::chrono::milliseconds step) : epoch_(epoch), step_(step) {}

  Time epoch() const { return epoch_; }
  std::chrono::milliseconds step() const { return step_; }
  /// The tick in progress at `t`; -1 before the epoch.
  int tickAt(Time t) const {
    if (t < epoch_ || step_.count() <= 0) return -1;
    return static_cast<int>((t - epoch_) / step_);
  }
  /// When tick `k` starts.
  Time startOf(int k) const { return epoch_ + k * Duration(step_); }
  /// The point `fraction` of the way through tick `k` (0: its start, 1: the next one's).
  Time within(int k, double fraction) const {
    return startOf(k) + std::chrono::duration_cast<Duration>(fraction * Duration(step_));
  }

 private:
  Time epoch_{};
  std::chrono::milliseconds step_{200};
};

}  // namespace mrp
