// What the scenario file asks of the SDK, as the SDK's own options: the Mapper's
// (which pipelines, upright objects on the floor) and the Relocalizer's (pipelines,
// top_k, the merge's trust score, the primary localizer's window).
#pragma once

#include "sim/scenario/spec/scenario_spec.hpp"
#include "vireloc/mapper.hpp"
#include "vireloc/relocalizer.hpp"

namespace vireloc::sim {

MapperOptions MapperOptionsFor(const ScenarioSpec& spec);
RelocalizerOptions RelocalizerOptionsFor(const ScenarioSpec& spec);

}  // namespace vireloc::sim
