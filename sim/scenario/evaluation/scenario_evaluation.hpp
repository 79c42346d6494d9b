// The evaluation: the only code that holds the add-on's and the localizer's answers
// against ground truth. Turns what an attempt produced into its AttemptRecord
// (errors, rank of the accepted guess, success).
#pragma once

#include "sim/scenario/evaluation/scenario_metrics.hpp"
#include "sim/scenario/session/relocalization_session.hpp"

namespace vireloc::sim {

// `window`: the localizer's, which a guess must fall in to count as within it.
AttemptRecord EvaluateAttempt(const AttemptOutput& output, const LocalizerWindow& window);

}  // namespace vireloc::sim
