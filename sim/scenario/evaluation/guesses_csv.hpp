// guesses.csv: one row per ranked guess of every attempt, with what its credibility was
// computed from and whether it lay within the localizer's window of the truth. Written
// by every run; read back by `vireloc credibility fit` to fit a CredibilityModel.
#pragma once

#include <string>
#include <vector>

#include "sim/scenario/evaluation/scenario_metrics.hpp"
#include "vireloc/credibility.hpp"

namespace vireloc::sim {

constexpr const char* kGuessesCsvHeader =
    "attempt,rank,source,camera,metric,heading_known,matches,inliers,score,views,corroborated,"
    "view_agreement,rival_share,map_share,credibility,error_m,error_deg,within_"
    "window";

std::string GuessesCsv(const std::vector<AttemptRecord>& attempts);

// The samples of a guesses.csv (the guess's evidence and its outcome). Errors name the
// file and line: another header, a row of the wrong width, a cell that is not a number.
Result<std::vector<CredibilitySample>> ReadGuessesCsv(const std::string& path);

}  // namespace vireloc::sim
