#include "sim/world/scene_assembly.hpp"

#include <cmath>
#include <limits>
#include <map>

#include "sim/world/asset_library.hpp"
#include "sim/world/floor_plan_mesh.hpp"
#include "sim/world/surface_textures.hpp"

namespace vireloc::sim {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr std::uint32_t kMaxInstanceId = 65535;  // the id image is 16-bit

class SceneAssembler {
 public:
  SceneAssembler(const SceneDescription& scene, const std::string& source, const WorldOptions& options)
      : scene_(scene),
        source_(source),
        surface_options_{options.wallpaper_dir, options.max_photo_side_px, options.procedural_side_px},
        assets_(AssetLibraryOptions{options.furniture_dir, options.max_asset_texture_side_px}) {}

  Result<AssembledScene> Run() {
    for (std::size_t i = 0; i < scene_.floors.size(); ++i) {
      const FloorArea& area = scene_.floors[i];
      if (Status s = AddGenerated(PolygonMesh(area.polygon_m, area.z_m, true, TileOf(area.material)),
                                  area.material, "floor_" + std::to_string(i), "floor");
          !s.ok()) return s;
    }
    for (std::size_t i = 0; i < scene_.ceilings.size(); ++i) {
      const FloorArea& area = scene_.ceilings[i];
      if (Status s = AddGenerated(PolygonMesh(area.polygon_m, area.z_m, false, TileOf(area.material)),
                                  area.material, "ceiling_" + std::to_string(i), "ceiling");
          !s.ok()) return s;
    }
    for (std::size_t i = 0; i < scene_.walls.size(); ++i) {
      const auto boxes = WallBoxes(scene_.walls[i]);
      result_.obstacles.insert(result_.obstacles.end(), boxes.begin(), boxes.end());
      if (Status s = AddGenerated(BoxesMesh(boxes, TileOf(scene_.walls[i].material), true),
                                  scene_.walls[i].material, "wall_" + std::to_string(i), "wall");
          !s.ok()) return s;
    }
    if (Status s = AddBlocks(scene_.pillars, "pillar"); !s.ok()) return s;
    if (Status s = AddBlocks(scene_.buildings, "building"); !s.ok()) return s;
    for (const Poster& poster : scene_.posters) {
      if (Status s = AddGenerated(PosterMesh(poster), poster.material, poster.name, "poster"); !s.ok()) return s;
    }
    for (const Lane& lane : scene_.lanes) {
      if (lane.material.empty()) continue;
      if (Status s = AddGenerated(LaneMesh(lane, TileOf(lane.material)), lane.material, lane.name, "road");
          !s.ok()) return s;
    }
    for (const LampSpec& lamp : scene_.lamps) {
      if (Status s = AddFixture(lamp); !s.ok()) return s;
    }
    for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
      if (Status s = AddObject(scene_.objects[i], i); !s.ok()) return s;
    }
    CollectCredits();
    return std::move(result_);
  }

 private:
  double TileOf(const std::string& material_name) const {
    for (const SurfaceMaterial& m : scene_.materials) {
      if (m.name == material_name) return m.tile_m;
    }
    return 1.0;
  }

  // The render material of a scene material, made (and its texture loaded) on first use.
  Result<int> SurfaceMaterialIndex(const std::string& name) {
    if (auto it = surface_materials_.find(name); it != surface_materials_.end()) return it->second;
    const SurfaceMaterial* material = nullptr;
    for (const SurfaceMaterial& m : scene_.materials) {
      if (m.name == name) material = &m;
    }
    if (material == nullptr) return Status::Error(source_ + ": material '" + name + "' is not defined");
    auto texture = SurfaceTexture(*material, surface_options_);
    if (!texture) return Status::Error(source_ + ": materials." + name + ": " + texture.message());
    render::Material out;
    out.diffuse_rgb = material->color_rgb;
    out.specular = material->specular;
    out.emissive_rgb = material->emissive_rgb;
    if (texture->has_value()) {
      out.texture = static_cast<int>(result_.geometry.textures.size());
      result_.geometry.textures.push_back(std::move(**texture));
    }
    const int index = static_cast<int>(result_.geometry.materials.size());
    result_.geometry.materials.push_back(out);
    surface_materials_[name] = index;
    return index;
  }

  Result<std::uint32_t> NextId(const std::string& what) {
    if (next_id_ > kMaxInstanceId) {
      return Status::Error(source_ + ": " + what + ": more than 65535 instances (the id image is 16-bit)");
    }
    return next_id_++;
  }

  static void BoxOf(const render::Mesh& mesh, SceneObject& object) {
    Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::max()), high = -low;
    for (const Eigen::Vector3f& p : mesh.positions_W) {
      low = low.cwiseMin(p.cast<double>());
      high = high.cwiseMax(p.cast<double>());
    }
    if (mesh.positions_W.empty()) low = high = Eigen::Vector3d::Zero();
    object.center_W_m = 0.5 * (low + high);
    object.size_W_m = high - low;
    object.size_O_m = object.size_W_m;
    object.X_WO = Pose::Identity();
    object.X_WO.translation() = object.center_W_m;
  }

  Status AddGenerated(render::Mesh mesh, const std::string& material, const std::string& name,
                      const std::string& label) {
    auto id = NextId(name);
    if (!id) return id.status();
    auto material_index = SurfaceMaterialIndex(material);
    if (!material_index) return material_index.status();
    mesh.material = *material_index;
    mesh.instance_id = *id;
    SceneObject object;
    object.instance_id = *id;
    object.name = name;
    object.label = label;
    BoxOf(mesh, object);
    result_.objects.push_back(object);
    result_.geometry.meshes.push_back(std::move(mesh));
    return Status::Ok();
  }

  Status AddBlocks(const std::vector<Block>& blocks, const std::string& label) {
    for (const Block& block : blocks) {
      const OrientedBox box = BlockBox(block);
      result_.obstacles.push_back(box);
      render::Mesh sides = BoxesMesh({box}, TileOf(block.material), block.roof_material == block.material);
      if (Status s = AddGenerated(std::move(sides), block.material, block.name, label); !s.ok()) return s;
      if (block.roof_material != block.material) {
        // The roof shares the block's instance id: it is the same thing to a detector.
        render::Mesh top = BoxTopMesh(box, TileOf(block.roof_material));
        auto roof_material = SurfaceMaterialIndex(block.roof_material);
        if (!roof_material) return roof_material.status();
        top.material = *roof_material;
        top.instance_id = result_.objects.back().instance_id;
        result_.geometry.meshes.push_back(std::move(top));
      }
    }
    return Status::Ok();
  }

  Status AddFixture(const LampSpec& lamp) {
    if (!lamp.fixture) return Status::Ok();
    if (fixture_material_ < 0) {
      render::Material panel;
      panel.diffuse_rgb = Eigen::Vector3f(0.95f, 0.95f, 0.92f);
      panel.specular = 0.3f;
      fixture_material_ = static_cast<int>(result_.geometry.materials.size());
      result_.geometry.materials.push_back(panel);
    }
    OrientedBox box;
    const double side_m = lamp.kind == LampKindSpec::kSpot ? 0.2 : 0.6;
    box.center_m = lamp.position_m.head<2>();
    box.size_m = Eigen::Vector3d(side_m, side_m, 0.03);
    box.z_min_m = lamp.position_m.z() + 0.02;  // just above the light so it does not shade it
    render::Mesh mesh = BoxesMesh({box}, 1.0, true);
    auto id = NextId(lamp.name);
    if (!id) return id.status();
    mesh.material = fixture_material_;
    mesh.instance_id = *id;
    SceneObject object;
    object.instance_id = *id;
    object.name = lamp.name;
    object.label = "lamp";
    BoxOf(mesh, object);
    result_.objects.push_back(object);
    result_.geometry.meshes.push_back(std::move(mesh));
    return Status::Ok();
  }

  // The asset's materials and textures go into the geometry once; instances share them.
  int AssetMaterialOffset(const Asset& asset) {
    if (auto it = asset_material_offset_.find(asset.reference); it != asset_material_offset_.end()) {
      return it->second;
    }
    const int texture_offset = static_cast<int>(result_.geometry.textures.size());
    result_.geometry.textures.insert(result_.geometry.textures.end(), asset.textures.begin(), asset.textures.end());
    const int offset = static_cast<int>(result_.geometry.materials.size());
    for (render::Material material : asset.materials) {
      if (material.texture >= 0) material.texture += texture_offset;
      result_.geometry.materials.push_back(material);
    }
    asset_material_offset_[asset.reference] = offset;
    return offset;
  }

  Status AddObject(const PlacedObject& placed, std::size_t index) {
    const std::string where = source_ + ": objects[" + std::to_string(index) + "] '" + placed.name + "'";
    auto asset = assets_.Get(placed.asset);
    if (!asset) return Status::Error(where + ": " + asset.message());
    auto id = NextId(placed.name);
    if (!id) return id.status();
    const Asset& model = **asset;
    const double elevation_m = placed.elevation_m.value_or(model.entry.elevation_cm / 100.0);
    Pose X_WF = Pose::Identity();  // F: the asset's footprint frame, scaled
    X_WF.translation() = Eigen::Vector3d(placed.position_m.x(), placed.position_m.y(), elevation_m);
    X_WF.linear() = Eigen::AngleAxisd(placed.yaw_deg * kDegToRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3f R_WF = X_WF.linear().cast<float>();
    const Eigen::Vector3f t_WF = X_WF.translation().cast<float>();
    const float scale = static_cast<float>(placed.scale);
    const int material_offset = AssetMaterialOffset(model);
    for (const AssetMesh& part : model.meshes) {
      render::Mesh mesh;
      mesh.positions_W.reserve(part.positions_O.size());
      for (const Eigen::Vector3f& p : part.positions_O) mesh.positions_W.push_back(R_WF * (scale * p) + t_WF);
      mesh.normals_W.reserve(part.normals_O.size());
      for (const Eigen::Vector3f& n : part.normals_O) mesh.normals_W.push_back(R_WF * n);
      mesh.uvs = part.uvs;
      mesh.indices = part.indices;
      mesh.material = material_offset + part.material;
      mesh.instance_id = *id;
      result_.geometry.meshes.push_back(std::move(mesh));
    }
    RecordObject(placed, model, X_WF, *id);
    instances_[placed.asset] += 1;
    return Status::Ok();
  }

  void RecordObject(const PlacedObject& placed, const Asset& model, const Pose& X_WF, std::uint32_t id) {
    const Eigen::Vector3d min_F = placed.scale * model.min_O, max_F = placed.scale * model.max_O;
    SceneObject object;
    object.instance_id = id;
    object.name = placed.name;
    object.label = placed.label;
    object.asset = placed.asset;
    object.detectable = placed.detectable;
    object.X_WO = X_WF;
    object.X_WO.translation() = X_WF * (0.5 * (min_F + max_F));
    object.size_O_m = max_F - min_F;
    const Eigen::Matrix3d R = X_WF.linear();
    object.center_W_m = object.X_WO.translation();
    object.size_W_m = R.cwiseAbs() * object.size_O_m;
    result_.objects.push_back(object);
    if (placed.obstacle) {
      OrientedBox box;
      box.center_m = object.center_W_m.head<2>();
      box.yaw_rad = placed.yaw_deg * kDegToRad;
      box.size_m = object.size_O_m;
      box.z_min_m = object.center_W_m.z() - 0.5 * object.size_O_m.z();
      result_.obstacles.push_back(box);
    }
  }

  void CollectCredits() {
    for (const auto& [reference, asset] : assets_.loaded()) {
      AssetCredit credit;
      credit.reference = reference;
      credit.name = asset->entry.name;
      credit.creator = asset->entry.creator;
      credit.license = asset->license;
      credit.triangles = asset->TriangleCount();
      credit.instances = instances_[reference];
      result_.credits.push_back(credit);
    }
  }

  const SceneDescription& scene_;
  const std::string& source_;
  SurfaceTextureOptions surface_options_;
  AssetLibrary assets_;
  AssembledScene result_;
  std::map<std::string, int> surface_materials_;
  std::map<std::string, int> asset_material_offset_;
  std::map<std::string, int> instances_;
  int fixture_material_ = -1;
  std::uint32_t next_id_ = 1;
};

}  // namespace

Result<AssembledScene> AssembleScene(const SceneDescription& scene, const std::string& source,
                                     const WorldOptions& options) {
  return SceneAssembler(scene, source, options).Run();
}

}  // namespace vireloc::sim
