// ObjectMap: the object landmarks of a visual map — labelled ellipsoids in the world
// frame W with how often each was observed while mapping. Built by ObjectMapper,
// saved as a section of the VisualMap file, read by ObjectRelocalizer.
// A plain value type: copying is cheap, const methods are safe from many threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "vireloc/ellipsoid.hpp"
#include "vireloc/status.hpp"

namespace vireloc {

struct MapObject {
  int id = 0;                 // unique within a map
  std::string label;          // the detector's class name
  Ellipsoid ellipsoid;        // in W
  int observation_count = 0;  // detections that went into it
};

class ObjectMap {
 public:
  // Rejects a duplicate id, an empty or over-long label (> 255 bytes), non-finite
  // numbers or non-positive semi-axes; the message names the field and value.
  Status Add(const MapObject& object);

  const std::vector<MapObject>& objects() const { return objects_; }
  std::size_t size() const { return objects_.size(); }
  bool empty() const { return objects_.empty(); }
  // The object with `id`, or nullptr.
  const MapObject* Find(int id) const;

  // Versioned, checksummed little-endian bytes (magic "VROB", version 1, CRC-32).
  std::vector<std::uint8_t> Serialize() const;
  // `what` names the file or section in error messages (truncation, bad magic,
  // wrong version, checksum mismatch, invalid object). Never crashes on bad bytes.
  static Result<ObjectMap> Deserialize(const std::uint8_t* data, std::size_t size,
                                       const std::string& what = "object map");

 private:
  std::vector<MapObject> objects_;
};

}  // namespace vireloc
