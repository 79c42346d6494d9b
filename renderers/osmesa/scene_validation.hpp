// Input checks for the camera: a malformed SceneGeometry or PinholeModel becomes an
// error naming the field, the value and the rule, before anything reaches GL (where
// a bad index would read out of bounds instead of failing).
#pragma once

#include "renderers/common/camera_frame.hpp"
#include "renderers/common/scene_geometry.hpp"
#include "vireloc/status.hpp"

namespace vireloc::render {

Status ValidatePinhole(const PinholeModel& pinhole);
Status ValidateSceneGeometry(const SceneGeometry& scene);

}  // namespace vireloc::render
