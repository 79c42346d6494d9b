#include "renderers/osmesa/gpu_scene.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstddef>
#include <vector>

#include "renderers/osmesa/closed_mesh.hpp"
#include "renderers/osmesa/gl_program.hpp"

namespace vireloc::render {
namespace {

// Interleaved layout of shader_sources.hpp's attributes 0-3.
struct Vertex {
  float position_W[3];
  float normal_W[3];
  float uv[2];
  std::uint32_t instance_id;
};
static_assert(sizeof(Vertex) == 36);

Vertex MakeVertex(const Eigen::Vector3f& p_W, const Eigen::Vector3f& n_W,
                  const Eigen::Vector2f& uv, std::uint32_t instance_id) {
  // GL's texture row 0 is the first row uploaded, i.e. the image top; the scene's v
  // points up from the bottom row, hence 1 - v.
  return Vertex{{p_W.x(), p_W.y(), p_W.z()},
                {n_W.x(), n_W.y(), n_W.z()},
                {uv.x(), 1.0f - uv.y()},
                instance_id};
}

// Appends one mesh's vertices and indices (offset to the shared buffer). Meshes
// without normals are split into separate triangles with face normals.
void AppendMesh(const Mesh& mesh, std::vector<Vertex>& vertices,
                std::vector<std::uint32_t>& indices) {
  const Eigen::Vector2f no_uv = Eigen::Vector2f::Zero();
  const auto uv_of = [&](std::uint32_t i) { return mesh.uvs.empty() ? no_uv : mesh.uvs[i]; };
  const auto base = static_cast<std::uint32_t>(vertices.size());
  if (!mesh.normals_W.empty()) {
    for (std::size_t i = 0; i < mesh.positions_W.size(); ++i) {
      vertices.push_back(MakeVertex(mesh.positions_W[i], mesh.normals_W[i],
                                    uv_of(static_cast<std::uint32_t>(i)), mesh.instance_id));
    }
    for (std::uint32_t index : mesh.indices) indices.push_back(base + index);
    return;
  }
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const Eigen::Vector3f& pa = mesh.positions_W[a];
    const Eigen::Vector3f& pb = mesh.positions_W[b];
    const Eigen::Vector3f& pc = mesh.positions_W[c];
    Eigen::Vector3f n_W = (pb - pa).cross(pc - pa);
    n_W = n_W.squaredNorm() > 0.0f ? n_W.normalized() : Eigen::Vector3f::UnitZ();
    for (std::uint32_t corner : {a, b, c}) {
      indices.push_back(static_cast<std::uint32_t>(vertices.size()));
      vertices.push_back(MakeVertex(mesh.positions_W[corner], n_W, uv_of(corner),
                                    mesh.instance_id));
    }
  }
}

GLuint UploadTexture(const Texture& texture) {
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Photographs are sRGB-encoded; lighting runs on linear albedo. Stored with an
  // (opaque) alpha byte: llvmpipe samples 4-byte texels faster than 3-byte ones, and
  // the rgb it returns is the same (saves ~1.3 ms per office frame).
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, texture.width_px, texture.height_px, 0, GL_RGB,
               GL_UNSIGNED_BYTE, texture.rgb.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return name;
}

}  // namespace

Result<GpuScene> GpuScene::Upload(const SceneGeometry& scene) {
  GpuScene gpu;
  gpu.materials_ = scene.materials;
  std::vector<GLuint> textures;
  for (const Texture& texture : scene.textures) textures.push_back(UploadTexture(texture));

  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  vertices.reserve(scene.TriangleCount() * 3);
  indices.reserve(scene.TriangleCount() * 3);
  for (int m = 0; m < static_cast<int>(scene.materials.size()); ++m) {
    GpuBatch batch;
    batch.material = m;
    const int texture = scene.materials[m].texture;
    batch.texture = texture >= 0 ? textures[texture] : 0;
    batch.first_index = indices.size();
    for (const Mesh& mesh : scene.meshes) {
      if (mesh.material != m) continue;
      GpuMeshRange range;
      range.first_index = indices.size();
      AppendMesh(mesh, vertices, indices);
      range.index_count = indices.size() - range.first_index;
      if (range.index_count == 0) continue;
      range.closed_outward = IsClosedOutwardMesh(mesh);
      range.min_W = Eigen::Vector3f::Constant(1e30f);
      range.max_W = -range.min_W;
      for (const Eigen::Vector3f& p_W : mesh.positions_W) {
        range.min_W = range.min_W.cwiseMin(p_W);
        range.max_W = range.max_W.cwiseMax(p_W);
      }
      batch.meshes.push_back(range);
    }
    batch.index_count = indices.size() - batch.first_index;
    if (batch.index_count > 0) gpu.batches_.push_back(batch);
  }
  if (!vertices.empty()) {
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
    for (const Vertex& v : vertices) {
      const Eigen::Vector3f p(v.position_W[0], v.position_W[1], v.position_W[2]);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    gpu.min_W_ = lo.cast<double>();
    gpu.max_W_ = hi.cast<double>();
  }

  GLuint vertex_array = 0, buffers[2] = {0, 0};
  glGenVertexArrays(1, &vertex_array);
  glBindVertexArray(vertex_array);
  glGenBuffers(2, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
               vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
               GL_STATIC_DRAW);
  const auto offset = [](std::size_t bytes) { return reinterpret_cast<const void*>(bytes); };
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        offset(offsetof(Vertex, position_W)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        offset(offsetof(Vertex, normal_W)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), offset(offsetof(Vertex, uv)));
  glEnableVertexAttribArray(3);
  glVertexAttribIPointer(3, 1, GL_UNSIGNED_INT, sizeof(Vertex),
                         offset(offsetof(Vertex, instance_id)));
  glBindVertexArray(0);
  gpu.vertex_array_ = vertex_array;
  if (const std::string error = PendingGlError(); !error.empty()) {
    return Status::Error("uploading the scene to GL failed (" + error + "; " +
                         std::to_string(vertices.size()) + " vertices, " +
                         std::to_string(scene.textures.size()) + " textures)");
  }
  return gpu;
}

void GpuScene::Bind() const { glBindVertexArray(vertex_array_); }

void GpuScene::Draw(const GpuBatch& batch) const {
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(batch.index_count), GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(batch.first_index * sizeof(std::uint32_t)));
}

void GpuScene::CollectVisible(const GpuBatch& batch, const ViewFrustum& frustum,
                              VisibleRanges& ranges) const {
  static_assert(sizeof(GLsizei) == sizeof(int));
  ranges.counts.clear();
  ranges.offsets.clear();
  ranges.skip_back_faces.clear();
  // The current run of adjacent visible meshes with equal skip flags.
  std::size_t run_first = 0, run_end = 0;
  bool run_skip = false;
  const auto flush = [&] {
    if (run_end == run_first) return;
    ranges.counts.push_back(static_cast<int>(run_end - run_first));
    ranges.offsets.push_back(reinterpret_cast<const void*>(run_first * sizeof(std::uint32_t)));
    ranges.skip_back_faces.push_back(run_skip ? 1 : 0);
  };
  for (const GpuMeshRange& mesh : batch.meshes) {
    if (!frustum.MayIntersectBox(mesh.min_W, mesh.max_W)) continue;
    const bool skip =
        mesh.closed_outward && frustum.BoxBeyondNearPlane(mesh.min_W, mesh.max_W);
    if (mesh.first_index != run_end || skip != run_skip) {
      flush();
      run_first = mesh.first_index;
      run_skip = skip;
    }
    run_end = mesh.first_index + mesh.index_count;
  }
  flush();
}

void GpuScene::DrawRanges(const VisibleRanges& ranges) const {
  if (ranges.empty()) return;
  glMultiDrawElements(GL_TRIANGLES, ranges.counts.data(), GL_UNSIGNED_INT,
                      ranges.offsets.data(), static_cast<GLsizei>(ranges.counts.size()));
}

void GpuScene::DrawRangesSkippingBackFaces(const VisibleRanges& ranges) const {
  // Why GL_CW is the front: ClipFromWorld flips y (image rows grow downwards), so a
  // triangle counter-clockwise seen from outside is clockwise in window coordinates.
  glFrontFace(GL_CW);
  glCullFace(GL_BACK);
  std::size_t first = 0;
  while (first < ranges.counts.size()) {
    std::size_t end = first + 1;
    while (end < ranges.counts.size() &&
           ranges.skip_back_faces[end] == ranges.skip_back_faces[first]) {
      ++end;
    }
    if (ranges.skip_back_faces[first] != 0) {
      glEnable(GL_CULL_FACE);
    } else {
      glDisable(GL_CULL_FACE);
    }
    glMultiDrawElements(GL_TRIANGLES, ranges.counts.data() + first, GL_UNSIGNED_INT,
                        ranges.offsets.data() + first, static_cast<GLsizei>(end - first));
    first = end;
  }
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
}

void GpuScene::DrawVisible(const GpuBatch& batch, const ViewFrustum& frustum) const {
  VisibleRanges ranges;
  CollectVisible(batch, frustum, ranges);
  DrawRanges(ranges);
}

}  // namespace vireloc::render
