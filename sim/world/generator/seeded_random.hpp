// The scene generator's one source of random choices. It draws from std::mt19937_64,
// whose sequence the C++ standard fixes, and turns the raw numbers into ranges itself:
// the standard library's distributions are implementation-defined, and a scene
// generated from a seed must be the same file on every compiler.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace vireloc::sim {

class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1), 53 bits.
  double Unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform in [low, high).
  double Uniform(double low, double high) { return low + (high - low) * Unit(); }
  // Uniform in [0, count); count >= 1. The modulo bias is below 1e-17 for our counts.
  std::size_t Index(std::size_t count) { return static_cast<std::size_t>(engine_() % count); }
  // Uniform integer in [low, high].
  int Between(int low, int high) { return low + static_cast<int>(Index(high - low + 1)); }
  bool Chance(double probability) { return Unit() < probability; }
  // A value rounded to `step` (sizes in whole decimetres read better in a scene file).
  double UniformStep(double low, double high, double step) {
    const int steps = static_cast<int>((high - low) / step + 1e-9);
    return low + step * Between(0, steps);
  }
  template <typename T>
  const T& Pick(const std::vector<T>& items) {
    return items[Index(items.size())];
  }
  // A generator for one part of the layout, so adding a draw in one part does not
  // shift every later part.
  SeededRandom Fork(std::uint64_t salt) {
    return SeededRandom(engine_() ^ (salt * 0x9E3779B97F4A7C15ull));
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace vireloc::sim
