#include "vireloc/wall_direction.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace vireloc {
namespace {

// Occupied 1, free 0; unknown cells count as free so the outline of the mapped
// space (where the LiDAR saw walls) carries the direction, not the unmapped rest.
cv::Mat OccupancyImage(const GridMap& grid) {
  cv::Mat image(grid.height_cells(), grid.width_cells(), CV_32F);
  for (int row = 0; row < grid.height_cells(); ++row) {
    for (int col = 0; col < grid.width_cells(); ++col) {
      image.at<float>(row, col) = grid.State({col, row}) == CellState::kOccupied ? 1.0f : 0.0f;
    }
  }
  return image;
}

}  // namespace

Result<WallDirection> DominantWallDirection(const GridMap& grid) {
  if (Status s = grid.Validate(); !s.ok())
    return Status::Error("DominantWallDirection: " + s.message());
  if (!std::isfinite(grid.origin_yaw_rad())) {
    return Status::Error("DominantWallDirection: the grid's origin yaw is not finite");
  }
  cv::Mat occupancy = OccupancyImage(grid);
  // A blur of about one cell turns the staircase of a rasterized slanted wall into a
  // ramp whose gradient points along the wall's normal instead of the grid's axes.
  cv::GaussianBlur(occupancy, occupancy, cv::Size(5, 5), 1.0);
  cv::Mat d_col, d_row;
  cv::Sobel(occupancy, d_col, CV_32F, 1, 0, 3);
  cv::Sobel(occupancy, d_row, CV_32F, 0, 1, 3);
  // Row index grows with y in G (row 0 is the lowest y), so (d_col, d_row) is the
  // gradient in G. Angles times four: directions 90 deg apart add up instead of
  // cancelling, and the mean's length says how well they agree.
  double sum_cos = 0.0, sum_sin = 0.0, sum_weight = 0.0;
  for (int row = 0; row < occupancy.rows; ++row) {
    for (int col = 0; col < occupancy.cols; ++col) {
      const double gx = d_col.at<float>(row, col), gy = d_row.at<float>(row, col);
      const double weight = std::hypot(gx, gy);
      if (weight < 1e-6) continue;
      const double angle = 4.0 * std::atan2(gy, gx);
      sum_cos += weight * std::cos(angle);
      sum_sin += weight * std::sin(angle);
      sum_weight += weight;
    }
  }
  if (sum_weight <= 0.0) {
    return Status::Error("DominantWallDirection: the grid has no outline of occupied cells");
  }
  WallDirection direction;
  direction.strength = std::hypot(sum_cos, sum_sin) / sum_weight;
  // The normals' direction is the walls' direction modulo 90 deg; G is turned by the
  // origin's yaw in W.
  const double quarter = M_PI / 2.0;
  double yaw_rad = 0.25 * std::atan2(sum_sin, sum_cos) + grid.origin_yaw_rad();
  yaw_rad = yaw_rad - quarter * std::floor((yaw_rad + quarter / 2.0) / quarter);
  direction.yaw_rad = yaw_rad;
  return direction;
}

}  // namespace vireloc
