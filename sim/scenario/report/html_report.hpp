// report.html of a run: one self-contained, well-formed (XHTML-compatible) page with
// inline CSS and SVG only, so it opens offline: headline numbers, the threshold table,
// CDFs of guess and final errors, the kidnap baseline next to the add-on, and the map's
// top view with the attempts.
#pragma once

#include <string>

#include "sim/scenario/evaluation/run_result.hpp"
#include "sim/scenario/report/svg_plot.hpp"

namespace vireloc::sim {

std::string ReportHtml(const RunResult& result, const TopView& view);

}  // namespace vireloc::sim
