// Posters on a generated scene's walls, as many as a density asks: posters per 10 m of
// the wall faces the layout marked usable (openings left out). Real offices, labs and
// halls have few; the shipped scenes, tuned for the add-on, have many (the office about
// 5 per 10 m), which is what this knob lets a study take away.
//
// A poster goes where nothing stands in front of it within half a metre at its height
// (a cabinet would hide it from the robot), clear of openings, wall ends and the other
// posters. When the walls are too crowded for the count, fewer are hung and the result
// says so.
#pragma once

#include <string>
#include <vector>

#include "sim/world/generator/layout_canvas.hpp"
#include "sim/world/generator/seeded_random.hpp"

namespace vireloc::sim {

struct PosterStats {
  double wall_length_m = 0.0;  // usable face length the density applies to
  int wanted = 0;              // round(density * wall_length_m / 10)
  int hung = 0;
};

PosterStats HangPosters(LayoutCanvas& canvas, const std::vector<std::string>& photo_materials,
                        double posters_per_10m, SeededRandom& rng);

}  // namespace vireloc::sim
