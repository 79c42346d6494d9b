#include "renderers/osmesa/osmesa_camera.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <chrono>
#include <cstdlib>

#include "renderers/osmesa/geometry_pass.hpp"
#include "renderers/osmesa/gpu_scene.hpp"
#include "renderers/osmesa/id_depth_pass.hpp"
#include "renderers/osmesa/lamp_selection.hpp"
#include "renderers/osmesa/lamp_tiles.hpp"
#include "renderers/osmesa/lighting_pass.hpp"
#include "renderers/osmesa/offscreen_gl_context.hpp"
#include "renderers/osmesa/render_targets.hpp"
#include "renderers/osmesa/scene_validation.hpp"
#include "renderers/osmesa/sun_shadow_map.hpp"

namespace vireloc::render {

struct OsmesaCamera::Impl {
  PinholeModel pinhole;
  // The context is destroyed last (members die in reverse order), freeing every GL
  // object the others name.
  OffscreenGlContext context;
  GpuScene scene;
  RenderTargets targets;
  SunShadowMap shadow_map;
  GeometryPass geometry_pass;
  LightingPass lighting_pass;
  IdDepthPass id_depth_pass;
  // Per instance id: 1 if a mesh with that id has a specular material.
  std::vector<std::uint8_t> glossy_by_id;

  void MakeCurrentOrDie() {
    // Only fails if the driver is broken after Create succeeded: a bug, not input.
    if (!context.MakeCurrent()) std::abort();
  }
};

namespace {

// The context's own framebuffer is never drawn to (everything goes to framebuffer
// objects), so it is kept tiny.
constexpr int kDefaultFramebufferSidePx = 16;

std::vector<std::uint8_t> GlossyById(const SceneGeometry& scene) {
  std::vector<std::uint8_t> glossy_by_id;
  for (const Mesh& mesh : scene.meshes) {
    if (!(scene.materials[mesh.material].specular > 0.0f)) continue;
    if (mesh.instance_id >= glossy_by_id.size()) glossy_by_id.resize(mesh.instance_id + 1, 0);
    glossy_by_id[mesh.instance_id] = 1;
  }
  return glossy_by_id;
}

// Ends one stage of a timed Render: waits for GL, then adds the time since the last
// stage ended to `stage_ms`. For an untimed Render, End does nothing (no glFinish).
class StageClock {
 public:
  explicit StageClock(bool timed) : timed_(timed), last_(std::chrono::steady_clock::now()) {}
  void End(double* stage_ms) {
    if (!timed_) return;
    glFinish();
    const auto now = std::chrono::steady_clock::now();
    *stage_ms += std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
  }

 private:
  bool timed_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace

Result<OsmesaCamera> OsmesaCamera::Create(const SceneGeometry& scene, const PinholeModel& pinhole,
                                          const OsmesaCameraOptions& options) {
  if (Status s = ValidatePinhole(pinhole); !s.ok()) return s;
  if (Status s = ValidateSceneGeometry(scene); !s.ok()) return s;
  Result<OffscreenGlContext> context =
      OffscreenGlContext::Create(kDefaultFramebufferSidePx, kDefaultFramebufferSidePx, 0);
  if (!context.ok()) return context.status();
  Result<GpuScene> gpu_scene = GpuScene::Upload(scene);
  if (!gpu_scene.ok()) return gpu_scene.status();
  Result<RenderTargets> targets = RenderTargets::Create(pinhole.width_px, pinhole.height_px);
  if (!targets.ok()) return targets.status();
  Result<SunShadowMap> shadow_map = SunShadowMap::Create(options.shadow_map_size_px);
  if (!shadow_map.ok()) return shadow_map.status();
  Result<GeometryPass> geometry_pass = GeometryPass::Create();
  if (!geometry_pass.ok()) return geometry_pass.status();
  Result<LightingPass> lighting_pass =
      LightingPass::Create(scene.materials, kMaxLamps, options.output_gamma, options.exact_powers);
  if (!lighting_pass.ok()) return lighting_pass.status();
  Result<IdDepthPass> id_depth_pass = IdDepthPass::Create();
  if (!id_depth_pass.ok()) return id_depth_pass.status();

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);  // assets are not reliably wound or closed
  glDisable(GL_DITHER);
  return OsmesaCamera(std::make_unique<Impl>(
      Impl{pinhole, std::move(*context), std::move(*gpu_scene), std::move(*targets),
           std::move(*shadow_map), std::move(*geometry_pass), std::move(*lighting_pass),
           std::move(*id_depth_pass), GlossyById(scene)}));
}

OsmesaCamera::OsmesaCamera(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OsmesaCamera::OsmesaCamera(OsmesaCamera&&) noexcept = default;
OsmesaCamera& OsmesaCamera::operator=(OsmesaCamera&&) noexcept = default;
OsmesaCamera::~OsmesaCamera() = default;

const PinholeModel& OsmesaCamera::pinhole() const { return impl_->pinhole; }

CameraFrame OsmesaCamera::Render(const Eigen::Isometry3d& X_WC, const Lighting& lighting,
                                 std::uint64_t noise_seed, CameraStageTimes* stage_times) {
  Impl& impl = *impl_;
  impl.MakeCurrentOrDie();
  CameraStageTimes unused;
  CameraStageTimes& times = stage_times != nullptr ? *stage_times : unused;
  times = CameraStageTimes{};
  StageClock clock(stage_times != nullptr);
  const bool shadows = lighting.sun_enabled && lighting.sun_shadows &&
                       lighting.sun_direction_W.squaredNorm() > 0.0f;
  if (shadows) impl.shadow_map.Update(impl.scene, lighting.sun_direction_W);
  clock.End(&times.shadow_map_ms);
  impl.targets.BeginGeometry(/*with_rgb=*/true);
  impl.geometry_pass.Draw(impl.scene, impl.pinhole, X_WC);
  clock.End(&times.geometry_ms);
  // Depth is read before lighting: the frame needs it anyway, and it tells which
  // lamps can reach each screen tile.
  CameraFrame frame;
  impl.targets.ReadIdsAndDepth(frame);
  clock.End(&times.ids_depth_readback_ms);
  const std::vector<int> lamps = SelectVisibleLamps(lighting.lamps, impl.pinhole, X_WC, kMaxLamps);
  LampTiles tiles =
      ComputeLampTiles(frame.depth_m, impl.pinhole, X_WC, lighting.lamps, lamps, kMaxLamps);
  MarkGlossyTiles(frame.instance_ids, impl.pinhole, impl.glossy_by_id, tiles);
  clock.End(&times.lamp_tiles_ms);
  times.lighting_draws = impl.lighting_pass.Draw(impl.targets, impl.shadow_map, impl.pinhole, X_WC,
                                                 lighting, lamps, tiles, noise_seed);
  clock.End(&times.lighting_ms);
  impl.targets.ReadRgb(frame);
  clock.End(&times.rgb_readback_ms);
  return frame;
}

CameraFrame OsmesaCamera::RenderIdsAndDepth(const Eigen::Isometry3d& X_WC) {
  Impl& impl = *impl_;
  impl.MakeCurrentOrDie();
  impl.targets.BeginGeometry(/*with_rgb=*/false);
  impl.id_depth_pass.Draw(impl.scene, impl.pinhole, X_WC);
  CameraFrame frame;
  impl.targets.ReadIdsAndDepth(frame);
  return frame;
}

}  // namespace vireloc::render
