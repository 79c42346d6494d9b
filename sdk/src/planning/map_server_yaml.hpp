// The map_server YAML of a grid map: a handful of `key: value` lines. Parsed here
// strictly (unknown, duplicate or missing keys and malformed values are errors) without
// a YAML library, because the SDK links none and the format is this small.
#pragma once

#include <string>

#include "vireloc/grid_map.hpp"
#include "vireloc/status.hpp"

namespace vireloc::internal {

struct MapServerYaml {
  std::string image;  // as written (relative to the YAML's folder unless absolute)
  double resolution_m = 0.0;
  double origin_x_m = 0.0, origin_y_m = 0.0, origin_yaw_rad = 0.0;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

// `source` names the file in error messages.
Result<MapServerYaml> ParseMapServerYaml(const std::string& text, const std::string& source);
std::string FormatMapServerYaml(const MapServerYaml& yaml);

}  // namespace vireloc::internal
