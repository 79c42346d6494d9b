// The layouts the scene generator knows, one per kind of place: what each builds (its
// rooms, rows and furniture, in kind_*.cpp) and the frame it builds in (its typical
// size and height, surfaces and lamps). scene_generator.cpp runs them; the parts they
// share are in layout_parts.hpp.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/world/generator/lamp_grid.hpp"
#include "sim/world/generator/layout_canvas.hpp"
#include "sim/world/generator/model_catalog.hpp"
#include "sim/world/generator/surface_palette.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

// What a layout works with. `notes` collects what it left out and why (a row that did
// not fit, a role the catalog lacks), for the scene's header.
struct LayoutContext {
  LayoutCanvas& canvas;
  const ModelCatalog& catalog;
  SeededRandom& rng;
  std::vector<std::string>& notes;
  // What the layout built, for the scene's description ("2 meeting rooms, 24 desks").
  std::vector<std::string> summary;
};

struct KindProfile {
  Eigen::Vector2d min_size_m;  // the smallest hall the layout works in (--size below: bad input)
  Eigen::Vector2d max_size_m;
  Eigen::Vector2d typical_min_m;  // a seed draws its size from typical_min..typical_max
  Eigen::Vector2d typical_max_m;
  double min_ceiling_m = 2.8;
  double max_ceiling_m = 3.2;
  double wall_thickness_m = 0.2;
  SurfaceStyle floor, ceiling, wall;
  LampGridOptions lamps;
  std::function<Status(LayoutContext&)> lay_out;
};

KindProfile OfficeProfile();
KindProfile LabProfile();
KindProfile WarehouseProfile();

}  // namespace vireloc::sim
