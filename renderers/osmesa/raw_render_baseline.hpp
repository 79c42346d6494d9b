// The benchmark ceiling for OsmesaCamera: the same triangles drawn by a bare GL loop
// (positions only, one draw call, a constant-colour shader, into an OSMesa context
// of the camera's size, ending in glFinish). Lives here so GL stays in this folder.
#pragma once

#include <memory>

#include <Eigen/Geometry>

#include "renderers/common/camera_frame.hpp"
#include "renderers/common/scene_geometry.hpp"
#include "vireloc/status.hpp"

namespace vireloc::render {

class RawRenderBaseline {
 public:
  static Result<RawRenderBaseline> Create(const SceneGeometry& scene, const PinholeModel& pinhole);
  RawRenderBaseline(RawRenderBaseline&&) noexcept;
  RawRenderBaseline& operator=(RawRenderBaseline&&) noexcept;
  ~RawRenderBaseline();

  // Clears, draws every triangle from X_WC and waits for the rasterizer (glFinish).
  void RenderOnce(const Eigen::Isometry3d& X_WC);
  // The same, but first drops every mesh whose bounding box lies outside the view
  // frustum (the per-mesh culling OsmesaCamera does), in one multi-draw call. The
  // bench reports both, so the camera's ratio can be read against either ceiling.
  void RenderOnceCulled(const Eigen::Isometry3d& X_WC);

 private:
  struct Impl;
  explicit RawRenderBaseline(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vireloc::render
