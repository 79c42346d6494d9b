// One scenario over several seeds (`vireloc run --seeds 1,2,3`): every attempt of every
// seed pooled into one result, so a rate is counted over all attempts and its 95 %
// Wilson interval narrows with them; the thresholds hold or fail on the pool.
#pragma once

#include <string>
#include <vector>

#include "nlohmann/json.hpp"
#include "sim/scenario/evaluation/run_result.hpp"
#include "sim/scenario/spec/scenario_spec.hpp"

namespace vireloc::sim {

// `runs` are the same scenario at different seeds (at least one), in seed order.
// Object reconstruction pools its counts (eligible, within, map objects, ghosts).
RunResult PoolSeeds(const ScenarioSpec& spec, const std::vector<RunResult>& runs);

// SummaryJson of the pool, plus "seeds" and "per_seed" (each seed's own headline rates
// and where its full outputs are: "seed_<N>/").
nlohmann::json PooledSummaryJson(const RunResult& pooled, const std::vector<RunResult>& runs);

}  // namespace vireloc::sim
