#include "sim/common/deadline.hpp"

#include <cstdio>

namespace vireloc::sim {

Deadline Deadline::AfterMinutes(double minutes) {
  Deadline deadline;
  deadline.minutes_ = minutes;
  deadline.at_ = std::chrono::steady_clock::now() +
                 std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double, std::ratio<60>>(minutes));
  return deadline;
}

Status Deadline::Check(const std::string& where) const {
  if (!at_ || std::chrono::steady_clock::now() < *at_) return Status::Ok();
  char budget[32];
  std::snprintf(budget, sizeof(budget), "%g", minutes_);
  return Status::Error(std::string("stopped at the time budget (--max-minutes ") + budget +
                       ") before " + where + "; nothing of this run was evaluated");
}

}  // namespace vireloc::sim
