// The catalog of one SweetHome3D furniture pack (a .sh3f ZIP): what each model is,
// where its OBJ lives inside the ZIP and its real size. Loading the meshes is
// asset_library's job; this file only reads PluginFurnitureCatalog.properties.
//
// Scene files name a model as "<pack>#<key>": the pack file's stem and the part of
// the catalog id after its last '#', e.g. "BlendSwap-CC-0#armchair" for catalog id
// "Blend Swap CC-0#armchair" in BlendSwap-CC-0.sh3f.
#pragma once

#include <map>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "vireloc/status.hpp"

namespace vireloc::sim {

struct FurnitureEntry {
  std::string key;         // "armchair"
  std::string catalog_id;  // "Blend Swap CC-0#armchair"
  std::string name;        // "Armchair"
  std::string category;    // "Office"
  std::string tags;        // "Blend Swap, Seat": comma-separated, may be empty
  std::string creator;     // model author, for the credits
  std::string model_path;  // member inside the ZIP, no leading '/'
  double width_cm = 0.0;   // along the model's x axis (SweetHome3D, y up)
  double depth_cm = 0.0;   // along the model's z axis
  double height_cm = 0.0;  // along the model's y axis
  double elevation_cm = 0.0;
  // SweetHome3D's modelRotation: applied to the raw model before it is sized.
  std::optional<Eigen::Matrix3d> model_rotation;
};

struct FurnitureCatalog {
  std::string pack;     // file stem, "BlendSwap-CC-0"
  std::string license;  // the pack's license line
  std::map<std::string, FurnitureEntry> entries;  // by key
};

// Parses the Java .properties text of a pack. `source` names the file in errors.
Result<FurnitureCatalog> ParseFurnitureCatalog(const std::string& properties_text,
                                               const std::string& pack,
                                               const std::string& source);

// Splits "<pack>#<key>"; an error says what a reference must look like.
Result<std::pair<std::string, std::string>> SplitAssetReference(const std::string& reference);

}  // namespace vireloc::sim
