// The run's time budget (`vireloc run --max-minutes`).
#include "sim/common/deadline.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

namespace vireloc::sim {

TEST_CASE("a deadline passes within its budget and names it once past") {
  CHECK(Deadline().Check("anything").ok());
  CHECK(Deadline::AfterMinutes(60).Check("frame 1").ok());
  const Deadline soon = Deadline::AfterMinutes(1e-5);  // 0.6 ms
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const Status late = soon.Check("attempt 3 of 20");
  REQUIRE_FALSE(late.ok());
  CHECK_THAT(late.message(), Catch::Contains("--max-minutes 1e-05"));
  CHECK_THAT(late.message(), Catch::Contains("before attempt 3 of 20"));
}

}  // namespace vireloc::sim
