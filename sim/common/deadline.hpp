// A wall-clock budget for a long command (`vireloc run --max-minutes M`). The sessions
// check it between mapping frames and between attempts, so a scenario that would run
// for hours (10,000 kidnaps take about 70 min) stops at the budget with an error that
// names it, instead of holding a CI slot with no way to tell in advance.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "vireloc/status.hpp"

namespace vireloc::sim {

class Deadline {
 public:
  Deadline() = default;  // no budget: Check always passes
  static Deadline AfterMinutes(double minutes);

  // Ok within the budget; past it an error naming the budget and `where` (the frame
  // or attempt about to start).
  Status Check(const std::string& where) const;

 private:
  std::optional<std::chrono::steady_clock::time_point> at_;
  double minutes_ = 0.0;
};

}  // namespace vireloc::sim
