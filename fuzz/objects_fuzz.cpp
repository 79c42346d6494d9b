// Fuzz target `objects`: ObjectMap::Deserialize, the reader of a map's OBJM section
// (LoadObjectMap), and a Serialize that must deserialize again.
#include "checksum_repair.hpp"
#include "fuzz_target.hpp"
#include "vireloc/object_map.hpp"

namespace vireloc::fuzz {

std::vector<std::uint8_t> LoaderBytes(const std::uint8_t* data, std::size_t size) {
  const bool repair = TakeRepairFlag(&data, &size);
  std::vector<std::uint8_t> bytes(data, data + size);
  if (repair) RepairObjectSectionChecksum(&bytes);
  return bytes;
}

void Exercise(const std::vector<std::uint8_t>& file) {
  auto objects = ObjectMap::Deserialize(file.data(), file.size(), "fuzz OBJM");
  if (!objects.ok()) return;
  const std::vector<std::uint8_t> saved = objects->Serialize();
  if (!ObjectMap::Deserialize(saved.data(), saved.size(), "saved").ok())
    Broken("an object map that loaded does not load after Serialize");
}

}  // namespace vireloc::fuzz
