// ObjectMap storage and its byte format:
//   "VROB" | u32 version | u32 count | count x object | u32 CRC-32 of all before.
//   object: i32 id | string label | f64 centre[3] | f64 quaternion w,x,y,z | f64 axes[3]
//           | i32 observation_count
#include "vireloc/object_map.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

#include "common/binary_io.hpp"

namespace vireloc {
namespace {

constexpr char kMagic[4] = {'V', 'R', 'O', 'B'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kMaxLabelBytes = 255;

bool AllFinite(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

Status ObjectMap::Add(const MapObject& o) {
  std::ostringstream prefix;
  prefix << "object " << o.id << ": ";
  if (Find(o.id) != nullptr) return Status::Error(prefix.str() + "id is already in the map");
  if (o.label.empty() || o.label.size() > kMaxLabelBytes) {
    return Status::Error(prefix.str() + "label '" + o.label + "' must have 1 to 255 bytes");
  }
  const Ellipsoid& e = o.ellipsoid;
  if (!AllFinite(e.center_W) || !e.R_WO.allFinite() || !AllFinite(e.semi_axes_m)) {
    return Status::Error(prefix.str() + "ellipsoid has non-finite numbers");
  }
  if ((e.semi_axes_m.array() <= 0).any()) {
    std::ostringstream m;
    m << prefix.str() << "semi_axes_m = (" << e.semi_axes_m.transpose() << "): must be > 0";
    return Status::Error(m.str());
  }
  const double orthogonality = (e.R_WO.transpose() * e.R_WO - Eigen::Matrix3d::Identity()).norm();
  if (orthogonality > 1e-6 || e.R_WO.determinant() < 0) {
    return Status::Error(prefix.str() + "R_WO is not a rotation");
  }
  if (o.observation_count < 0) {
    return Status::Error(prefix.str() + "observation_count = " +
                         std::to_string(o.observation_count) + ": must be >= 0");
  }
  objects_.push_back(o);
  return Status::Ok();
}

const MapObject* ObjectMap::Find(int id) const {
  for (const MapObject& o : objects_) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

std::vector<std::uint8_t> ObjectMap::Serialize() const {
  internal::ByteWriter w;
  w.PutArray(kMagic, 4);
  w.Put(kVersion);
  w.Put(static_cast<std::uint32_t>(objects_.size()));
  for (const MapObject& o : objects_) {
    w.Put<std::int32_t>(o.id);
    w.PutString(o.label);
    w.PutArray(o.ellipsoid.center_W.data(), 3);
    const Eigen::Quaterniond q(o.ellipsoid.R_WO);
    const double wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
    w.PutArray(wxyz, 4);
    w.PutArray(o.ellipsoid.semi_axes_m.data(), 3);
    w.Put<std::int32_t>(o.observation_count);
  }
  w.Put(internal::Crc32(w.bytes().data(), w.bytes().size()));
  return std::move(w.bytes());
}

Result<ObjectMap> ObjectMap::Deserialize(const std::uint8_t* data, std::size_t size,
                                         const std::string& what) {
  if (size < 16) {
    return Status::Error(what + ": " + std::to_string(size) +
                         " bytes is too short for an object map (at least 16)");
  }
  std::uint32_t stored_crc = 0;
  std::memcpy(&stored_crc, data + size - 4, 4);
  if (internal::Crc32(data, size - 4) != stored_crc) {
    return Status::Error(what + ": checksum mismatch (the object map is corrupted)");
  }
  internal::ByteReader r(data, size - 4, what);
  char magic[4];
  if (Status s = r.GetArray(magic, 4); !s) return s;
  if (std::memcmp(magic, kMagic, 4) != 0) {
    return Status::Error(what + ": not an object map (magic is not 'VROB')");
  }
  std::uint32_t version = 0, count = 0;
  if (Status s = r.Get(&version); !s) return s;
  if (version != kVersion) {
    return Status::Error(what + ": version " + std::to_string(version) +
                         " is not supported (this build reads version 1)");
  }
  if (Status s = r.Get(&count); !s) return s;
  ObjectMap map;
  for (std::uint32_t i = 0; i < count; ++i) {
    MapObject o;
    std::int32_t id = 0, observations = 0;
    double wxyz[4];
    if (Status s = r.Get(&id); !s) return s;
    if (Status s = r.GetString(&o.label, kMaxLabelBytes); !s) return s;
    if (Status s = r.GetArray(o.ellipsoid.center_W.data(), 3); !s) return s;
    if (Status s = r.GetArray(wxyz, 4); !s) return s;
    if (Status s = r.GetArray(o.ellipsoid.semi_axes_m.data(), 3); !s) return s;
    if (Status s = r.Get(&observations); !s) return s;
    Eigen::Quaterniond q(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
    if (!std::isfinite(q.norm()) || std::abs(q.norm() - 1.0) > 1e-6) {
      return Status::Error(what + ": object " + std::to_string(id) +
                           ": orientation quaternion is not unit length");
    }
    o.id = id;
    o.observation_count = observations;
    o.ellipsoid.R_WO = q.normalized().toRotationMatrix();
    if (Status s = map.Add(o); !s) return Status::Error(what + ": " + s.message());
  }
  if (r.remaining() != 0) {
    return Status::Error(what + ": " + std::to_string(r.remaining()) +
                         " unexpected bytes after the last object");
  }
  return map;
}

}  // namespace vireloc
