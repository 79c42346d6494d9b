#include "renderers/osmesa/raw_render_baseline.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdlib>
#include <vector>

#include "renderers/osmesa/camera_matrices.hpp"
#include "renderers/osmesa/gl_program.hpp"
#include "renderers/osmesa/offscreen_gl_context.hpp"
#include "renderers/osmesa/scene_validation.hpp"
#include "renderers/osmesa/shader_sources.hpp"
#include "renderers/osmesa/view_frustum.hpp"

namespace vireloc::render {

namespace {

struct MeshRange {
  GLsizei first_index = 0;
  GLsizei index_count = 0;
  Eigen::Vector3f min_W, max_W;
};

}  // namespace

struct RawRenderBaseline::Impl {
  PinholeModel pinhole;
  OffscreenGlContext context;
  GLuint program = 0;
  GLint clip_from_world_location = -1;
  GLsizei index_count = 0;
  std::vector<MeshRange> meshes;  // only RenderOnceCulled reads these

  void Begin(const Eigen::Isometry3d& X_WC) const {
    glClearColor(0.5f, 0.7f, 0.9f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(program);
    const Eigen::Matrix4f clip_from_world = ToFloat(ClipFromWorld(pinhole, X_WC));
    glUniformMatrix4fv(clip_from_world_location, 1, GL_FALSE, clip_from_world.data());
  }
};

Result<RawRenderBaseline> RawRenderBaseline::Create(const SceneGeometry& scene,
                                                    const PinholeModel& pinhole) {
  if (Status s = ValidatePinhole(pinhole); !s.ok()) return s;
  if (Status s = ValidateSceneGeometry(scene); !s.ok()) return s;
  Result<OffscreenGlContext> context =
      OffscreenGlContext::Create(pinhole.width_px, pinhole.height_px, 24);
  if (!context.ok()) return context.status();
  Result<std::uint32_t> program =
      BuildGlProgram("raw", shaders::MinimalVertex(), shaders::MinimalFragment());
  if (!program.ok()) return program.status();

  std::vector<float> positions;
  std::vector<std::uint32_t> indices;
  std::vector<MeshRange> meshes;
  for (const Mesh& mesh : scene.meshes) {
    const auto base = static_cast<std::uint32_t>(positions.size() / 3);
    MeshRange range{static_cast<GLsizei>(indices.size()),
                    static_cast<GLsizei>(mesh.indices.size()), Eigen::Vector3f::Constant(1e30f),
                    Eigen::Vector3f::Constant(-1e30f)};
    for (const Eigen::Vector3f& p : mesh.positions_W) {
      positions.insert(positions.end(), {p.x(), p.y(), p.z()});
      range.min_W = range.min_W.cwiseMin(p);
      range.max_W = range.max_W.cwiseMax(p);
    }
    for (std::uint32_t i : mesh.indices) indices.push_back(base + i);
    if (range.index_count > 0) meshes.push_back(range);
  }
  GLuint vertex_array = 0, buffers[2] = {0, 0};
  glGenVertexArrays(1, &vertex_array);
  glBindVertexArray(vertex_array);
  glGenBuffers(2, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size() * sizeof(float)),
               positions.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glEnable(GL_DEPTH_TEST);
  glViewport(0, 0, pinhole.width_px, pinhole.height_px);
  if (const std::string error = PendingGlError(); !error.empty()) {
    return Status::Error("raw baseline setup failed: " + error);
  }
  auto impl = std::make_unique<Impl>(Impl{pinhole, std::move(*context), *program, -1,
                                          static_cast<GLsizei>(indices.size()),
                                          std::move(meshes)});
  impl->clip_from_world_location = glGetUniformLocation(impl->program, "u_clip_from_world");
  return RawRenderBaseline(std::move(impl));
}

RawRenderBaseline::RawRenderBaseline(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RawRenderBaseline::RawRenderBaseline(RawRenderBaseline&&) noexcept = default;
RawRenderBaseline& RawRenderBaseline::operator=(RawRenderBaseline&&) noexcept = default;
RawRenderBaseline::~RawRenderBaseline() = default;

void RawRenderBaseline::RenderOnce(const Eigen::Isometry3d& X_WC) {
  if (!impl_->context.MakeCurrent()) std::abort();  // worked in Create: a driver bug
  impl_->Begin(X_WC);
  glDrawElements(GL_TRIANGLES, impl_->index_count, GL_UNSIGNED_INT, nullptr);
  glFinish();
}

void RawRenderBaseline::RenderOnceCulled(const Eigen::Isometry3d& X_WC) {
  if (!impl_->context.MakeCurrent()) std::abort();  // worked in Create: a driver bug
  impl_->Begin(X_WC);
  const ViewFrustum frustum(impl_->pinhole, X_WC);
  std::vector<GLsizei> counts;
  std::vector<const void*> offsets;
  for (const MeshRange& mesh : impl_->meshes) {
    if (!frustum.MayIntersectBox(mesh.min_W, mesh.max_W)) continue;
    counts.push_back(mesh.index_count);
    offsets.push_back(
        reinterpret_cast<const void*>(static_cast<std::size_t>(mesh.first_index) * 4));
  }
  if (!counts.empty()) {
    glMultiDrawElements(GL_TRIANGLES, counts.data(), GL_UNSIGNED_INT, offsets.data(),
                        static_cast<GLsizei>(counts.size()));
  }
  glFinish();
}

}  // namespace vireloc::render
