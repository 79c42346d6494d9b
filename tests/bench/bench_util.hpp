// Timing helpers for the benchmarks: run a callable repeatedly, report the median
// (these machines are shared and noisy), and print one JSON object per line.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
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

// CPU time of the whole process (every thread, e.g. llvmpipe's or Embree's) in ms.
inline double ProcessCpuMs() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return now.tv_sec * 1e3 + now.tv_nsec * 1e-6;
}

struct Timing {
  double wall_ms = 0.0;  // median wall time: what the headline numbers are
  double cpu_ms = 0.0;   // median process CPU time: robust when others load the machine
};

// Medians of several callables timed round-robin (fns[0](r), fns[1](r), ... for round
// r = 0, 1, ...), so load from other processes on this shared machine hits every
// contender alike, and each round's contenders do the same work (the same view, say).
inline std::vector<Timing> InterleavedMedians(
    int repeats, const std::vector<std::function<void(int round)>>& fns) {
  std::vector<std::vector<double>> wall(fns.size()), cpu(fns.size());
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t f = 0; f < fns.size(); ++f) {
      const double cpu_start = ProcessCpuMs();
      const auto start = std::chrono::steady_clock::now();
      fns[f](r);
      const auto stop = std::chrono::steady_clock::now();
      cpu[f].push_back(ProcessCpuMs() - cpu_start);
      wall[f].push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    }
  }
  std::vector<Timing> medians;
  for (std::size_t f = 0; f < fns.size(); ++f) {
    medians.push_back({Median(std::move(wall[f])), Median(std::move(cpu[f]))});
  }
  return medians;
}

// Prints {"name": value, <extra>} on one line; `extra` is pre-formatted JSON members.
inline void PrintJson(const std::string& name, double value, const std::string& extra = "") {
  std::printf("{\"%s\": %.6g%s%s}\n", name.c_str(), value, extra.empty() ? "" : ", ",
              extra.c_str());
  std::fflush(stdout);
}

}  // namespace vireloc::bench
