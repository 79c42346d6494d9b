// MappingPlanner::SavePicture: the grid, its inflated obstacles and the path, as a PNG.
#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.hpp"
#include "planning/mapping_planner_impl.hpp"

namespace vireloc {
namespace {

cv::Vec3b CellColour(const internal::InflationLayer& layer, GridCell cell) {
  if (layer.IsObstacle(cell)) {
    return layer.map().State(cell) == CellState::kUnknown ? cv::Vec3b(150, 150, 150) : cv::Vec3b(0, 0, 0);
  }
  if (!layer.IsSafe(cell)) return cv::Vec3b(170, 170, 255);  // inflated band, BGR light red
  return cv::Vec3b(255, 255, 255);
}

}  // namespace

Status MappingPlanner::SavePicture(const MappingPath& path, const std::string& png_path) const {
  const auto& layer = impl_->layer;
  const GridMap& map = impl_->map;
  const int scale = std::max(1, static_cast<int>(std::ceil(800.0 / map.width_cells())));
  const int w = map.width_cells(), h = map.height_cells();
  cv::Mat image(h, w, CV_8UC3);
  for (int row = 0; row < h; ++row) {
    auto* out = image.ptr<cv::Vec3b>(h - 1 - row);  // image top = highest map row
    for (int col = 0; col < w; ++col) out[col] = CellColour(layer, GridCell{col, row});
  }
  if (scale > 1) cv::resize(image, image, cv::Size(w * scale, h * scale), 0, 0, cv::INTER_NEAREST);
  auto pixel = [&](const PathPose& pose) {
    const GridCell c = map.WorldToCellUnchecked(pose.p_W());
    return cv::Point(c.col * scale + scale / 2, (h - 1 - c.row) * scale + scale / 2);
  };
  const int thickness = std::max(1, scale / 2);
  for (std::size_t i = 0; i + 1 < path.poses.size(); ++i) {
    cv::line(image, pixel(path.poses[i]), pixel(path.poses[i + 1]), cv::Scalar(200, 60, 0), thickness);
  }
  for (const PathSegment& segment : path.segments) {
    if (segment.reason == SegmentReason::kSpin && segment.first_pose < path.poses.size()) {
      cv::circle(image, pixel(path.poses[segment.first_pose]), 2 + scale, cv::Scalar(0, 160, 0), -1);
    }
  }
  if (!path.poses.empty()) {
    cv::circle(image, pixel(path.poses.front()), 3 + 2 * scale, cv::Scalar(0, 200, 0), -1);
    cv::circle(image, pixel(path.poses.back()), 3 + 2 * scale, cv::Scalar(0, 0, 220), -1);
  }
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes)) return Status::Error(png_path + ": PNG encoding failed");
  return internal::WriteFileAtomically(png_path, bytes);
}

}  // namespace vireloc
