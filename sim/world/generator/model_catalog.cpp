#include "sim/world/generator/model_catalog.hpp"

#include <algorithm>
#include <cctype>

#include "sim/world/asset_library.hpp"

namespace vireloc::sim {
namespace {

struct SizeRange {
  double min_cm = 0.0;
  double max_cm = 1e9;
  bool Holds(double value_cm) const { return value_cm >= min_cm && value_cm <= max_cm; }
};

// Which catalog entries fill a role. Words match anywhere in the entry's name, key or
// tags, case-insensitively; the size ranges keep out models that carry the right word
// but would look wrong in the part they play (a children's desk, a 2 m deep corner sofa).
struct RoleRule {
  ModelRole role;
  const char* label;
  std::vector<std::string> categories;  // empty: any category
  std::vector<std::string> any_words;   // at least one must appear
  std::vector<std::string> no_words;    // none may appear
  SizeRange width, depth, height;
  // The OBJ's size: 20-60 bytes a triangle, so 1.2 MB is at most ~50k triangles.
  double max_model_mb = 1.2;
};

// Models a scene holds dozens of (desks, chairs, benches) are kept below ~10k triangles,
// so a generated scene has about the triangles of a shipped one (the office: 276k).
constexpr double kRepeated_mb = 0.3;

const std::vector<std::string> kNotForWork = {"kids", "children", "child", "baby", "toy"};

std::vector<std::string> With(std::vector<std::string> words,
                              const std::vector<std::string>& more) {
  words.insert(words.end(), more.begin(), more.end());
  return words;
}

const std::vector<RoleRule>& Rules() {
  static const std::vector<RoleRule> rules = {
      {ModelRole::kDesk,
       "desk",
       {"Office"},
       {"desk", "table"},
       With({"technical"}, kNotForWork),
       {100, 200},
       {50, 100},
       {70, 110},
       kRepeated_mb},
      {ModelRole::kChair,
       "chair",
       {"Office", "Living room", "Kitchen"},
       {"chair"},
       With({"arm", "rocking", "relax", "deck", "folding", "antique", "ryokan", "rattan", "sitting",
             "stool"},
            kNotForWork),
       {38, 70},
       {40, 70},
       {75, 110},
       kRepeated_mb},
      {ModelRole::kDeskChair,
       "chair",
       {"Office"},
       {"chair", "seat"},
       With({"arm"}, kNotForWork),
       {38, 70},
       {40, 70},
       {75, 110},
       0.5},
      {ModelRole::kStool,
       "chair",
       {},
       {"stool"},
       kNotForWork,
       {30, 60},
       {30, 65},
       {60, 115},
       kRepeated_mb},
      {ModelRole::kMeetingTable,
       "table",
       {"Office", "Living room"},
       {"table"},
       With({"coffee", "bedside", "dressing", "changing", "pool", "football", "tablecloth",
             "television", "tv", "bar", "lamp", "trestles", "folding"},
            kNotForWork),
       {140, 260},
       {80, 130},
       {70, 80}},
      {ModelRole::kLabBench,
       "table",
       {"Office", "Living room", "Kitchen"},
       {"table", "island"},
       With({"coffee", "bedside", "dressing", "changing", "pool", "football", "tablecloth",
             "television", "tv", "round", "bar", "cafe", "glass", "lamp", "dining", "dinner"},
            kNotForWork),
       {120, 220},
       {60, 125},
       {72, 102},
       kRepeated_mb},
      {ModelRole::kCabinet,
       "cabinet",
       {},
       {"cabinet", "bookcase", "cupboard", "wardrobe", "drawer", "dresser", "filing"},
       With({"upper", "corner", "sink", "television", "tv", "glass", "bedside", "medicine", "towel",
             "hood"},
            kNotForWork),
       {35, 260},
       {30, 70},
       {60, 240},
       0.6},
      {ModelRole::kShelf,
       "cabinet",
       {},
       {"shelves", "shelf", "shelving", "bookcase"},
       With({"towel", "clothes", "upper", "tv", "television", "contemporary"}, kNotForWork),
       {40, 260},
       {25, 60},
       {100, 240}},
      {ModelRole::kPlant,
       "plant",
       {"Living room", "Office"},
       {"plant", "ficus", "yucca", "bonsai", "bamboo", "spathiphyllum"},
       {"christmas", "spray", "flower box"},
       {25, 110},
       {25, 110},
       {40, 200},
       1.0},
      {ModelRole::kSofa,
       "sofa",
       {"Living room", "Office"},
       {"sofa", "couch"},
       {"corner", "convertible", "bed", "rattan"},
       {150, 240},
       {65, 110},
       {70, 105}},
      {ModelRole::kFridge,
       "fridge",
       {},
       {"fridge", "refrigerator"},
       {"chest"},
       {50, 100},
       {50, 100},
       {120, 220}},
      {ModelRole::kWhiteboard,
       "whiteboard",
       {},
       {"white board", "whiteboard"},
       {},
       {80, 250},
       {20, 80},
       {90, 220}},
      {ModelRole::kWaterCooler,
       "water_cooler",
       {},
       {"water cooler"},
       {},
       {20, 60},
       {20, 60},
       {90, 160}},
      {ModelRole::kDoor,
       "door",
       {"Doors and windows"},
       {"door"},
       {"glass", "garage", "double", "shower", "window", "sliding", "pane"},
       {80, 110},
       {5, 25},
       {195, 215}},
      {ModelRole::kDockDoor,
       "door",
       {"Doors and windows"},
       {"garage door"},
       {},
       {250, 600},
       {5, 40},
       {200, 450}},
      {ModelRole::kCrate,
       "crate",
       {"Miscellaneous"},
       {"crate", "box", "barrel"},
       {"locker", "lock", "medicine", "letter", "jewel", "tool", "music", "ammo"},
       {50, 120},
       {35, 120},
       {25, 100},
       0.12},
      {ModelRole::kPallet,
       "pallet",
       {"Miscellaneous"},
       {"pallet"},
       {},
       {100, 130},
       {80, 130},
       {8, 20},
       0.2},
      // Vehicles are modelled lengthwise along either axis: only the size class matters.
      {ModelRole::kForklift,
       "forklift",
       {"Vehicles"},
       {"fork lift", "forklift"},
       {},
       {80, 400},
       {80, 400},
       {150, 300}},
      {ModelRole::kVan, "van", {"Vehicles"}, {"van"}, {}, {180, 260}, {400, 650}, {180, 300}},
  };
  return rules;
}

std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool ContainsAny(const std::string& text, const std::vector<std::string>& words) {
  return std::any_of(words.begin(), words.end(),
                     [&](const std::string& word) { return text.find(word) != std::string::npos; });
}

bool Fits(const RoleRule& rule, const FurnitureEntry& entry, double model_mb) {
  if (!rule.categories.empty() && std::find(rule.categories.begin(), rule.categories.end(),
                                            entry.category) == rule.categories.end()) {
    return false;
  }
  // The key too: "largeFridge" says fridge where the name says "Large fridge" and
  // camelCase keys keep their words apart only in the name.
  const std::string words = Lower(entry.name + " | " + entry.key + " | " + entry.tags);
  if (!ContainsAny(words, rule.any_words) || ContainsAny(words, rule.no_words)) return false;
  return rule.width.Holds(entry.width_cm) && rule.depth.Holds(entry.depth_cm) &&
         rule.height.Holds(entry.height_cm) && entry.elevation_cm <= 1.0 &&
         model_mb <= rule.max_model_mb;
}

// The packs' license lines are long ("Creative Commons Attribution 3.0 United States
// license  Copyright ..."); scenes/ASSETS.md names them by their short forms.
std::string ShortLicense(const std::string& license) {
  if (license.find("ublic domain") != std::string::npos) return "CC0 (public domain)";
  if (license.find("Attribution 3.0") != std::string::npos) return "CC BY 3.0";
  return license;
}

}  // namespace

const char* ToString(ModelRole role) {
  switch (role) {
    case ModelRole::kDesk:
      return "desk";
    case ModelRole::kChair:
      return "chair";
    case ModelRole::kDeskChair:
      return "desk chair";
    case ModelRole::kStool:
      return "stool";
    case ModelRole::kMeetingTable:
      return "meeting table";
    case ModelRole::kLabBench:
      return "lab bench";
    case ModelRole::kCabinet:
      return "cabinet";
    case ModelRole::kShelf:
      return "shelf";
    case ModelRole::kPlant:
      return "plant";
    case ModelRole::kSofa:
      return "sofa";
    case ModelRole::kFridge:
      return "fridge";
    case ModelRole::kWhiteboard:
      return "whiteboard";
    case ModelRole::kWaterCooler:
      return "water cooler";
    case ModelRole::kDoor:
      return "door";
    case ModelRole::kDockDoor:
      return "dock door";
    case ModelRole::kCrate:
      return "crate";
    case ModelRole::kPallet:
      return "pallet";
    case ModelRole::kForklift:
      return "forklift";
    case ModelRole::kVan:
      return "van";
  }
  return "?";
}

Result<ModelCatalog> ModelCatalog::Load(const std::string& furniture_dir) {
  AssetLibrary library(AssetLibraryOptions{furniture_dir});
  auto packs = library.PackNames();
  if (!packs) return packs.status();
  ModelCatalog catalog;
  for (const std::string& pack : *packs) {
    auto entries = library.Catalog(pack);
    if (!entries) return entries.status();
    for (const auto& [key, entry] : (*entries)->entries) {
      ++catalog.entry_count_;
      const std::string reference = pack + "#" + key;
      auto bytes = library.ModelBytes(reference);
      if (!bytes) continue;  // a broken entry is simply not offered
      for (const RoleRule& rule : Rules()) {
        if (!Fits(rule, entry, static_cast<double>(*bytes) / 1e6)) continue;
        catalog.credits_[reference] =
            entry.name + " by " + entry.creator + ", " + ShortLicense((*entries)->license);
        catalog.by_role_[rule.role].push_back(ModelChoice{
            reference, entry.name, rule.label, entry.depth_cm / 100.0, entry.width_cm / 100.0,
            entry.height_cm / 100.0, entry.elevation_cm / 100.0});
      }
    }
  }
  for (auto& [role, models] : catalog.by_role_) {
    std::sort(models.begin(), models.end(),
              [](const ModelChoice& a, const ModelChoice& b) { return a.reference < b.reference; });
  }
  return catalog;
}

std::string ModelCatalog::Credit(const std::string& reference) const {
  const auto it = credits_.find(reference);
  return it == credits_.end() ? std::string() : it->second;
}

const std::vector<ModelChoice>& ModelCatalog::Candidates(ModelRole role) const {
  static const std::vector<ModelChoice> kNone;
  const auto it = by_role_.find(role);
  return it == by_role_.end() ? kNone : it->second;
}

Result<std::vector<ModelChoice>> ModelCatalog::Pick(ModelRole role, std::size_t count,
                                                    SeededRandom& rng) const {
  std::vector<ModelChoice> pool = Candidates(role);
  if (pool.empty()) {
    return Status::Error(std::string("the furniture catalog has no model for the role '") +
                         ToString(role) + "'");
  }
  std::vector<ModelChoice> picked;
  while (picked.size() < count && !pool.empty()) {
    const std::size_t i = rng.Index(pool.size());
    picked.push_back(pool[i]);
    pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(i));
  }
  return picked;
}

Result<ModelChoice> ModelCatalog::PickOne(ModelRole role, SeededRandom& rng) const {
  auto picked = Pick(role, 1, rng);
  if (!picked) return picked.status();
  return picked->front();
}

}  // namespace vireloc::sim
