// The furniture the scene generator may place: every entry of every SweetHome3D pack
// in the furniture folder, sorted into roles (desk, chair, cabinet, plant, fridge ...)
// by its category, name and tags and by a plausible real size. Each role carries the
// label the simulated detector reports for it, the same names the shipped scenes use.
//
// Sizes come from the catalog (the World stretches every model to them), so the
// generator can lay out footprints without loading a mesh. Heavy models (a large OBJ)
// are left out, so a generated scene renders about as fast as a shipped one.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "sim/world/generator/seeded_random.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

enum class ModelRole {
  kDesk,
  kChair,
  kDeskChair,  // office chairs: the catalog's Office category
  kStool,
  kMeetingTable,
  kLabBench,
  kCabinet,
  kShelf,
  kPlant,
  kSofa,
  kFridge,
  kWhiteboard,
  kWaterCooler,
  kDoor,
  kDockDoor,
  kCrate,
  kPallet,
  kForklift,
  kVan,
};

const char* ToString(ModelRole role);

// One catalog model as the layout sees it: its footprint and height in metres, in the
// object frame O (x forward = the catalog's depth, y left = its width).
struct ModelChoice {
  std::string reference;  // "<pack>#<key>"
  std::string name;       // the catalog's name, for messages
  std::string label;      // what the detector reports, e.g. "chair"
  double depth_m = 0.0;   // along O's x (the model's front faces +x)
  double width_m = 0.0;   // along O's y
  double height_m = 0.0;
  double elevation_m = 0.0;  // the catalog's height above the floor
};

class ModelCatalog {
 public:
  // Reads the catalog of every .sh3f pack in `furniture_dir` (no meshes). Fails when
  // the folder has no pack or a pack is unreadable.
  static Result<ModelCatalog> Load(const std::string& furniture_dir);

  // The models fit for a role, sorted by reference; empty when none is.
  const std::vector<ModelChoice>& Candidates(ModelRole role) const;
  // `count` different models of the role (fewer when it has fewer), drawn with `rng`;
  // an error names the role when the catalog has none.
  Result<std::vector<ModelChoice>> Pick(ModelRole role, std::size_t count, SeededRandom& rng) const;
  // One model of the role.
  Result<ModelChoice> PickOne(ModelRole role, SeededRandom& rng) const;

  std::size_t entry_count() const { return entry_count_; }
  // "Name by Creator, pack license" for a reference any role offers (empty otherwise):
  // the credit a CC-BY model needs wherever a scene using it goes.
  std::string Credit(const std::string& reference) const;

 private:
  std::map<ModelRole, std::vector<ModelChoice>> by_role_;
  std::map<std::string, std::string> credits_;
  std::size_t entry_count_ = 0;
};

}  // namespace vireloc::sim
