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
#include "mapping/map_point_builder.hpp"
#include "vireloc/object_map_section.hpp"
#include "vireloc/units.hpp"
#include "vireloc/wall_direction.hpp"

namespace vireloc {
namespace {

using internal::Clock;
using internal::MsSince;

bool FinitePose(const Pose& X) { return X.matrix().allFinite(); }

// Objects of an earlier session stay; a new one whose centre lies inside a same-label
// old one is that object seen again. New ids are the tracker's, shifted past the
// largest old id (unchanged in a new map).
ObjectMap MergeSessions(const ObjectMap& earlier, const ObjectMap& added) {
  ObjectMap merged = earlier;
  int id_offset = 0;
  for (const MapObject& object : earlier.objects()) id_offset = std::max(id_offset, object.id + 1);
  for (MapObject object : added.objects()) {
    bool seen_before = false;
    for (const MapObject& old : earlier.objects()) {
      seen_before |= old.label == object.label && old.ellipsoid.Contains(object.ellipsoid.center_W);
    }
    if (seen_before) continue;
    object.id += id_offset;
    merged.Add(object);  // valid: ObjectMapper only builds valid objects, ids are fresh
  }
  return merged;
}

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

}  // namespace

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
  ObjectMap earlier_objects;  // from the opened file
  std::unique_ptr<ObjectMapper>
      objects;  // created at the first frame (the wall prior is set by then)
  std::optional<internal::MapPointBuilder> map_points;  // with options.map_points
  MapperSummary summary;
  bool started = false;

  Status StartObjects();
  Status OpenMapPoints();
  Status AddPoints(const MappingFrame& frame, MappingFrameResult* result);
  Status AddDetections(const MappingFrame& frame, MappingFrameResult* result);
  ObjectMap Objects() const {
    return objects ? MergeSessions(earlier_objects, objects->BuildMap()) : earlier_objects;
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
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->options.points = map->options();
  impl->earlier_objects = std::move(*objects);
  impl->map = std::make_shared<VisualMap>(std::move(*map));
  if (Status s = impl->OpenMapPoints(); !s.ok())
    return Status::Error(map_path + ": " + s.message());
  return Mapper(std::move(impl));
}

Status Mapper::SetWallGrid(const GridMap& grid) {
  Impl& m = *impl_;
  if (m.started)
    return Status::Error("mapper: SetWallGrid after the first frame (object tracks already exist)");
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
  if (m.options.map_objects || !m.earlier_objects.empty()) {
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
  summary.objects = static_cast<int>(impl_->Objects().size());
  return summary;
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
