#include "sim/rig/sensor_rig.hpp"

#include <string>
#include <utility>

#include "sim/rig/sensor_seeds.hpp"

namespace vireloc::sim {
namespace {

bool SamePinhole(const render::PinholeModel& a, const render::PinholeModel& b) {
  return a.width_px == b.width_px && a.height_px == b.height_px && a.fx_px == b.fx_px &&
         a.fy_px == b.fy_px && a.cx_px == b.cx_px && a.cy_px == b.cy_px && a.near_m == b.near_m &&
         a.far_m == b.far_m;
}

}  // namespace

struct SensorRig::Impl {
  RigConfig config;
  std::vector<render::OsmesaCamera> renderers;  // one per distinct pinhole model
  std::vector<int> renderer_of_camera;          // camera index -> renderers index
  std::unique_ptr<render::EmbreeLidar> lidar;   // null when the rig has no LiDAR
  std::vector<ExposureSetting> exposure_of_camera;  // auto-exposure state

  // The lighting camera `i` renders with: its own sensor, and its exposure state
  // when it has auto-exposure (lighting.exposure then compensates).
  render::Lighting CameraLighting(int i, const render::Lighting& lighting) const {
    const CameraMount& mount = config.cameras[i];
    render::Lighting out = lighting;
    out.full_well_electrons = static_cast<float>(mount.full_well_electrons);
    out.read_noise_electrons = static_cast<float>(mount.read_noise_electrons);
    if (mount.auto_exposure.enabled) {
      out.exposure = static_cast<float>(exposure_of_camera[i].exposure);
      out.gain = static_cast<float>(exposure_of_camera[i].gain);
    }
    return out;
  }

  // Auto-exposure's step after camera `i` produced `frame`. A settled camera keeps
  // its state (the controller's dead band), so a still scene gives still frames.
  void StepExposure(int i, const render::CameraFrame& frame, const render::Lighting& lighting) {
    const AutoExposureOptions& options = config.cameras[i].auto_exposure;
    if (!options.enabled) return;
    const double level = MeteredLevel(frame.rgb, frame.width_px, frame.height_px);
    ExposureSetting& state = exposure_of_camera[i];
    if (!ExposureSettled(state, level, options, lighting.exposure)) {
      state = NextExposure(state, level, options, lighting.exposure);
    }
  }

  Status CheckCamera(int camera_index) const {
    if (camera_index < 0 || camera_index >= static_cast<int>(config.cameras.size())) {
      return Status::Error(config.source + ": camera index " + std::to_string(camera_index) +
                           ": must be in [0, " + std::to_string(config.cameras.size()) + ")");
    }
    return Status::Ok();
  }
};

Result<SensorRig> SensorRig::Create(RigConfig config, const render::SceneGeometry& geometry,
                                    const SensorRigOptions& options) {
  auto impl = std::make_unique<Impl>();
  std::vector<render::PinholeModel> models;
  for (const CameraMount& camera : config.cameras) {
    const render::PinholeModel pinhole = camera.Pinhole();
    int shared = -1;
    for (std::size_t i = 0; i < models.size(); ++i) {
      if (SamePinhole(models[i], pinhole)) shared = static_cast<int>(i);
    }
    if (shared < 0) {
      auto renderer = render::OsmesaCamera::Create(geometry, pinhole, options.camera);
      if (!renderer.ok()) {
        return Status::Error(config.source + ": camera '" + camera.name +
                             "': " + renderer.message());
      }
      shared = static_cast<int>(models.size());
      models.push_back(pinhole);
      impl->renderers.push_back(std::move(renderer).value());
    }
    impl->renderer_of_camera.push_back(shared);
  }
  for (CameraMount& camera : config.cameras) {
    camera.auto_exposure.gamma = options.camera.output_gamma;  // the controller meters this curve
    if (Status valid = Validate(camera.auto_exposure); !valid.ok()) {
      return Status::Error(config.source + ": camera '" + camera.name + "': " + valid.message());
    }
    if (const FieldRule bad = InvalidSensorField(camera); !bad.field.empty()) {
      return Status::Error(config.source + ": camera '" + camera.name + "': sensor." + bad.field +
                           " = " + std::to_string(bad.value) + ": " + bad.rule);
    }
  }
  impl->exposure_of_camera.assign(config.cameras.size(), ExposureSetting{});
  for (const LidarMount& lidar : config.lidars) {
    const std::string broken = lidar.model.Validate();
    if (!broken.empty()) {
      return Status::Error(config.source + ": lidar '" + lidar.name + "': " + broken);
    }
  }
  if (!config.lidars.empty()) {
    std::string error;
    impl->lidar = render::EmbreeLidar::Create(geometry, options.lidar, &error);
    if (!impl->lidar) {
      return Status::Error(config.source + ": lidar '" + config.lidars[0].name + "': " + error);
    }
  }
  impl->config = std::move(config);
  return SensorRig(std::move(impl));
}

SensorRig::SensorRig(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SensorRig::SensorRig(SensorRig&&) noexcept = default;
SensorRig& SensorRig::operator=(SensorRig&&) noexcept = default;
SensorRig::~SensorRig() = default;

const RigConfig& SensorRig::config() const { return impl_->config; }
int SensorRig::camera_count() const { return static_cast<int>(impl_->config.cameras.size()); }
int SensorRig::lidar_count() const { return static_cast<int>(impl_->config.lidars.size()); }

Result<CameraCapture> SensorRig::CaptureCamera(int camera_index, const Pose& X_WB,
                                               const render::Lighting& lighting,
                                               std::uint64_t scenario_seed,
                                               std::uint64_t frame_index) {
  if (Status status = impl_->CheckCamera(camera_index); !status.ok()) return status;
  const CameraMount& mount = impl_->config.cameras[camera_index];
  CameraCapture capture;
  capture.name = mount.name;
  capture.camera_index = camera_index;
  capture.X_WC = X_WB * mount.X_BC;
  const std::uint64_t seed = DeriveSeed(
      scenario_seed, frame_index, static_cast<std::uint64_t>(CameraSensorIndex(camera_index)));
  render::OsmesaCamera& renderer = impl_->renderers[impl_->renderer_of_camera[camera_index]];
  capture.exposure = impl_->exposure_of_camera[camera_index];
  capture.frame =
      renderer.Render(capture.X_WC, impl_->CameraLighting(camera_index, lighting), seed);
  impl_->StepExposure(camera_index, capture.frame, lighting);
  return capture;
}

Result<std::optional<CameraCapture>> SensorRig::SettleCamera(int camera_index, const Pose& X_WB,
                                                             const render::Lighting& lighting,
                                                             std::uint64_t scenario_seed,
                                                             std::uint64_t frame_index) {
  // From the reference setting, 8x steps reach any of 1/64..64 x 16 in three frames;
  // a clipped scene needs a few more. Starting from the reference (not from wherever
  // the last frame left it) makes the settled setting a function of the pose alone.
  constexpr int kMaxFrames = 8;
  impl_->exposure_of_camera[camera_index] = ExposureSetting{};
  for (int k = 0; k < kMaxFrames; ++k) {
    auto frame = CaptureCamera(camera_index, X_WB, lighting, scenario_seed, frame_index);
    if (!frame.ok()) return frame.status();
    if (impl_->exposure_of_camera[camera_index].exposure == frame->exposure.exposure &&
        impl_->exposure_of_camera[camera_index].gain == frame->exposure.gain) {
      return std::optional<CameraCapture>(std::move(frame).value());  // it left the state alone
    }
  }
  return std::optional<CameraCapture>();
}

Status SensorRig::SettleExposure(const Pose& X_WB, const render::Lighting& lighting,
                                 std::uint64_t scenario_seed, std::uint64_t frame_index) {
  for (int i = 0; i < camera_count(); ++i) {
    if (!impl_->config.cameras[i].auto_exposure.enabled) continue;
    auto settled = SettleCamera(i, X_WB, lighting, scenario_seed, frame_index);
    if (!settled.ok()) return settled.status();
  }
  return Status::Ok();
}

Result<RigCapture> SensorRig::CaptureSettled(const Pose& X_WB, const render::Lighting& lighting,
                                             std::uint64_t scenario_seed,
                                             std::uint64_t frame_index) {
  return CaptureWith(X_WB, scenario_seed, frame_index, [&](int i) -> Result<CameraCapture> {
    if (impl_->config.cameras[i].auto_exposure.enabled) {
      auto settled = SettleCamera(i, X_WB, lighting, scenario_seed, frame_index);
      if (!settled.ok()) return settled.status();
      if (settled->has_value()) return std::move(**settled);
    }
    return CaptureCamera(i, X_WB, lighting, scenario_seed, frame_index);
  });
}

ExposureSetting SensorRig::Exposure(int camera_index) const {
  if (camera_index < 0 || camera_index >= camera_count()) return ExposureSetting{};
  return impl_->exposure_of_camera[camera_index];
}

Result<CameraCapture> SensorRig::CaptureCameraIdsAndDepth(int camera_index, const Pose& X_WB) {
  if (Status status = impl_->CheckCamera(camera_index); !status.ok()) return status;
  const CameraMount& mount = impl_->config.cameras[camera_index];
  CameraCapture capture;
  capture.name = mount.name;
  capture.camera_index = camera_index;
  capture.X_WC = X_WB * mount.X_BC;
  render::OsmesaCamera& renderer = impl_->renderers[impl_->renderer_of_camera[camera_index]];
  capture.frame = renderer.RenderIdsAndDepth(capture.X_WC);
  return capture;
}

Result<LidarCapture> SensorRig::ScanLidar(int lidar_index, const Pose& X_WB,
                                          std::uint64_t scenario_seed,
                                          std::uint64_t frame_index) const {
  if (lidar_index < 0 || lidar_index >= lidar_count()) {
    return Status::Error(impl_->config.source + ": lidar index " + std::to_string(lidar_index) +
                         ": must be in [0, " + std::to_string(lidar_count()) + ")");
  }
  const LidarMount& mount = impl_->config.lidars[lidar_index];
  LidarCapture capture;
  capture.name = mount.name;
  capture.lidar_index = lidar_index;
  capture.X_WL = X_WB * mount.X_BL;
  const std::uint64_t seed = DeriveSeed(scenario_seed, frame_index,
                                        static_cast<std::uint64_t>(LidarSensorIndex(lidar_index)));
  std::string error;
  capture.scan = impl_->lidar->Scan(mount.model, capture.X_WL, seed, &error);
  if (!error.empty())
    return Status::Error(impl_->config.source + ": lidar '" + mount.name + "': " + error);
  return capture;
}

template <typename CameraFrameFn>
Result<RigCapture> SensorRig::CaptureWith(const Pose& X_WB, std::uint64_t scenario_seed,
                                          std::uint64_t frame_index, CameraFrameFn camera_frame) {
  RigCapture capture;
  capture.X_WB = X_WB;
  for (int i = 0; i < camera_count(); ++i) {
    auto camera = camera_frame(i);
    if (!camera.ok()) return camera.status();
    capture.cameras.push_back(std::move(camera).value());
  }
  for (int i = 0; i < lidar_count(); ++i) {
    auto lidar = ScanLidar(i, X_WB, scenario_seed, frame_index);
    if (!lidar.ok()) return lidar.status();
    capture.lidars.push_back(std::move(lidar).value());
  }
  return capture;
}

Result<RigCapture> SensorRig::Capture(const Pose& X_WB, const render::Lighting& lighting,
                                      std::uint64_t scenario_seed, std::uint64_t frame_index) {
  return CaptureWith(X_WB, scenario_seed, frame_index, [&](int i) {
    return CaptureCamera(i, X_WB, lighting, scenario_seed, frame_index);
  });
}

}  // namespace vireloc::sim
