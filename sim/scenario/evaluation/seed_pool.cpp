#include "sim/scenario/evaluation/seed_pool.hpp"

namespace vireloc::sim {
namespace {

std::optional<ReconstructionMetrics> PoolReconstruction(const std::vector<RunResult>& runs) {
  std::optional<ReconstructionMetrics> pooled;
  for (const RunResult& run : runs) {
    const auto& r = run.metrics.object_reconstruction;
    if (!r) continue;
    if (!pooled) pooled.emplace();
    pooled->eligible += r->eligible;
    pooled->within += r->within;
    pooled->map_objects += r->map_objects;
    pooled->ghosts += r->ghosts;
  }
  if (pooled)
    pooled->within_share =
        pooled->eligible > 0 ? static_cast<double>(pooled->within) / pooled->eligible : NAN;
  return pooled;
}

}  // namespace

RunResult PoolSeeds(const ScenarioSpec& spec, const std::vector<RunResult>& runs) {
  RunResult pooled = runs.front();  // identification, mapping stats and notes of the first seed
  pooled.attempts.clear();
  pooled.timing_ms.clear();
  for (const RunResult& run : runs) {
    pooled.attempts.insert(pooled.attempts.end(), run.attempts.begin(), run.attempts.end());
    for (const auto& [stage, ms] : run.timing_ms) pooled.timing_ms[stage] += ms;
  }
  pooled.metrics = ComputeMetrics(pooled.attempts, spec.features);
  pooled.metrics.object_reconstruction = PoolReconstruction(runs);
  pooled.thresholds = EvaluateThresholds(pooled.metrics, spec.thresholds);
  pooled.notes = {"pooled over " + std::to_string(runs.size()) +
                  " seeds: every rate, distribution and threshold "
                  "counts all their attempts; mapping facts are the first seed's"};
  return pooled;
}

nlohmann::json PooledSummaryJson(const RunResult& pooled, const std::vector<RunResult>& runs) {
  nlohmann::json summary = SummaryJson(pooled);
  nlohmann::json seeds = nlohmann::json::array(), per_seed = nlohmann::json::array();
  for (const RunResult& run : runs) {
    seeds.push_back(run.seed);
    per_seed.push_back({{"seed", run.seed},
                        {"outputs", "seed_" + std::to_string(run.seed) + "/"},
                        {"attempts", run.metrics.attempts},
                        {"success_rate", run.metrics.success_rate},
                        {"wrong_accept_rate", run.metrics.wrong_accept_rate},
                        {"all_thresholds_pass", run.AllThresholdsPass()}});
  }
  summary["seed"] = nullptr;  // a pool has no one seed
  summary["seeds"] = seeds;
  summary["per_seed"] = per_seed;
  return summary;
}

}  // namespace vireloc::sim
