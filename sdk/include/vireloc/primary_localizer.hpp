// The interface between the add-on and the robot's own LiDAR localizer (the
// "primary" localizer: Cartographer in 2D, NDT in 3D, ...). The add-on produces
// ranked pose guesses X_WB; the primary localizer verifies them against its own map
// with the current scan and answers with one verified pose or "not found".
// vireloc implements no LiDAR localizer in the SDK: the robot does (the simulator
// ships stand-ins in sim/localizer).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "vireloc/frames.hpp"
#include "vireloc/status.hpp"

namespace vireloc {

// One LiDAR scan as the robot's driver delivers it: the returns only (rays without
// a return are left out), in the LiDAR frame L (x forward, y left, z up). A 2D
// scanner gives points with z = 0. X_BL places the LiDAR on the robot base B.
struct LidarPoints {
  std::vector<Eigen::Vector3d> points_L;  // metres, in L
  Pose X_BL = Pose::Identity();
  double timestamp_s = 0.0;
};

// What the primary localizer concluded from one call.
struct PrimaryLocalization {
  bool found = false;
  Pose X_WB = Pose::Identity();  // the verified base pose in the map W (found only)
  int guess_index = -1;          // index into the guesses of the accepted one (found only)
  // Match quality in [0, 1], higher is better; its exact meaning is the
  // implementation's (the 2D stand-in: mean map occupancy probability at the scan
  // points). found: the accepted score; not found: the best score any guess reached.
  double score = 0.0;
  double min_score = 0.0;  // the acceptance threshold the score was compared with
  int guesses_tried = 0;
  std::string reason;  // not found: why ("no guess scored >= 0.55", "scan has 3 points" ...)
};

class PrimaryLocalizer {
 public:
  virtual ~PrimaryLocalizer() = default;

  // Tries guesses_X_WB in order (best first) and returns the first one whose scan
  // match is accepted; later guesses are not tried. A miss (no guess accepted, no
  // guesses, too few points) is a result with found = false, not an error. An
  // error Status means the call itself is invalid (no map loaded, non-finite pose).
  // Thread-safety: implementations must allow concurrent Localize calls on one
  // object (it only reads its map); loading or replacing the map is not concurrent.
  virtual Result<PrimaryLocalization> Localize(const std::vector<Pose>& guesses_X_WB,
                                               const LidarPoints& scan) const = 0;

  // A short name for reports ("grid_2d", "ndt_3d").
  virtual std::string Name() const = 0;
};

}  // namespace vireloc
