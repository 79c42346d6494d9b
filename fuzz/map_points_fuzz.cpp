// Fuzz target `map_points`: PointLandmarks::Deserialize, the reader of a map's LMKS
// section (Relocalizer::Create and Mapper::Open run it), and a Serialize that must
// deserialize again. The section has no checksum of its own (the map's framing has):
// the input is the payload as is.
#include "fuzz_target.hpp"
#include "points/point_landmarks.hpp"

namespace vireloc::fuzz {

void Exercise(const std::vector<std::uint8_t>& file) {
  // A map of 64 keyframes: ids beyond are an error the reader must report.
  constexpr std::uint32_t kKeyframes = 64;
  auto points =
      internal::PointLandmarks::Deserialize(file.data(), file.size(), kKeyframes, "fuzz LMKS");
  if (!points.ok()) return;
  const std::vector<std::uint8_t> saved = points->Serialize();
  auto again =
      internal::PointLandmarks::Deserialize(saved.data(), saved.size(), kKeyframes, "saved");
  if (!again.ok() || again->point_count() != points->point_count())
    Broken("map points that loaded do not load the same after Serialize");
}

}  // namespace vireloc::fuzz
