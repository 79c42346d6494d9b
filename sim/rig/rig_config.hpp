// What a simulated robot carries: any number of cameras and LiDARs, each with its
// model and its mounting on the base (X_BC, X_BL), read strictly from a rig YAML
// file (scenarios/rigs/*.yaml). Plain data; SensorRig (sensor_rig.hpp) renders
// with it. File layout:
//
//   cameras:
//     - name: forward                      # [A-Za-z0-9_-]+, unique in the rig
//       camera_info: cameras/vga.yaml      # path relative to the rig file, or an
//                                          # inline mapping in the ROS camera_info layout
//       X_BC: {xyz: [0.2, 0, 1.0], rpy_deg: [-90, 0, -90]}   # or quaternion_wxyz: [w,x,y,z]
//       near_m: 0.05                       # optional clipping planes
//       far_m: 200
//       sensor: {full_well_electrons: 10000, read_noise_electrons: 5}   # optional
//       auto_exposure: {enabled: true, target_level: 118, min_exposure: 0.015625,
//                       max_exposure: 4, max_gain: 16}                  # optional
//   lidars:
//     - name: lidar2d
//       X_BL: {xyz: [0.25, 0, 0.3], rpy_deg: [0, 0, 0]}
//       planar: {fov_deg: 360, step_deg: 0.25, min_range_m: 0.1, max_range_m: 30}
//       # or multi_beam: {ring_count: 32, min_elevation_deg: -25, max_elevation_deg: 15,
//       #                 azimuth_step_deg: 0.2, min_range_m: 0.5, max_range_m: 100}
//       noise: {range_sigma_m: 0.01, dropout_probability: 0.0}   # optional
//
// rpy_deg is [roll, pitch, yaw] of the fixed-axis ROS/URDF convention,
// R = Rz(yaw) Ry(pitch) Rx(roll). The camera frame C is OpenCV's (x right, y down,
// z along the optical axis), so a camera looking along the base's +x is
// rpy_deg [-90, 0, -90]; tilting it up by t degrees makes roll -90 + t.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "renderers/embree/lidar_model.hpp"
#include "sim/rig/auto_exposure.hpp"
#include "sim/rig/camera_calibration.hpp"
#include "vireloc/frames.hpp"
#include "vireloc/image.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

struct CameraMount {
  std::string name;
  CameraCalibration calibration;  // distortion-free: rendered images are ideal pinhole
  Pose X_BC = Pose::Identity();   // camera C (OpenCV frame) in the base B
  double near_m = 0.05;
  double far_m = 200.0;
  double full_well_electrons = 10000.0;  // render::Lighting's sensor model
  double read_noise_electrons = 5.0;
  AutoExposureOptions auto_exposure;  // off: the lighting's exposure and gain as given

  render::PinholeModel Pinhole() const { return ToPinholeModel(calibration, near_m, far_m); }
};

struct LidarMount {
  std::string name;
  render::LidarModel model;
  Pose X_BL = Pose::Identity();  // LiDAR L in the base B
};

struct RigConfig {
  std::string source;  // the file it came from, for messages
  std::vector<CameraMount> cameras;
  std::vector<LidarMount> lidars;

  // What the SDK is told: camera_id = index in `cameras`, name, intrinsics, X_BC.
  std::vector<CameraInfo> CameraInfos() const;
};

// The sensor constants' ranges (full well 100..1e6 e-, read noise 0..1000 e-): the
// first bad field and its rule, an empty field when both are good. The rig file
// reader and SensorRig::Create (for rigs built in code) both apply it.
FieldRule InvalidSensorField(const CameraMount& camera);

// Reads and validates a rig file; camera_info paths resolve relative to its folder.
// Errors: "<file>: <field> = <value>: <rule>", e.g.
// "rigs/a.yaml: lidars[0].planar.step_deg = 0: must be > 0".
Result<RigConfig> LoadRigConfig(const std::string& path);
// The same from a parsed node; `file` labels errors, `base_dir` resolves paths.
Result<RigConfig> ParseRigConfig(const YAML::Node& node, const std::string& file,
                                 const std::string& base_dir);

// The rig the CLI uses when none is given, relative to the source tree.
inline constexpr const char* kDefaultRigPath = "scenarios/rigs/forward_upward.yaml";

}  // namespace vireloc::sim
