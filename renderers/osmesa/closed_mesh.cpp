#include "renderers/osmesa/closed_mesh.hpp"

#include <cstdint>
#include <cstring>
#include <unordered_map>

namespace vireloc::render {
namespace {

// Exact position bits as a key: welding only vertices GL would put at the same
// place, so no tolerance can join two surfaces that merely come close.
struct PositionKey {
  std::uint32_t bits[3];
  bool operator==(const PositionKey& other) const {
    return std::memcmp(bits, other.bits, sizeof(bits)) == 0;
  }
};

struct PositionKeyHash {
  std::size_t operator()(const PositionKey& key) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint32_t b : key.bits) h = (h ^ b) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

// Welded vertex id per mesh vertex.
std::vector<std::uint32_t> WeldedIds(const Mesh& mesh) {
  std::unordered_map<PositionKey, std::uint32_t, PositionKeyHash> id_of;
  std::vector<std::uint32_t> ids(mesh.positions_W.size());
  for (std::size_t i = 0; i < mesh.positions_W.size(); ++i) {
    PositionKey key;
    std::memcpy(key.bits, mesh.positions_W[i].data(), sizeof(key.bits));
    ids[i] = id_of.try_emplace(key, static_cast<std::uint32_t>(id_of.size())).first->second;
  }
  return ids;
}

std::uint64_t EdgeKey(std::uint32_t from, std::uint32_t to) {
  return (static_cast<std::uint64_t>(from) << 32) | to;
}

}  // namespace

bool IsClosedOutwardMesh(const Mesh& mesh) {
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) return false;
  const std::vector<std::uint32_t> ids = WeldedIds(mesh);
  std::unordered_map<std::uint64_t, int> directed_edges;
  directed_edges.reserve(mesh.indices.size());
  double six_volume = 0.0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const std::uint32_t corner[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t from = ids[corner[e]], to = ids[corner[(e + 1) % 3]];
      if (from == to) return false;  // degenerate: no well-defined side
      if (++directed_edges[EdgeKey(from, to)] > 1) return false;  // not manifold
    }
    const Eigen::Vector3d a = mesh.positions_W[corner[0]].cast<double>();
    const Eigen::Vector3d b = mesh.positions_W[corner[1]].cast<double>();
    const Eigen::Vector3d c = mesh.positions_W[corner[2]].cast<double>();
    six_volume += a.dot(b.cross(c));
  }
  for (const auto& entry : directed_edges) {
    const auto from = static_cast<std::uint32_t>(entry.first >> 32);
    const auto to = static_cast<std::uint32_t>(entry.first & 0xffffffffu);
    if (directed_edges.find(EdgeKey(to, from)) == directed_edges.end()) return false;  // a hole
  }
  return six_volume > 0.0;
}

}  // namespace vireloc::render
