// The map points of the visual map: keyframe features triangulated from the SLAM poses
// of two keyframes (landmark_triangulation.hpp), kept per keyframe feature so a query
// matched to a keyframe gets 2D-3D correspondences for PnP (metric_point_pose.hpp).
// Also the intrinsics of every mapping camera, which triangulating against a keyframe
// of an earlier session needs.
//
// Stored in the visual map's "LMKS" section (a map without it relocalizes with the
// keyframes' recorded poses, as before):
//   version (u32 = 1), camera_count (u32),
//     per camera: id (i32), width, height (i32), fx fy cx cy (f64), model (u8),
//                 distortion (8 x f64)
//   keyframe_count (u32),
//     per keyframe: id (u32), point_count (u32),
//       per point: feature (u32, strictly increasing), x y z in W (f32), sigma_m (f32)
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "vireloc/image.hpp"
#include "vireloc/status.hpp"
#include "vireloc/visual_map.hpp"

namespace vireloc::internal {

inline constexpr const char* kPointLandmarksSectionTag = "LMKS";

struct KeyframePoint {
  std::uint32_t feature = 0;  // index into the keyframe's stored features
  Eigen::Vector3f p_W = Eigen::Vector3f::Zero();
  float sigma_m = 0;  // standard deviation of p_W along its worst axis
};

class PointLandmarks {
 public:
  void SetCamera(int camera_id, const CameraIntrinsics& intrinsics);
  // Null when the camera was never seen.
  const CameraIntrinsics* Camera(int camera_id) const;

  // Gives the keyframe's feature a map point, or a better one: of two triangulations of
  // one feature the one with the smaller sigma is kept.
  void Add(std::uint32_t keyframe, std::uint32_t feature, const Eigen::Vector3d& p_W,
           double sigma_m);
  // The map point of a keyframe feature; null when it has none.
  const KeyframePoint* Find(std::uint32_t keyframe, std::uint32_t feature) const;
  // Map points of one keyframe, by feature; empty when none.
  const std::vector<KeyframePoint>& Of(std::uint32_t keyframe) const;

  std::size_t point_count() const;  // over all keyframes (a point seen twice counts twice)
  bool empty() const { return point_count() == 0; }

  std::vector<std::uint8_t> Serialize() const;
  // Errors name `what` and the first thing wrong: truncation, version, a non-finite or
  // out-of-range value, features out of order, a keyframe id >= keyframe_count.
  static Result<PointLandmarks> Deserialize(const std::uint8_t* data, std::size_t size,
                                            std::uint32_t keyframe_count, const std::string& what);

 private:
  std::map<int, CameraIntrinsics> cameras_;
  std::map<std::uint32_t, std::vector<KeyframePoint>> points_;  // sorted by feature
};

// The points stored in `map`: empty when the map has no LMKS section, an error naming the
// section when its bytes are damaged (the Relocalizer and a reopened Mapper read it).
Result<PointLandmarks> LoadPointLandmarks(const VisualMap& map);

}  // namespace vireloc::internal
