// A SceneGeometry uploaded to GL once: one interleaved vertex buffer, one index
// buffer, and one draw batch per material (meshes sharing a material are merged and
// tell themselves apart by a per-vertex instance id), plus mipmapped textures.
// Each batch also keeps its meshes' index ranges and world bounding boxes, so a
// camera can draw only the meshes its view frustum may see (DrawVisible).
// Needs the context that was current at Upload to be current when drawing.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "renderers/common/scene_geometry.hpp"
#include "renderers/osmesa/view_frustum.hpp"
#include "vireloc/status.hpp"

namespace vireloc::render {

// One mesh's slice of its batch's indices and its world-frame bounds.
struct GpuMeshRange {
  std::size_t first_index = 0;
  std::size_t index_count = 0;
  Eigen::Vector3f min_W = Eigen::Vector3f::Zero();
  Eigen::Vector3f max_W = Eigen::Vector3f::Zero();
  bool closed_outward = false;  // IsClosedOutwardMesh (closed_mesh.hpp)
};

struct GpuBatch {
  int material = 0;
  std::uint32_t texture = 0;  // GL texture name, 0 = untextured
  std::size_t first_index = 0;
  std::size_t index_count = 0;
  std::vector<GpuMeshRange> meshes;  // in index order, covering the batch
};

class GpuScene {
 public:
  // `scene` must already be validated (ValidateSceneGeometry).
  static Result<GpuScene> Upload(const SceneGeometry& scene);

  // Binds the vertex array; call before Draw.
  void Bind() const;
  // Issues the draw call of one batch (textures and uniforms are the caller's).
  void Draw(const GpuBatch& batch) const;
  // The index ranges of the batch's meshes whose boxes `frustum` may see, in their
  // usual order (so depth ties resolve as in Draw), adjacent meshes merged when they
  // agree on whether their back faces may be skipped: a closed outward mesh whose box
  // lies wholly beyond the near plane (ViewFrustum::BoxBeyondNearPlane).
  struct VisibleRanges {
    std::vector<int> counts;            // GLsizei
    std::vector<const void*> offsets;   // byte offsets into the index buffer
    std::vector<char> skip_back_faces;  // per range
    bool empty() const { return counts.empty(); }
  };
  void CollectVisible(const GpuBatch& batch, const ViewFrustum& frustum,
                      VisibleRanges& ranges) const;
  // One multi-draw call over `ranges` (nothing if empty), every face drawn.
  void DrawRanges(const VisibleRanges& ranges) const;
  // The same triangles in the same order, but back faces culled in the ranges that
  // allow it (one multi-draw per run of equal flags); leaves face culling off.
  void DrawRangesSkippingBackFaces(const VisibleRanges& ranges) const;
  // CollectVisible then DrawRanges: the picture equals Draw's.
  void DrawVisible(const GpuBatch& batch, const ViewFrustum& frustum) const;

  const std::vector<GpuBatch>& batches() const { return batches_; }
  const std::vector<Material>& materials() const { return materials_; }
  // Axis-aligned bounds of all vertices in W (empty scene: both zero).
  const Eigen::Vector3d& min_W() const { return min_W_; }
  const Eigen::Vector3d& max_W() const { return max_W_; }

 private:
  std::uint32_t vertex_array_ = 0;
  std::vector<GpuBatch> batches_;
  std::vector<Material> materials_;
  Eigen::Vector3d min_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_W_ = Eigen::Vector3d::Zero();
};

}  // namespace vireloc::render
