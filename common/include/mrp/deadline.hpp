// A wall-clock deadline that planners poll; "no deadline" is the default.
#pragma once

#include <chrono>

namespace mrp {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  Deadline() = default;
  explicit Deadline(Clock::time_point at) : at_(at) {}
  static Deadline never() { return {}; }
  static Deadline in(std::chrono::duration<double> d) {
    return Deadline(Clock::now() + std::chrono::duration_cast<Clock::duration>(d));
  }
  static Deadline inSeconds(double s) { return in(std::chrono::duration<double>(s)); }

  bool expired() const { return at_ != Clock::time_point::max() && Clock::now() >= at_; }

 private:
  Clock::time_point at_ = Clock::time_point::max();
};

/// Seconds elapsed since construction, for statistics.
class Stopwatch {
 public:
  double seconds() const {
    return std::chrono::duration<double>(Deadline::Clock::now() - start_).count();
  }

 private:
  Deadline::Clock::time_point start_ = Deadline::Clock::now();
};

}  // namespace mrp
