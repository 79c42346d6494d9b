/// @file
/// A detector's output for one image as JSON, the layout vireloc's tools, the ROS
/// adapter and recorded runs exchange:
///
///     [{"label": "chair", "box": [x_min, y_min, x_max, y_max], "confidence": 0.9}, ...]
///
/// boxes in pixels of that image, pixel (0, 0) the centre of the top-left pixel;
/// confidence in [0, 1], 1 when left out. Robots whose detector hands over
/// vireloc::Detection values directly do not need this header.
#pragma once

#include <string>
#include <vector>

#include "vireloc/detection.hpp"
#include "vireloc/status.hpp"

namespace vireloc {

/// Parses `text`; each detection gets `camera_id`. Errors start with `where` (a file, or
/// a topic and a time) and name the entry: not JSON, not an array, a box that is not
/// four numbers with x_max > x_min and y_max > y_min, a confidence outside [0, 1].
Result<std::vector<Detection>> ParseDetectionsJson(const std::string& text,
                                                   const std::string& where, int camera_id);

/// The same from a file; errors name the file.
Result<std::vector<Detection>> LoadDetectionsFile(const std::string& path, int camera_id);

/// The JSON of `detections` (labels that are not UTF-8 have their bad bytes replaced).
std::string DetectionsToJson(const std::vector<Detection>& detections);

}  // namespace vireloc
