#include "sim/world/asset_import.hpp"

#include <algorithm>
#include <cctype>
#include <limits>

#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "sim/world/texture_image.hpp"

namespace vireloc::sim {
namespace {

// An assimp stream over one ZIP member held in memory.
class BufferStream : public Assimp::IOStream {
 public:
  explicit BufferStream(std::vector<std::uint8_t> bytes) : bytes_(std::move(bytes)) {}
  size_t Read(void* buffer, size_t size, size_t count) override {
    if (size == 0) return 0;
    const size_t items = std::min(count, (bytes_.size() - position_) / size);
    std::copy_n(bytes_.data() + position_, items * size, static_cast<std::uint8_t*>(buffer));
    position_ += items * size;
    return items;
  }
  size_t Write(const void*, size_t, size_t) override { return 0; }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    size_t target = offset;
    if (origin == aiOrigin_CUR) target = position_ + offset;
    if (origin == aiOrigin_END) target = bytes_.size() - std::min(offset, bytes_.size());
    if (target > bytes_.size()) return aiReturn_FAILURE;
    position_ = target;
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return position_; }
  size_t FileSize() const override { return bytes_.size(); }
  void Flush() override {}

 private:
  std::vector<std::uint8_t> bytes_;
  size_t position_ = 0;
};

// Lets assimp open the OBJ and its MTL files inside the ZIP.
class ZipIOSystem : public Assimp::IOSystem {
 public:
  explicit ZipIOSystem(const ZipArchive& archive) : archive_(archive) {}
  bool Exists(const char* file) const override { return archive_.Contains(file); }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (mode != nullptr && (mode[0] == 'w' || mode[0] == 'a')) return nullptr;
    auto bytes = archive_.Read(file);
    if (!bytes) return nullptr;
    return new BufferStream(std::move(bytes).value());
  }
  void Close(Assimp::IOStream* file) override { delete file; }

 private:
  const ZipArchive& archive_;
};

std::string FolderOf(const std::string& member) {
  const auto slash = member.rfind('/');
  return slash == std::string::npos ? std::string() : member.substr(0, slash + 1);
}

render::Material ConvertMaterial(const aiMaterial& source) {
  render::Material material;
  aiColor3D color(0.7f, 0.7f, 0.7f);
  if (source.Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) {
    material.diffuse_rgb = Eigen::Vector3f(color.r, color.g, color.b);
  }
  aiColor3D specular(0.0f, 0.0f, 0.0f);
  if (source.Get(AI_MATKEY_COLOR_SPECULAR, specular) == AI_SUCCESS) {
    material.specular = std::clamp((specular.r + specular.g + specular.b) / 3.0f, 0.0f, 1.0f);
  }
  float shininess = 0.0f;
  if (source.Get(AI_MATKEY_SHININESS, shininess) == AI_SUCCESS && shininess > 0.0f) {
    material.shininess = std::clamp(shininess, 1.0f, 128.0f);
  }
  aiColor3D emissive(0.0f, 0.0f, 0.0f);
  if (source.Get(AI_MATKEY_COLOR_EMISSIVE, emissive) == AI_SUCCESS) {
    material.emissive_rgb = Eigen::Vector3f(emissive.r, emissive.g, emissive.b);
  }
  return material;
}

// Loads every material's diffuse texture once; a texture the ZIP lacks leaves the
// material untextured and is noted on the asset.
void ConvertMaterials(const aiScene& scene, const ZipArchive& archive, const FurnitureEntry& entry,
                      int max_texture_side_px, Asset& asset) {
  std::map<std::string, int> texture_by_member;
  const std::string folder = FolderOf(entry.model_path);
  for (unsigned i = 0; i < scene.mNumMaterials; ++i) {
    render::Material material = ConvertMaterial(*scene.mMaterials[i]);
    aiString texture_path;
    if (scene.mMaterials[i]->GetTexture(aiTextureType_DIFFUSE, 0, &texture_path) == AI_SUCCESS) {
      // Some MTL files carry trailing tabs or spaces after the file name.
      std::string file = texture_path.C_Str();
      while (!file.empty() && std::isspace(static_cast<unsigned char>(file.back()))) file.pop_back();
      const std::string member = ZipArchive::NormalizeMemberName(folder + file);
      auto known = texture_by_member.find(member);
      if (known == texture_by_member.end()) {
        int index = -1;
        if (auto bytes = archive.Read(member); bytes) {
          auto texture = DecodeTexture(*bytes, max_texture_side_px, archive.path() + ": " + member);
          if (texture) {
            index = static_cast<int>(asset.textures.size());
            asset.textures.push_back(std::move(texture).value());
          } else {
            asset.notes.push_back(texture.message());
          }
        } else {
          asset.notes.push_back(bytes.message());
        }
        known = texture_by_member.emplace(member, index).first;
      }
      material.texture = known->second;
      // OBJ exporters often leave Kd dark next to a map_Kd; SweetHome3D shows the map as is.
      if (material.texture >= 0) material.diffuse_rgb = Eigen::Vector3f::Ones();
    }
    asset.materials.push_back(material);
  }
  if (asset.materials.empty()) asset.materials.emplace_back();
}

void AppendMesh(const aiMesh& source, Asset& asset) {
  if ((source.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0 || source.mNumVertices == 0) return;
  AssetMesh mesh;
  mesh.material = std::min<int>(static_cast<int>(source.mMaterialIndex),
                                static_cast<int>(asset.materials.size()) - 1);
  for (unsigned v = 0; v < source.mNumVertices; ++v) {
    const aiVector3D& p = source.mVertices[v];
    mesh.positions_O.emplace_back(p.x, p.y, p.z);
    if (source.HasNormals()) {
      const aiVector3D& n = source.mNormals[v];
      mesh.normals_O.emplace_back(n.x, n.y, n.z);
    }
    if (source.HasTextureCoords(0)) {
      const aiVector3D& t = source.mTextureCoords[0][v];
      mesh.uvs.emplace_back(t.x, t.y);
    }
  }
  for (unsigned f = 0; f < source.mNumFaces; ++f) {
    const aiFace& face = source.mFaces[f];
    if (face.mNumIndices != 3) continue;
    for (int k = 0; k < 3; ++k) mesh.indices.push_back(face.mIndices[k]);
  }
  if (mesh.normals_O.size() != mesh.positions_O.size()) mesh.normals_O.clear();
  if (!mesh.indices.empty()) asset.meshes.push_back(std::move(mesh));
}

// Rotates the raw model into O and stretches each axis to the catalog size, with the
// footprint centred on the origin and the bottom at z = 0.
void SizeToCatalog(const FurnitureEntry& entry, Asset& asset) {
  const Eigen::Matrix3d model_rotation =
      entry.model_rotation.value_or(Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d R_OM = SweetHomeToAssetFrame() * model_rotation;
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d high = -low;
  for (const AssetMesh& mesh : asset.meshes) {
    for (const Eigen::Vector3f& p : mesh.positions_O) {
      const Eigen::Vector3d q = R_OM * p.cast<double>();
      low = low.cwiseMin(q);
      high = high.cwiseMax(q);
    }
  }
  if (asset.meshes.empty()) return;
  // O axes: x = depth, y = width, z = height.
  const Eigen::Vector3d target_m(entry.depth_cm / 100.0, entry.width_cm / 100.0,
                                 entry.height_cm / 100.0);
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  for (int axis = 0; axis < 3; ++axis) {
    const double extent = high[axis] - low[axis];
    if (extent > 1e-9 && target_m[axis] > 0.0) scale[axis] = target_m[axis] / extent;
  }
  const Eigen::Vector3d anchor(0.5 * (low.x() + high.x()), 0.5 * (low.y() + high.y()), low.z());
  const Eigen::Matrix3d normal_map = scale.cwiseInverse().asDiagonal() * R_OM;
  for (AssetMesh& mesh : asset.meshes) {
    for (Eigen::Vector3f& p : mesh.positions_O) {
      p = (scale.asDiagonal() * (R_OM * p.cast<double>() - anchor)).cast<float>();
    }
    for (Eigen::Vector3f& n : mesh.normals_O) {
      n = (normal_map * n.cast<double>()).normalized().cast<float>();
    }
  }
  asset.min_O = (scale.asDiagonal() * (low - anchor)).eval();
  asset.max_O = (scale.asDiagonal() * (high - anchor)).eval();
}

}  // namespace

Eigen::Matrix3d SweetHomeToAssetFrame() {
  Eigen::Matrix3d R;
  // x_O = z_model (front), y_O = x_model, z_O = y_model (up): a proper rotation.
  R << 0, 0, 1,
       1, 0, 0,
       0, 1, 0;
  return R;
}

Result<Asset> ImportAsset(const ZipArchive& archive, const FurnitureEntry& entry,
                          int max_texture_side_px) {
  Assimp::Importer importer;
  importer.SetIOHandler(new ZipIOSystem(archive));  // the importer owns and deletes it
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_LINE | aiPrimitiveType_POINT);
  const unsigned flags = aiProcess_Triangulate | aiProcess_GenNormals | aiProcess_SortByPType |
                         aiProcess_PreTransformVertices | aiProcess_JoinIdenticalVertices;
  const aiScene* scene = importer.ReadFile(entry.model_path, flags);
  const std::string where = archive.path() + ": model '" + entry.model_path + "' of '" +
                            entry.catalog_id + "'";
  if (scene == nullptr) {
    return Status::Error(where + ": assimp cannot read it: " + importer.GetErrorString());
  }
  Asset asset;
  asset.entry = entry;
  ConvertMaterials(*scene, archive, entry, max_texture_side_px, asset);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) AppendMesh(*scene->mMeshes[m], asset);
  if (asset.meshes.empty()) return Status::Error(where + ": no triangles");
  SizeToCatalog(entry, asset);
  return asset;
}

std::size_t Asset::TriangleCount() const {
  std::size_t n = 0;
  for (const AssetMesh& mesh : meshes) n += mesh.indices.size() / 3;
  return n;
}

}  // namespace vireloc::sim
