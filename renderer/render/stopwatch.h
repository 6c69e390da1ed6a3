#pragma once
/// Wall-clock timing for the render reports (prepare phases, per-frame render and encode).

#include <chrono>

namespace morphox {

/// Seconds on the steady clock since construction or the last lap().
class Stopwatch {
 public:
  /// Seconds since the start, without restarting.
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  /// Seconds since the start; the next lap counts from now.
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - start_).count();
    start_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace morphox
