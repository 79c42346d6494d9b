#include "sim/rig/auto_exposure.hpp"

#include <catch2/catch.hpp>
#include <cmath>

namespace vireloc::sim {
namespace {

std::vector<std::uint8_t> Flat(int w, int h, std::uint8_t level) {
  return std::vector<std::uint8_t>(3u * w * h, level);
}

// A scene of one linear radiance seen through the controller's model of the
// sensor: level = 255 * clamp(radiance * exposure * gain)^(1/2.2).
double LevelOf(double radiance, const ExposureSetting& s) {
  const double linear = std::min(1.0, radiance * s.exposure * s.gain);
  return 255.0 * std::pow(linear, 1.0 / 2.2);
}

}  // namespace

TEST_CASE("metering reads the mean luma, and nothing from a broken image") {
  CHECK(MeteredLevel(Flat(64, 48, 100), 64, 48) == Approx(100.0));
  CHECK(MeteredLevel(Flat(64, 48, 100), 64, 47) == 0.0);  // size mismatch
  CHECK(MeteredLevel({}, 0, 0) == 0.0);
}

TEST_CASE("auto-exposure settles a bright, a normal and a dim scene at the target") {
  const AutoExposureOptions options;
  for (double radiance : {2.0, 0.3, 0.01}) {
    ExposureSetting s;
    int frames = 0;
    while (!ExposureSettled(s, LevelOf(radiance, s), options) && frames < 8) {
      s = NextExposure(s, LevelOf(radiance, s), options);
      ++frames;
    }
    INFO("radiance " << radiance << ": exposure " << s.exposure << " gain " << s.gain << " after "
                     << frames << " frames");
    CHECK(frames <= 4);
    CHECK(LevelOf(radiance, s) == Approx(options.target_level).epsilon(0.03));
    // Exposure time first; gain only once the exposure is at its limit.
    if (s.gain > 1.0) CHECK(s.exposure == Approx(options.max_exposure));
  }
}

TEST_CASE("auto-exposure stops at its limits and compensates when asked") {
  const AutoExposureOptions options;
  ExposureSetting s;
  for (int k = 0; k < 10; ++k) s = NextExposure(s, LevelOf(1e-5, s), options);
  CHECK(s.exposure == Approx(options.max_exposure));
  CHECK(s.gain == Approx(options.max_gain));
  CHECK(ExposureSettled(s, LevelOf(1e-5, s), options));  // as far as it goes
  CHECK(LevelOf(1e-5, s) < options.target_level);

  // Compensation 2 = twice the target's linear brightness.
  ExposureSetting plain, brighter;
  for (int k = 0; k < 6; ++k) {
    plain = NextExposure(plain, LevelOf(0.3, plain), options);
    brighter = NextExposure(brighter, LevelOf(0.3, brighter), options, 2.0);
  }
  CHECK(brighter.exposure * brighter.gain ==
        Approx(2.0 * plain.exposure * plain.gain).epsilon(0.05));
}

TEST_CASE("auto-exposure options out of range are named") {
  AutoExposureOptions options;
  CHECK(Validate(options).ok());
  options.max_gain = 0.5;
  CHECK(InvalidField(options).field == "max_gain");
  CHECK(Validate(options).message().find("auto_exposure.max_gain = 0.5") != std::string::npos);
  options = {};
  options.target_level = std::nan("");
  CHECK(InvalidField(options).field == "target_level");
}

}  // namespace vireloc::sim
