#include "sim/rig/rig_config.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "sim/common/strict_yaml.hpp"
#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

constexpr double kDegToRad = kPi / 180.0;
// Quaternions typed by hand carry a few digits; more slack would hide a typo.
constexpr double kQuaternionNormTolerance = 1e-3;

std::string Indexed(const std::string& list, std::size_t index) {
  return list + "[" + std::to_string(index) + "]";
}

// xyz plus exactly one of rpy_deg / quaternion_wxyz.
Pose ReadPose(StrictYaml& parent, const std::string& key) {
  StrictYaml map = parent.Child(key);
  map.AllowOnly({"xyz", "rpy_deg", "quaternion_wxyz"});
  const std::vector<double> xyz = map.Numbers("xyz", 3);
  const bool has_rpy = map.Has("rpy_deg");
  const bool has_quaternion = map.Has("quaternion_wxyz");
  if (has_rpy == has_quaternion) {
    parent.Fail(key, "needs exactly one of rpy_deg [roll, pitch, yaw] or quaternion_wxyz");
  }
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  if (has_rpy) {
    const std::vector<double> rpy = map.Numbers("rpy_deg", 3);
    X.linear() = (Eigen::AngleAxisd(rpy[2] * kDegToRad, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(rpy[1] * kDegToRad, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy[0] * kDegToRad, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  } else {
    const std::vector<double> q = map.Numbers("quaternion_wxyz", 4);
    Eigen::Quaterniond quaternion(q[0], q[1], q[2], q[3]);
    if (std::abs(quaternion.norm() - 1.0) > kQuaternionNormTolerance) {
      map.Fail("quaternion_wxyz", "must have unit norm (|q| within 1e-3 of 1)");
    }
    X.linear() = quaternion.normalized().toRotationMatrix();
  }
  map.Finish();
  return X;
}

std::string ReadSensorName(StrictYaml& map, std::set<std::string>& names) {
  const std::string name = map.Text("name");
  const bool safe = std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  // Names become output file names (<camera>.png, <camera>_ids.png, <lidar>.csv).
  if (!safe) map.Fail("name", "must use only letters, digits, '_' and '-'");
  if (!names.insert(name).second) map.Fail("name", "must be unique among the rig's sensors");
  return name;
}

CameraCalibration ReadCameraInfo(StrictYaml& map, const std::string& base_dir) {
  const YAML::Node info = map.Node("camera_info");
  Result<CameraCalibration> calibration = Status::Error("");
  if (info.IsScalar()) {
    const std::filesystem::path path = std::filesystem::path(base_dir) / info.Scalar();
    if (!std::filesystem::is_regular_file(path)) {
      map.Fail("camera_info", "file not found (" + path.string() + ")");
    }
    calibration = LoadCameraCalibration(path.string());
  } else {
    calibration = ParseCameraCalibration(info, map.file(), map.KeyPath("camera_info"));
  }
  if (!calibration.ok()) throw YamlError(calibration.message());
  if (calibration->HasDistortion()) {
    map.Fail("camera_info",
             "distortion_coefficients must all be 0: the simulator renders "
             "ideal pinhole images");
  }
  return *calibration;
}

void ReadSensor(StrictYaml map, CameraMount& camera) {
  map.AllowOnly({"full_well_electrons", "read_noise_electrons"});
  camera.full_well_electrons = map.NumberOr("full_well_electrons", camera.full_well_electrons);
  camera.read_noise_electrons = map.NumberOr("read_noise_electrons", camera.read_noise_electrons);
  if (const FieldRule bad = InvalidSensorField(camera); !bad.field.empty())
    map.Fail(bad.field, bad.rule);
  map.Finish();
}

void ReadAutoExposure(StrictYaml map, AutoExposureOptions& options) {
  map.AllowOnly({"enabled", "target_level", "min_exposure", "max_exposure", "max_gain"});
  options.enabled = map.FlagOr("enabled", options.enabled);
  options.target_level = map.NumberOr("target_level", options.target_level);
  options.min_exposure = map.NumberOr("min_exposure", options.min_exposure);
  options.max_exposure = map.NumberOr("max_exposure", options.max_exposure);
  options.max_gain = map.NumberOr("max_gain", options.max_gain);
  if (const FieldRule bad = InvalidField(options); !bad.field.empty())
    map.Fail(bad.field, bad.rule);
  map.Finish();
}

CameraMount ReadCamera(const YAML::Node& node, const std::string& file, const std::string& field,
                       const std::string& base_dir, std::set<std::string>& names) {
  StrictYaml map(node, file, field);
  map.AllowOnly({"name", "camera_info", "X_BC", "near_m", "far_m", "sensor", "auto_exposure"});
  CameraMount camera;
  camera.name = ReadSensorName(map, names);
  for (const char* suffix : {"_ids", "_depth"}) {
    const std::string s = suffix;
    if (camera.name.size() > s.size() && camera.name.ends_with(s)) {
      map.Fail("name", "must not end in _ids or _depth (those are the camera's own outputs)");
    }
  }
  camera.calibration = ReadCameraInfo(map, base_dir);
  camera.X_BC = ReadPose(map, "X_BC");
  camera.near_m = map.NumberOr("near_m", camera.near_m);
  if (!(camera.near_m > 0.0)) map.Fail("near_m", "must be > 0");
  camera.far_m = map.NumberOr("far_m", camera.far_m);
  if (!(camera.far_m > camera.near_m)) map.Fail("far_m", "must be > near_m");
  if (map.Has("sensor")) ReadSensor(map.Child("sensor"), camera);
  if (map.Has("auto_exposure")) ReadAutoExposure(map.Child("auto_exposure"), camera.auto_exposure);
  map.Finish();
  return camera;
}

double Positive(StrictYaml& map, const std::string& key) {
  const double value = map.Number(key);
  if (!(value > 0.0)) map.Fail(key, "must be > 0");
  return value;
}

void ReadRanges(StrictYaml& map, double& min_range_m, double& max_range_m) {
  min_range_m = map.Number("min_range_m");
  if (!(min_range_m >= 0.0)) map.Fail("min_range_m", "must be >= 0");
  max_range_m = map.Number("max_range_m");
  if (!(max_range_m > min_range_m)) map.Fail("max_range_m", "must be > min_range_m");
}

render::LidarModel ReadPlanar(StrictYaml& parent) {
  StrictYaml map = parent.Child("planar");
  map.AllowOnly({"fov_deg", "step_deg", "min_range_m", "max_range_m"});
  const double fov_deg = Positive(map, "fov_deg");
  if (fov_deg > 360.0) map.Fail("fov_deg", "must be in (0, 360]");
  const double step_deg = Positive(map, "step_deg");
  if (step_deg > fov_deg) map.Fail("step_deg", "must be <= fov_deg");
  double min_range_m = 0, max_range_m = 0;
  ReadRanges(map, min_range_m, max_range_m);
  map.Finish();
  return render::LidarModel::Planar(fov_deg, step_deg, min_range_m, max_range_m);
}

render::LidarModel ReadMultiBeam(StrictYaml& parent) {
  StrictYaml map = parent.Child("multi_beam");
  map.AllowOnly({"ring_count", "min_elevation_deg", "max_elevation_deg", "azimuth_step_deg",
                 "min_range_m", "max_range_m"});
  const int ring_count = map.Integer("ring_count");
  if (ring_count < 1 || ring_count > 256) map.Fail("ring_count", "must be in [1, 256]");
  const double min_elevation_deg = map.Number("min_elevation_deg");
  if (!(std::abs(min_elevation_deg) < 90.0)) map.Fail("min_elevation_deg", "must be in (-90, 90)");
  const double max_elevation_deg = map.Number("max_elevation_deg");
  if (!(max_elevation_deg >= min_elevation_deg) || !(max_elevation_deg < 90.0)) {
    map.Fail("max_elevation_deg", "must be in [min_elevation_deg, 90)");
  }
  const double azimuth_step_deg = Positive(map, "azimuth_step_deg");
  if (azimuth_step_deg > 360.0) map.Fail("azimuth_step_deg", "must be in (0, 360]");
  double min_range_m = 0, max_range_m = 0;
  ReadRanges(map, min_range_m, max_range_m);
  map.Finish();
  return render::LidarModel::MultiBeam(ring_count, min_elevation_deg, max_elevation_deg,
                                       azimuth_step_deg, min_range_m, max_range_m);
}

void ReadNoise(StrictYaml& parent, render::LidarModel& model) {
  if (!parent.Has("noise")) return;
  StrictYaml map = parent.Child("noise");
  map.AllowOnly({"range_sigma_m", "dropout_probability"});
  model.range_noise_sigma_m = map.NumberOr("range_sigma_m", 0.0);
  if (!(model.range_noise_sigma_m >= 0.0)) map.Fail("range_sigma_m", "must be >= 0");
  model.dropout_probability = map.NumberOr("dropout_probability", 0.0);
  if (!(model.dropout_probability >= 0.0 && model.dropout_probability < 1.0)) {
    map.Fail("dropout_probability", "must be in [0, 1)");
  }
  map.Finish();
}

LidarMount ReadLidar(const YAML::Node& node, const std::string& file, const std::string& field,
                     std::set<std::string>& names) {
  StrictYaml map(node, file, field);
  map.AllowOnly({"name", "X_BL", "planar", "multi_beam", "noise"});
  LidarMount lidar;
  lidar.name = ReadSensorName(map, names);
  lidar.X_BL = ReadPose(map, "X_BL");
  const bool planar = map.Has("planar");
  if (planar == map.Has("multi_beam")) {
    throw YamlError(file + ": " + field + ": needs exactly one of planar or multi_beam");
  }
  lidar.model = planar ? ReadPlanar(map) : ReadMultiBeam(map);
  ReadNoise(map, lidar.model);
  map.Finish();
  // Backstop: the renderer's own rules, in case they are stricter than ours.
  const std::string broken = lidar.model.Validate();
  if (!broken.empty()) throw YamlError(file + ": " + field + ": " + broken);
  return lidar;
}

RigConfig ParseOrThrow(const YAML::Node& node, const std::string& file,
                       const std::string& base_dir) {
  StrictYaml root(node, file, "");
  root.AllowOnly({"description", "cameras", "lidars"});
  RigConfig rig;
  rig.source = file;
  std::set<std::string> names;
  if (root.Has("cameras")) {
    const auto items = SequenceItems(root.Node("cameras"), file, "cameras");
    for (std::size_t i = 0; i < items.size(); ++i) {
      rig.cameras.push_back(ReadCamera(items[i], file, Indexed("cameras", i), base_dir, names));
    }
  }
  if (root.Has("lidars")) {
    const auto items = SequenceItems(root.Node("lidars"), file, "lidars");
    for (std::size_t i = 0; i < items.size(); ++i) {
      rig.lidars.push_back(ReadLidar(items[i], file, Indexed("lidars", i), names));
    }
  }
  root.TextOr("description", "");
  root.Finish();
  if (rig.cameras.empty() && rig.lidars.empty()) {
    throw YamlError(file + ": cameras, lidars: the rig needs at least one sensor");
  }
  return rig;
}

}  // namespace

FieldRule InvalidSensorField(const CameraMount& camera) {
  if (!(camera.full_well_electrons >= 100.0 && camera.full_well_electrons <= 1e6))
    return {"full_well_electrons", "must be in [100, 1e6]", camera.full_well_electrons};
  if (!(camera.read_noise_electrons >= 0.0 && camera.read_noise_electrons <= 1000.0))
    return {"read_noise_electrons", "must be in [0, 1000]", camera.read_noise_electrons};
  return {};
}

std::vector<CameraInfo> RigConfig::CameraInfos() const {
  std::vector<CameraInfo> infos;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    CameraInfo info;
    info.camera_id = static_cast<int>(i);
    info.name = cameras[i].name;
    info.intrinsics = ToCameraIntrinsics(cameras[i].calibration);
    info.X_BC = cameras[i].X_BC;
    infos.push_back(info);
  }
  return infos;
}

Result<RigConfig> ParseRigConfig(const YAML::Node& node, const std::string& file,
                                 const std::string& base_dir) {
  try {
    return ParseOrThrow(node, file, base_dir);
  } catch (const YamlError& error) {
    return Status::Error(error.what());
  } catch (const YAML::Exception& error) {
    return Status::Error(file + ": " + error.what());
  }
}

Result<RigConfig> LoadRigConfig(const std::string& path) {
  YAML::Node node;
  try {
    node = LoadYamlFile(path, "the rig file");
  } catch (const YamlError& error) {
    return Status::Error(error.what());
  }
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  return ParseRigConfig(node, path, base_dir.empty() ? "." : base_dir);
}

}  // namespace vireloc::sim
