// Timing helpers for the benchmarks: run a callable repeatedly, report the median
// (these machines are shared and noisy), and print one JSON object per line.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace vireloc::bench {

// The median of `values` (the upper one of the middle two for an even count).
inline double Median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// Median wall time of `repeats` calls of `fn`, in milliseconds.
inline double MedianMs(int repeats, const std::function<void()>& fn) {
  std::vector<double> samples;
  samples.reserve(repeats);
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    fn();
    const auto stop = std::chrono::steady_clock::now();
    samples.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
  }
  return Median(std::move(samples));
}

// Prints {"name": value, <extra>} on one line; `extra` is pre-formatted JSON members.
inline void PrintJson(const std::string& name, double value, const std::string& extra = "") {
  std::printf("{\"%s\": %.6g%s%s}\n", name.c_str(), value, extra.empty() ? "" : ", ",
              extra.c_str());
  std::fflush(stdout);
}

}  // namespace vireloc::bench
