#include "renderers/osmesa/scene_validation.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace vireloc::render {
namespace {

// Largest image or texture side accepted: llvmpipe's limit is 16384, and bigger
// images would not fit the 2 GiB memory budget anyway.
constexpr int kMaxSidePx = 16384;

template <typename T>
Status Bad(const std::string& field, const T& value, const std::string& rule) {
  std::ostringstream message;
  message << field << " = " << value << ": " << rule;
  return Status::Error(message.str());
}

Status ValidateMesh(const SceneGeometry& scene, std::size_t m) {
  const Mesh& mesh = scene.meshes[m];
  const std::string name = "meshes[" + std::to_string(m) + "]";
  const std::size_t vertices = mesh.positions_W.size();
  if (!mesh.normals_W.empty() && mesh.normals_W.size() != vertices) {
    return Bad(name + ".normals_W.size()", mesh.normals_W.size(),
               "must be 0 or the number of positions (" + std::to_string(vertices) + ")");
  }
  if (!mesh.uvs.empty() && mesh.uvs.size() != vertices) {
    return Bad(name + ".uvs.size()", mesh.uvs.size(),
               "must be 0 or the number of positions (" + std::to_string(vertices) + ")");
  }
  if (mesh.indices.size() % 3 != 0) {
    return Bad(name + ".indices.size()", mesh.indices.size(), "must be a multiple of 3");
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= vertices) {
      return Bad(name + ".indices[" + std::to_string(i) + "]", mesh.indices[i],
                 "must be < " + std::to_string(vertices) + " vertices");
    }
  }
  for (std::size_t v = 0; v < vertices; ++v) {
    if (!mesh.positions_W[v].allFinite()) {
      return Bad(name + ".positions_W[" + std::to_string(v) + "]",
                 mesh.positions_W[v].transpose(), "must be finite");
    }
  }
  for (std::size_t v = 0; v < mesh.normals_W.size(); ++v) {
    if (!mesh.normals_W[v].allFinite()) {
      return Bad(name + ".normals_W[" + std::to_string(v) + "]", mesh.normals_W[v].transpose(),
                 "must be finite");
    }
  }
  for (std::size_t v = 0; v < mesh.uvs.size(); ++v) {
    if (!mesh.uvs[v].allFinite()) {
      return Bad(name + ".uvs[" + std::to_string(v) + "]", mesh.uvs[v].transpose(),
                 "must be finite");
    }
  }
  if (mesh.material < 0 || static_cast<std::size_t>(mesh.material) >= scene.materials.size()) {
    return Bad(name + ".material", mesh.material,
               "must index materials (size " + std::to_string(scene.materials.size()) + ")");
  }
  if (mesh.instance_id == kNoInstance || mesh.instance_id >= 65536) {
    return Bad(name + ".instance_id", mesh.instance_id,
               "must be in [1, 65535] (0 is reserved for the sky)");
  }
  return Status::Ok();
}

Status ValidateMaterial(const SceneGeometry& scene, std::size_t m) {
  const Material& material = scene.materials[m];
  const std::string name = "materials[" + std::to_string(m) + "]";
  if (material.texture < -1 ||
      material.texture >= static_cast<int>(scene.textures.size())) {
    return Bad(name + ".texture", material.texture,
               "must be -1 or index textures (size " + std::to_string(scene.textures.size()) +
                   ")");
  }
  if (!material.diffuse_rgb.allFinite() || !material.emissive_rgb.allFinite() ||
      !std::isfinite(material.specular) || !std::isfinite(material.shininess)) {
    return Status::Error(name + ": colours, specular and shininess must be finite");
  }
  return Status::Ok();
}

Status ValidateTexture(const SceneGeometry& scene, std::size_t t) {
  const Texture& texture = scene.textures[t];
  const std::string name = "textures[" + std::to_string(t) + "]";
  if (texture.width_px < 1 || texture.width_px > kMaxSidePx) {
    return Bad(name + ".width_px", texture.width_px,
               "must be in [1, " + std::to_string(kMaxSidePx) + "]");
  }
  if (texture.height_px < 1 || texture.height_px > kMaxSidePx) {
    return Bad(name + ".height_px", texture.height_px,
               "must be in [1, " + std::to_string(kMaxSidePx) + "]");
  }
  const std::size_t expected = static_cast<std::size_t>(texture.width_px) * texture.height_px * 3;
  if (texture.rgb.size() != expected) {
    return Bad(name + ".rgb.size()", texture.rgb.size(),
               "must be width_px * height_px * 3 = " + std::to_string(expected));
  }
  return Status::Ok();
}

}  // namespace

Status ValidatePinhole(const PinholeModel& pinhole) {
  if (pinhole.width_px < 1 || pinhole.width_px > kMaxSidePx) {
    return Bad("pinhole.width_px", pinhole.width_px,
               "must be in [1, " + std::to_string(kMaxSidePx) + "]");
  }
  if (pinhole.height_px < 1 || pinhole.height_px > kMaxSidePx) {
    return Bad("pinhole.height_px", pinhole.height_px,
               "must be in [1, " + std::to_string(kMaxSidePx) + "]");
  }
  if (!(pinhole.fx_px > 0.0) || !std::isfinite(pinhole.fx_px)) {
    return Bad("pinhole.fx_px", pinhole.fx_px, "must be finite and > 0");
  }
  if (!(pinhole.fy_px > 0.0) || !std::isfinite(pinhole.fy_px)) {
    return Bad("pinhole.fy_px", pinhole.fy_px, "must be finite and > 0");
  }
  if (!std::isfinite(pinhole.cx_px)) return Bad("pinhole.cx_px", pinhole.cx_px, "must be finite");
  if (!std::isfinite(pinhole.cy_px)) return Bad("pinhole.cy_px", pinhole.cy_px, "must be finite");
  if (!(pinhole.near_m > 0.0)) return Bad("pinhole.near_m", pinhole.near_m, "must be > 0");
  if (!(pinhole.far_m > pinhole.near_m) || !std::isfinite(pinhole.far_m)) {
    return Bad("pinhole.far_m", pinhole.far_m,
               "must be finite and > near_m (" + std::to_string(pinhole.near_m) + ")");
  }
  return Status::Ok();
}

Status ValidateSceneGeometry(const SceneGeometry& scene) {
  for (std::size_t t = 0; t < scene.textures.size(); ++t) {
    if (Status s = ValidateTexture(scene, t); !s.ok()) return s;
  }
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    if (Status s = ValidateMaterial(scene, m); !s.ok()) return s;
  }
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    if (Status s = ValidateMesh(scene, m); !s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace vireloc::render
