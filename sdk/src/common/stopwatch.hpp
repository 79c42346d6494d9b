// Stage timings (the results' *_ms fields): milliseconds of steady-clock time.
#pragma once

#include <chrono>

namespace vireloc::internal {

using Clock = std::chrono::steady_clock;

inline double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace vireloc::internal
