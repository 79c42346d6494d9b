// The Mapper: per frame, every camera's image to the keyframe map and its detections
// to the object tracker; the wall prior from the robot's grid; one file on Save.
#include "vireloc/mapper.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "common/camera_checks.hpp"
#include "common/stopwatch.hpp"
#include "mapping/earlier_objects.hpp"
#include "mapping/map_point_builder.hpp"
#include "vireloc/object_map_section.hpp"
#include "vireloc/units.hpp"
#include "vireloc/wall_direction.hpp"

namespace vireloc {
namespace {

using internal::Clock;
using internal::MsSince;

bool FinitePose(const Pose& X) { return X.matrix().allFinite(); }

Status ValidateTriangulation(const MapPointOptions& o) {
  auto bad = [](const char* field, double value, const char* rule) {
    char text[160];
    std::snprintf(text, sizeof(text), "mapper.triangulation.%s = %g: %s", field, value, rule);
    return Status::Error(text);
  };
  if (o.partners < 1) return bad("partners", o.partners, "must be >= 1");
  if (o.look_back < 1) return bad("look_back", o.look_back, "must be >= 1");
  if (!(o.min_baseline_m > 0) || !std::isfinite(o.min_baseline_m))
    return bad("min_baseline_m", o.min_baseline_m, "must be finite and > 0");
  if (!(o.max_baseline_m > o.min_baseline_m) || !std::isfinite(o.max_baseline_m))
    return bad("max_baseline_m", o.max_baseline_m, "must be finite and > min_baseline_m");
  if (!(o.max_view_angle_deg > 0 && o.max_view_angle_deg <= 180))
    return bad("max_view_angle_deg", o.max_view_angle_deg, "must be in (0, 180]");
  return Status::Ok();
}

Status ValidateObjectUpdates(const ObjectUpdateOptions& o) {
  auto bad = [](const char* field, double value, const char* rule) {
    char text[160];
    std::snprintf(text, sizeof(text), "mapper.object_updates.%s = %g: %s", field, value, rule);
    return Status::Error(text);
  };
  if (!(o.max_range_m > 0) || !std::isfinite(o.max_range_m))
    return bad("max_range_m", o.max_range_m, "must be finite and > 0");
  if (!(o.min_box_px >= 0) || !std::isfinite(o.min_box_px))
    return bad("min_box_px", o.min_box_px, "must be finite and >= 0");
  if (!(o.min_seen_iou > 0 && o.min_seen_iou <= 1))
    return bad("min_seen_iou", o.min_seen_iou, "must be in (0, 1]");
  if (o.min_expected_views < 1)
    return bad("min_expected_views", o.min_expected_views, "must be >= 1");
  if (!(o.max_seen_share >= 0 && o.max_seen_share < 1))
    return bad("max_seen_share", o.max_seen_share, "must be in [0, 1)");
  return Status::Ok();
}

}  // namespace

const char* ToString(EarlierObjectUpdate::Outcome outcome) {
  switch (outcome) {
    case EarlierObjectUpdate::Outcome::kKept:
      return "kept";
    case EarlierObjectUpdate::Outcome::kReestimated:
      return "reestimated";
    case EarlierObjectUpdate::Outcome::kRetired:
      return "retired";
  }
  return "?";
}

Status Validate(const MapperOptions& options) {
  if (!options.map_points && !options.map_objects) {
    return Status::Error("mapper.map_points, map_objects = false: at least one must be on");
  }
  if (Status s = ValidateMappingOptions(options.points); !s.ok()) {
    // ValidateMappingOptions names its fields "mapping.<field>".
    const std::string& message = s.message();
    return Status::Error("mapper.points." +
                         (message.rfind("mapping.", 0) == 0 ? message.substr(8) : message));
  }
  if (Status s = Validate(options.objects); !s.ok())
    return Status::Error("mapper.objects: " + s.message());
  if (Status s = ValidateTriangulation(options.triangulation); !s.ok()) return s;
  if (Status s = ValidateObjectUpdates(options.object_updates); !s.ok()) return s;
  const double strength = options.wall_prior.min_strength;
  if (!(strength >= 0 && strength <= 1)) {
    return Status::Error("mapper.wall_prior.min_strength = " + std::to_string(strength) +
                         ": must be in [0, 1]");
  }
  return Status::Ok();
}

struct Mapper::Impl {
  MapperOptions options;
  std::shared_ptr<VisualMap> map;
  internal::EarlierObjects earlier_objects;  // from the opened file
  std::unique_ptr<ObjectMapper>
      objects;  // created at the first frame (the wall prior is set by then)
  std::optional<internal::MapPointBuilder> map_points;  // with options.map_points
  MapperSummary summary;
  bool started = false;

  Status StartObjects();
  Status OpenMapPoints();
  Status AddPoints(const MappingFrame& frame, MappingFrameResult* result);
  Status AddDetections(const MappingFrame& frame, MappingFrameResult* result);
  ObjectMap Objects(std::vector<EarlierObjectUpdate>* updates = nullptr) const {
    return earlier_objects.Merge(objects ? objects->BuildMap() : ObjectMap{}, updates);
  }
};

Status Mapper::Impl::StartObjects() {
  auto created = ObjectMapper::Create(options.objects);
  if (!created.ok()) return Status::Error("mapper.objects: " + created.message());
  objects = std::move(*created);
  return Status::Ok();
}

Status Mapper::Impl::OpenMapPoints() {
  if (!options.map_points) return Status::Ok();
  auto builder = internal::MapPointBuilder::Open(*map, options.triangulation);
  if (!builder.ok()) return builder.status();
  map_points.emplace(std::move(*builder));
  return Status::Ok();
}

Status Mapper::Impl::AddPoints(const MappingFrame& frame, MappingFrameResult* result) {
  for (const CameraImage& view : frame.cameras) {
    CameraFrame camera_frame;
    camera_frame.image = view.image;
    camera_frame.timestamp_s = frame.timestamp_s;
    camera_frame.camera_id = view.camera.camera_id;
    camera_frame.X_WB = frame.X_WB;
    camera_frame.X_BC = view.camera.X_BC;
    auto added = map->AddFrame(camera_frame);
    if (!added.ok()) return Status::Error(internal::CameraName(view) + ": " + added.message());
    switch (added->decision) {
      case FrameDecision::kKeyframeAdded:
        ++summary.keyframes_added;
        if (Status s = map_points->AddKeyframe(*map, added->keyframe_id, view.camera); !s.ok())
          return Status::Error(internal::CameraName(view) + ": map points: " + s.message());
        break;
      case FrameDecision::kSkippedTooClose:
        ++summary.skipped_too_close;
        break;
      case FrameDecision::kSkippedTooFewFeatures:
        ++summary.skipped_too_few_features;
        break;
      case FrameDecision::kSkippedKnownView:
        ++summary.skipped_known_view;
        break;
    }
    result->points.push_back(*added);
  }
  return Status::Ok();
}

Status Mapper::Impl::AddDetections(const MappingFrame& frame, MappingFrameResult* result) {
  for (const CameraImage& view : frame.cameras) {
    if (!view.detections) {
      result->object_ids.emplace_back();
      continue;
    }
    auto associated = objects->AddFrame(view.camera, frame.X_WB, *view.detections);
    if (!associated.ok())
      return Status::Error(internal::CameraName(view) + ": objects: " + associated.message());
    earlier_objects.Observe(view.camera, frame.X_WB, *view.detections, *associated);
    result->object_ids.push_back(std::move(*associated));
  }
  return Status::Ok();
}

Result<Mapper> Mapper::Create(const MapperOptions& options,
                              std::shared_ptr<const Vocabulary> vocabulary) {
  if (Status valid = Validate(options); !valid.ok()) return valid;
  if (!vocabulary) return Status::Error("mapper: no vocabulary");
  auto map = VisualMap::Create(std::move(vocabulary), options.points);
  if (!map.ok()) return Status::Error("mapper: " + map.message());
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->map = std::make_shared<VisualMap>(std::move(*map));
  if (Status s = impl->OpenMapPoints(); !s.ok()) return Status::Error("mapper: " + s.message());
  return Mapper(std::move(impl));
}

Result<Mapper> Mapper::Open(const std::string& map_path, const MapperOptions& options,
                            std::shared_ptr<const Vocabulary> vocabulary) {
  if (Status valid = Validate(options); !valid.ok()) return valid;
  if (!vocabulary) return Status::Error("mapper: no vocabulary");
  auto map = VisualMap::Load(map_path, std::move(vocabulary));
  if (!map.ok()) return Status::Error(map_path + ": " + map.message());
  auto objects = LoadObjectMap(*map);
  if (!objects.ok()) return Status::Error(map_path + ": " + objects.message());
  if (Status s = map->SetRevisitPolicy(options.points.revisit); !s.ok())
    return Status::Error("mapper.points." + s.message());
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->options.points = map->options();
  impl->earlier_objects =
      internal::EarlierObjects(std::move(*objects), options.object_updates,
                               options.objects.min_confidence, options.objects.border_margin_px);
  impl->summary.session = static_cast<int>(map->BeginSession());
  impl->map = std::make_shared<VisualMap>(std::move(*map));
  if (Status s = impl->OpenMapPoints(); !s.ok())
    return Status::Error(map_path + ": " + s.message());
  return Mapper(std::move(impl));
}

Status Mapper::SetWallGrid(const GridMap& grid) {
  Impl& m = *impl_;
  if (m.started)
    return Status::Error("mapper: SetWallGrid after the first frame (object tracks already exist)");
  m.earlier_objects.SetGrid(grid);
  if (!m.options.map_objects || !m.options.objects.upright_objects ||
      !m.options.wall_prior.enabled) {
    return Status::Ok();  // the prior only shapes upright objects
  }
  auto direction = DominantWallDirection(grid);
  if (!direction.ok()) {
    m.summary.notes.push_back("objects: no wall prior: " + direction.message());
    m.options.objects.wall_yaw_rad = std::numeric_limits<double>::quiet_NaN();
    return Status::Ok();
  }
  const bool strong = direction->strength >= m.options.wall_prior.min_strength;
  char text[160];
  std::snprintf(text, sizeof(text), "objects: walls at %.1f deg (strength %.2f)%s",
                RadToDeg(direction->yaw_rad), direction->strength,
                strong ? "" : ", too weak for a wall prior");
  m.summary.notes.push_back(text);
  m.options.objects.wall_yaw_rad =
      strong ? direction->yaw_rad : std::numeric_limits<double>::quiet_NaN();
  return Status::Ok();
}

Result<MappingFrameResult> Mapper::AddFrame(const MappingFrame& frame) {
  Impl& m = *impl_;
  if (frame.cameras.empty()) return Status::Error("mapping frame: no camera");
  if (!FinitePose(frame.X_WB) || !std::isfinite(frame.timestamp_s)) {
    return Status::Error("mapping frame at t = " + std::to_string(frame.timestamp_s) +
                         ": X_WB or time not finite");
  }
  for (const CameraImage& view : frame.cameras) {
    if (Status ok = internal::CheckCameraImage(view, m.options.map_points); !ok.ok()) {
      return Status::Error("mapping frame: " + ok.message());
    }
  }
  if (!m.started && m.options.map_objects) {
    if (Status started = m.StartObjects(); !started.ok()) return started;
  }
  m.started = true;
  MappingFrameResult result;
  if (m.options.map_points) {
    const auto start = Clock::now();
    if (Status s = m.AddPoints(frame, &result); !s.ok()) return s;
    result.points_ms = MsSince(start);
  }
  if (m.options.map_objects) {
    const auto start = Clock::now();
    if (Status s = m.AddDetections(frame, &result); !s.ok()) return s;
    result.objects_ms = MsSince(start);
  }
  ++m.summary.frames;
  m.summary.camera_images += static_cast<int>(frame.cameras.size());
  return result;
}

Status Mapper::Save(const std::string& path) const {
  const Impl& m = *impl_;
  if (m.options.map_objects || !m.earlier_objects.objects().empty()) {
    if (Status stored = StoreObjectMap(*m.map, m.Objects()); !stored.ok()) return stored;
  }
  if (m.map_points) {
    if (Status stored = m.map_points->Store(*m.map); !stored.ok()) return stored;
  }
  return m.map->Save(path);
}

MapperSummary Mapper::Summary() const {
  MapperSummary summary = impl_->summary;
  summary.keyframes = static_cast<int>(impl_->map->keyframe_count());
  summary.triangulated_points =
      impl_->map_points ? static_cast<int>(impl_->map_points->point_count()) : 0;
  summary.object_tracks = impl_->objects ? static_cast<int>(impl_->objects->Tracks().size()) : 0;
  std::vector<EarlierObjectUpdate> updates;
  summary.objects = static_cast<int>(impl_->Objects(&updates).size());
  summary.sessions = static_cast<int>(impl_->map->session_count());
  for (const EarlierObjectUpdate& update : updates) {
    summary.objects_reestimated += update.outcome == EarlierObjectUpdate::Outcome::kReestimated;
    summary.objects_retired += update.outcome == EarlierObjectUpdate::Outcome::kRetired;
  }
  const int kept = static_cast<int>(updates.size()) - summary.objects_retired;
  summary.objects_added = summary.objects - kept;
  return summary;
}

std::vector<EarlierObjectUpdate> Mapper::earlier_object_updates() const {
  std::vector<EarlierObjectUpdate> updates;
  impl_->Objects(&updates);
  return updates;
}

std::shared_ptr<const VisualMap> Mapper::visual_map() const { return impl_->map; }
ObjectMap Mapper::object_map() const { return impl_->Objects(); }
std::vector<ObjectTrackInfo> Mapper::object_tracks() const {
  return impl_->objects ? impl_->objects->Tracks() : std::vector<ObjectTrackInfo>{};
}

Mapper::Mapper(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Mapper::Mapper(Mapper&&) noexcept = default;
Mapper& Mapper::operator=(Mapper&&) noexcept = default;
Mapper::~Mapper() = default;

}  // namespace vireloc
