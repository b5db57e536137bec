// A deadline that planners poll; "no deadline" is the default. Wall-clock by default; benchmarks
// use the process's CPU time instead, as the published MAPF solvers do.
#pragma once

#include <algorithm>
#include <chrono>
#include <ctime>
#include <limits>

namespace mrp {

/// Seconds of CPU time this process has used (all its threads).
inline double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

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
  /// Expires once the process has used `s` more seconds of CPU time: a limit that does not
  /// depend on what else the machine runs.
  static Deadline inCpuSeconds(double s) {
    Deadline d;
    d.cpu_at_ = processCpuSeconds() + s;
    return d;
  }

  /// Seconds until it expires (in its own clock); infinity for never.
  double secondsLeft() const {
    if (cpu_at_ >= 0.0) return cpu_at_ - processCpuSeconds();
    if (at_ == Clock::time_point::max()) return std::numeric_limits<double>::infinity();
    return std::chrono::duration<double>(at_ - Clock::now()).count();
  }
  /// A deadline in the same clock at most `s` seconds from now (and no later than this one).
  Deadline within(double s) const {
    Deadline d = *this;
    if (!(s < 1e9)) return d;  // infinite (never): no earlier bound
    if (cpu_at_ >= 0.0) {
      d.cpu_at_ = std::min(cpu_at_, processCpuSeconds() + s);
    } else {
      const auto at = Clock::now() +
                      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
      d.at_ = std::min(at_, at);
    }
    return d;
  }

  bool expired() const {
    if (cpu_at_ >= 0.0) return processCpuSeconds() >= cpu_at_;
    return at_ != Clock::time_point::max() && Clock::now() >= at_;
  }

 private:
  Clock::time_point at_ = Clock::time_point::max();
  double cpu_at_ = -1.0;  // >= 0: a CPU-time deadline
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

/// CPU seconds this process has used since construction.
class CpuStopwatch {
 public:
  double seconds() const { return processCpuSeconds() - start_; }

 private:
  double start_ = processCpuSeconds();
};

}  // namespace mrp
