// A simulated pinhole camera drawn with OpenGL on Mesa's software rasterizer
// (llvmpipe through OSMesa). It uploads a SceneGeometry once and then renders, per
// call, ONE geometry pass (meshes whose bounding box lies outside the view frustum are
// skipped on the CPU first) into a G-buffer whose targets include the exact instance id
// (R32UI) and metric z-depth (R32F) of every pixel, followed by one screen pass that
// lights each pixel once: Phong with ambient, a shadowed directional sun, up to
// kMaxLamps point/spot lamps with range falloff, emissive materials, textures x
// diffuse, the sky where nothing was drawn, and the sensor model (exposure, gain,
// tone curve, seeded read noise, 8-bit rounding). Ids and depth are read back right
// after the geometry pass; the depth image gives each 16 x 16 px tile the list of
// lamps that can reach it (lamp_tiles.hpp), so the lighting pass evaluates only
// those, and the id image marks the tiles that hold glossy surfaces, so matte tiles
// skip the specular terms. Tiles with the same list are lit by one draw whose
// program is compiled for that many lamps (lamp_tile_groups.hpp; programs are
// built on first use, so a new lamp count costs one compile once); then RGB is
// read back.
//
// What it leaves to others: loading scenes and assets (sim/world), rig extrinsics
// and timing (sim/rig), detections from the id image (the detector). No GL or OSMesa
// type appears in this header; everything GL lives in .cpp files of this folder, and
// only offscreen_gl_context.cpp knows the context comes from OSMesa.
#pragma once

#include <cstdint>
#include <memory>

#include <Eigen/Geometry>

#include "renderers/common/camera_frame.hpp"
#include "renderers/common/scene_geometry.hpp"
#include "vireloc/status.hpp"

namespace vireloc::render {

struct OsmesaCameraOptions {
  // Side of the square sun shadow map covering the whole scene. 2048 gives ~1 cm
  // texels in a 25 m office and ~7 cm in a 150 m outdoor scene.
  int shadow_map_size_px = 2048;
  // Gamma of the sensor's tone curve (2.2 ~ sRGB); 1 keeps the output linear.
  float output_gamma = 2.2f;
  // Highlights and the tone curve with the built-in pow instead of the fast
  // approximation (shader_sources.cpp), which differs by at most one grey level;
  // for tests that check that bound, not for speed.
  bool exact_powers = false;
};

// Where one Render's time went, for benchmarks: wall milliseconds per stage, each
// stage waited for (glFinish) before the next starts. llvmpipe rasterizes a pass only
// when it is flushed and the readbacks wait for it anyway, so timing adds little.
struct CameraStageTimes {
  double shadow_map_ms = 0.0;  // ~0 unless the map is redrawn (first frame, new sun)
  double geometry_ms = 0.0;    // culling, the G-buffer pass and its rasterization
  double ids_depth_readback_ms = 0.0;
  double lamp_tiles_ms = 0.0;  // CPU: visible lamps, per-tile lamp lists, glossy tiles
  double lighting_ms = 0.0;    // the screen pass
  double rgb_readback_ms = 0.0;
  int lighting_draws = 0;  // tile groups: one glUseProgram and up to two draws each
};

class OsmesaCamera {
 public:
  // At most this many lamps light one frame: lamps that are off, or whose range
  // sphere lies outside the view frustum, are dropped first; if more remain, the
  // ones nearest the camera are kept.
  static constexpr int kMaxLamps = 32;

  // Validates `scene` and `pinhole`, creates an offscreen GL context and uploads all
  // meshes and textures (mipmapped). Fails with a message naming the field, the value
  // and the rule (e.g. "meshes[3].indices[12] = 900: must be < 300 vertices"), or when
  // the GL context cannot be created. The scene is copied to the GPU; `scene` need not
  // outlive the camera.
  static Result<OsmesaCamera> Create(const SceneGeometry& scene, const PinholeModel& pinhole,
                                     const OsmesaCameraOptions& options = {});

  OsmesaCamera(OsmesaCamera&&) noexcept;
  OsmesaCamera& operator=(OsmesaCamera&&) noexcept;
  ~OsmesaCamera();

  const PinholeModel& pinhole() const;

  // Renders RGB, instance ids and depth as seen from camera pose X_WC (camera frame C
  // in OpenCV convention: x right, y down, z forward; maps C coordinates into world W).
  // Pixels where nothing lies within [near_m, far_m] get lighting.sky_rgb, id
  // kNoInstance and depth 0. The same (X_WC, lighting, noise_seed) gives a bit-identical
  // frame; noise is a per-pixel hash of the seed, so it does not depend on threads.
  // Lamps beyond kMaxLamps are dropped as described above.
  // Thread safety: one thread at a time per camera (it makes its context current);
  // different cameras may render on different threads.
  // `stage_times`, if given, receives CameraStageTimes; the frame is the same.
  CameraFrame Render(const Eigen::Isometry3d& X_WC, const Lighting& lighting,
                     std::uint64_t noise_seed, CameraStageTimes* stage_times = nullptr);

  // Only instance ids and depth (frame.rgb stays empty): no lighting, no shadows, no
  // sky pass, for detectors and depth sensors that do not need the picture.
  CameraFrame RenderIdsAndDepth(const Eigen::Isometry3d& X_WC);

 private:
  struct Impl;
  explicit OsmesaCamera(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vireloc::render
