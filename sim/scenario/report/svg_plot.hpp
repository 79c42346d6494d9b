// SVG drawings for the run report: cumulative distribution plots of errors (the
// paper's figures) and a top view of the map with the mapping path and the attempts
// coloured by error. Output is self-contained, well-formed SVG (no scripts, no
// external references), so report.html opens offline.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/session/path_geometry.hpp"

namespace vireloc::sim {

// Escapes &, <, >, " and ' for XML text and attributes.
std::string XmlEscape(const std::string& text);

struct CdfSeries {
  std::string label;
  std::string color = "#1f77b4";
  std::vector<double> values;  // infinite entries count but never reach the plot
  bool dashed = false;
};

// Empirical CDFs of each series over [0, x_max]; the y axis is the share of all
// values (so a series with missing values stays below 1).
std::string CdfSvg(const std::string& title, const std::string& x_label,
                   const std::vector<CdfSeries>& series, double x_max);

// One bin of a reliability diagram: the mean predicted probability of its members, the
// share of them that came true with its 95 % interval, and how many there were.
struct ReliabilityPoint {
  double predicted = 0, observed = 0, observed_low = 0, observed_high = 1;
  int count = 0;
};
struct ReliabilitySeries {
  std::string label;
  std::string color = "#1f77b4";
  std::vector<ReliabilityPoint> points;  // bins with members only
};

// Predicted probability (x) against observed frequency (y), both [0, 1], with the
// diagonal of perfect calibration; a dot per bin (area by count, a bar for its
// interval), the series' dots joined.
std::string ReliabilitySvg(const std::string& title, const std::vector<ReliabilitySeries>& series);

// An occupancy image for drawing (ROS convention: row 0 at the lowest y, values -1
// unknown, 0..100 occupancy), independent of the grid map class.
struct OccupancyImage {
  int width_cells = 0, height_cells = 0;
  double resolution_m = 0.05;
  Eigen::Vector2d origin_W{0, 0};  // outer corner of cell (0, 0)
  std::vector<std::int8_t> values;
};

struct TopViewObject {
  Eigen::Vector2d center_W{0, 0};
  double radius_m = 0.3;
  std::string label;
};

// A true object the reconstruction was judged on (evaluation only): a cross at its
// centre, green when a map object lies within the cut, orange with a line to the map
// object it was matched with when farther, red when none was matched.
struct TopViewTruth {
  Eigen::Vector2d center_W{0, 0};
  std::optional<Eigen::Vector2d> matched_W;  // the matched map object's centre
  bool within = false;
  std::string caption;  // hover text
};

struct TopViewAttempt {
  Eigen::Vector2d true_W{0, 0};
  std::optional<Eigen::Vector2d> guess_W;  // the add-on's top guess
  double error_m = 0;                      // colours the marker; infinite = no guess
  bool success = false;                    // the final pose was within tolerance
};

struct TopView {
  MapBounds bounds;
  std::optional<OccupancyImage> grid;
  std::vector<TopViewObject> objects;
  std::vector<TopViewTruth> true_objects;
  Polyline2d mapping_path_W;
  std::vector<TopViewAttempt> attempts;
};

// The colour of an error band: green <= 0.25 m, light green <= 0.5 m, orange <= 5 m,
// red beyond or missing.
std::string ErrorColor(double error_m);

std::string TopViewSvg(const TopView& view, int width_px = 720);

}  // namespace vireloc::sim
