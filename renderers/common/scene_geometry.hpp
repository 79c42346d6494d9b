// The triangle world both sensor backends draw: meshes in the world frame W with
// materials, textures and instance ids, plus the lighting state of one moment.
// The simulator builds a SceneGeometry from a scene file; the renderers only read it.
// Nothing here knows about YAML, assets or the SDK.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vireloc::render {

// An RGB8 image; row 0 is the top of the picture. Texture coordinates follow the
// OpenGL/OBJ convention: u to the right, v up, so v = 0 is the bottom row.
struct Texture {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgb;  // width_px * height_px * 3
};

struct Material {
  Eigen::Vector3f diffuse_rgb{0.7f, 0.7f, 0.7f};  // albedo in [0, 1]; multiplies the texture
  int texture = -1;                               // index into SceneGeometry::textures, -1 = none
  float specular = 0.0f;                          // [0, 1]
  float shininess = 16.0f;
  Eigen::Vector3f emissive_rgb{0.0f, 0.0f, 0.0f};  // self-lit surfaces (lamp bulbs, screens)
};

// Instance id 0 is reserved for "nothing was hit" (sky, beyond range).
constexpr std::uint32_t kNoInstance = 0;
// Instance ids are 16-bit (the id image's format): every id is below this.
constexpr std::uint32_t kInstanceIdCount = 65536;

struct Mesh {
  std::vector<Eigen::Vector3f> positions_W;
  std::vector<Eigen::Vector3f> normals_W;  // per vertex; empty = flat shading from faces
  std::vector<Eigen::Vector2f> uvs;        // per vertex; empty = untextured
  std::vector<std::uint32_t> indices;      // three per triangle, counter-clockwise seen from outside
  int material = 0;                        // index into SceneGeometry::materials
  std::uint32_t instance_id = kNoInstance;  // >= 1 and < 65536 (the id image is 16-bit)
};

struct SceneGeometry {
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;

  std::size_t TriangleCount() const {
    std::size_t n = 0;
    for (const Mesh& mesh : meshes) n += mesh.indices.size() / 3;
    return n;
  }
};

enum class LampKind { kPoint, kSpot };

struct Lamp {
  LampKind kind = LampKind::kPoint;
  Eigen::Vector3f position_W{0.0f, 0.0f, 2.5f};
  Eigen::Vector3f direction_W{0.0f, 0.0f, -1.0f};  // spot axis
  float cone_half_angle_rad = 0.6f;                // spot only
  Eigen::Vector3f color_rgb{1.0f, 0.95f, 0.85f};
  float intensity = 1.0f;  // irradiance scale at 1 m
  float range_m = 12.0f;   // light fades to zero at this distance
  bool on = true;
};

// Everything that sets how bright a frame is. The simulator's lighting presets
// (day, evening, night_lamps, dark) are values of this struct.
struct Lighting {
  Eigen::Vector3f ambient_rgb{0.25f, 0.25f, 0.25f};
  Eigen::Vector3f sky_rgb{0.55f, 0.7f, 0.9f};  // background where nothing is hit
  bool sun_enabled = true;
  Eigen::Vector3f sun_direction_W{-0.4f, -0.3f, -0.85f};  // direction the light travels
  Eigen::Vector3f sun_color_rgb{1.0f, 0.97f, 0.9f};
  float sun_intensity = 0.8f;
  bool sun_shadows = true;
  std::vector<Lamp> lamps;
  // The sensor. A pixel collects photo-electrons in proportion to radiance x exposure
  // (radiance 1 fills the well at exposure 1), with shot noise (Poisson, sigma =
  // sqrt(electrons)) and read noise; the gain then scales signal and noise alike.
  // So a dark scene brought up by exposure keeps its SNR, brought up by gain it
  // does not: that is what makes low light cost image quality. The simulator's
  // auto-exposure (sim/rig/auto_exposure.hpp) sets exposure and gain per frame.
  float exposure = 1.0f;                 // relative exposure time
  float gain = 1.0f;                     // analog gain after the well
  float full_well_electrons = 10000.0f;  // electrons at saturation (small CMOS pixel)
  float read_noise_electrons = 5.0f;     // read noise sigma, electrons
  bool sensor_noise = true;              // false: an ideal, noise-free sensor (tests)
};

}  // namespace vireloc::render
