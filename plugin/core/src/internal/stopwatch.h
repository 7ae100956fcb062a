// Wall time between laps: the phase timings of a report.
#pragma once

#include <chrono>

namespace lastresort::internal {

class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()), last_(start_) {}
  // Seconds since the last lap (or the start), and a new lap begins.
  double lap() {
    const Clock::time_point now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return seconds;
  }
  // Seconds since the start.
  double total() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_, last_;
};

}  // namespace lastresort::internal
