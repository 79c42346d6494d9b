// Closed outward meshes: the test accepts watertight counter-clockwise-outside
// surfaces (also with vertices split at the edges) and rejects open, inside-out and
// non-manifold ones; and a camera that skips their back faces still draws exactly the
// ray-cast picture from outside, and the inside when it stands within one.
#include <catch2/catch.hpp>

#include "renderers/osmesa/closed_mesh.hpp"
#include "renderers/osmesa/osmesa_camera.hpp"
#include "osmesa_test_scene.hpp"

namespace vireloc::render {
namespace {

using testing::Quad;

// The six faces of an axis-aligned box, each edge_u x edge_v pointing outwards.
std::vector<Quad> BoxFaces(const Eigen::Vector3d& min_W, const Eigen::Vector3d& size_m,
                           std::uint32_t instance_id) {
  const Eigen::Vector3d x(size_m.x(), 0, 0), y(0, size_m.y(), 0), z(0, 0, size_m.z());
  const Eigen::Vector3d o = min_W;
  return {{o, z, y, instance_id},         {o + x, y, z, instance_id},
          {o, x, z, instance_id},         {o + y, z, x, instance_id},
          {o, y, x, instance_id},         {o + z, x, y, instance_id}};
}

// One mesh of the faces, four vertices per face (so the corners are split, as assets
// with per-face normals have them), counter-clockwise seen from outside.
Mesh MeshOf(const std::vector<Quad>& faces, std::uint32_t instance_id) {
  Mesh mesh;
  for (const Quad& q : faces) {
    const auto base = static_cast<std::uint32_t>(mesh.positions_W.size());
    const Eigen::Vector3d c = q.corner_W, u = q.edge_u_W, v = q.edge_v_W;
    for (const Eigen::Vector3d& p : {c, Eigen::Vector3d(c + u), Eigen::Vector3d(c + u + v),
                                     Eigen::Vector3d(c + v)}) {
      mesh.positions_W.push_back(p.cast<float>());
      mesh.normals_W.push_back(u.cross(v).normalized().cast<float>());
    }
    mesh.indices.insert(mesh.indices.end(),
                        {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  mesh.instance_id = instance_id;
  return mesh;
}

TEST_CASE("closed outward meshes are told from open, inside-out and non-manifold ones",
          "[osmesa]") {
  const std::vector<Quad> faces = BoxFaces({1, 2, 3}, {0.5, 1.0, 2.0}, 1);
  const Mesh box = MeshOf(faces, 1);
  CHECK(IsClosedOutwardMesh(box));

  Mesh inside_out = box;
  for (std::size_t t = 0; t < inside_out.indices.size(); t += 3) {
    std::swap(inside_out.indices[t + 1], inside_out.indices[t + 2]);
  }
  CHECK_FALSE(IsClosedOutwardMesh(inside_out));

  Mesh open = box;
  open.indices.resize(open.indices.size() - 6);  // the top face removed
  CHECK_FALSE(IsClosedOutwardMesh(open));

  Mesh doubled = box;  // one face twice: an edge used by three triangles
  doubled.indices.insert(doubled.indices.end(), box.indices.begin(), box.indices.begin() + 6);
  CHECK_FALSE(IsClosedOutwardMesh(doubled));

  Mesh one_flipped = box;  // one face wound the other way round
  std::swap(one_flipped.indices[1], one_flipped.indices[2]);
  std::swap(one_flipped.indices[4], one_flipped.indices[5]);
  CHECK_FALSE(IsClosedOutwardMesh(one_flipped));

  CHECK_FALSE(IsClosedOutwardMesh(Mesh{}));
}

SceneGeometry SceneOfMesh(Mesh mesh) {
  SceneGeometry scene;
  scene.materials = {testing::Matte({0.6f, 0.6f, 0.6f})};
  mesh.material = 0;
  scene.meshes.push_back(std::move(mesh));
  return scene;
}

TEST_CASE("a closed box seen from outside keeps exactly the ray-cast ids and depths",
          "[osmesa]") {
  const std::vector<Quad> faces = BoxFaces({2.0, -0.6, -0.4}, {1.2, 1.0, 0.9}, 7);
  const Mesh box = MeshOf(faces, 7);
  REQUIRE(IsClosedOutwardMesh(box));
  const PinholeModel pinhole = testing::TestPinhole();
  OsmesaCamera camera = testing::MakeCamera(SceneOfMesh(box), pinhole);
  // From above and to the side, so three faces and the box's silhouette are in view.
  const Eigen::Isometry3d X_WC = testing::LookAlongX({0.0, -0.8, 1.2}, 0.3, 0.45);
  const CameraFrame frame = camera.Render(X_WC, testing::FlatLighting(), 1);
  int box_pixels = 0, mismatches = 0;
  for (int v = 0; v < pinhole.height_px; ++v) {
    for (int u = 0; u < pinhole.width_px; ++u) {
      const testing::Hit hit = testing::CastPixel(faces, pinhole, X_WC, u, v);
      const std::size_t i = static_cast<std::size_t>(v) * pinhole.width_px + u;
      if (hit.instance_id == 7) ++box_pixels;
      const bool same = frame.instance_ids[i] == hit.instance_id &&
                        std::abs(frame.depth_m[i] - hit.depth_m) <= 0.01;
      if (!same) ++mismatches;
    }
  }
  CHECK(box_pixels > pinhole.width_px * pinhole.height_px / 10);
  // Only pixel centres on the box's own edges may go either way.
  CHECK(mismatches <= 2 * (pinhole.width_px + pinhole.height_px) / 10);
}

TEST_CASE("a camera inside a closed box sees its inside, not the sky", "[osmesa]") {
  const std::vector<Quad> faces = BoxFaces({-2.0, -2.0, -1.0}, {4.0, 4.0, 3.0}, 9);
  const Mesh room = MeshOf(faces, 9);
  REQUIRE(IsClosedOutwardMesh(room));
  const PinholeModel pinhole = testing::TestPinhole();
  OsmesaCamera camera = testing::MakeCamera(SceneOfMesh(room), pinhole);
  const CameraFrame frame =
      camera.Render(testing::LookAlongX({0.0, 0.0, 0.0}, 0.4, 0.2), testing::FlatLighting(), 2);
  for (std::size_t i = 0; i < frame.instance_ids.size(); ++i) {
    INFO("pixel " << i);
    REQUIRE(frame.instance_ids[i] == 9u);
  }
}

}  // namespace
}  // namespace vireloc::render
