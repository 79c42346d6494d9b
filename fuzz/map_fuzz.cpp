// Fuzz target `map`: VisualMap::FromBytes (what VisualMap::Load runs on the file's
// bytes), then what a robot does next with a loaded map: its object section, a
// Relocalizer built on it, and a save that must load again.
#include <memory>

#include "checksum_repair.hpp"
#include "fuzz_target.hpp"
#include "tiny_fixtures.hpp"
#include "vireloc/object_map_section.hpp"
#include "vireloc/relocalizer.hpp"
#include "vireloc/visual_map.hpp"

namespace vireloc::fuzz {

std::vector<std::uint8_t> LoaderBytes(const std::uint8_t* data, std::size_t size) {
  const bool repair = TakeRepairFlag(&data, &size);
  std::vector<std::uint8_t> bytes(data, data + size);
  if (repair) RepairMapChecksums(&bytes);
  return bytes;
}

void Exercise(const std::vector<std::uint8_t>& file) {
  auto map = VisualMap::FromBytes(file, TinyVocabulary(), "fuzz.vmap");
  if (!map.ok()) return;
  auto again = VisualMap::FromBytes(map->ToBytes(), TinyVocabulary(), "fuzz.vmap saved");
  if (!again.ok()) Broken("a map that loaded does not load after ToBytes");
  (void)LoadObjectMap(*map);
  RelocalizerOptions options;
  options.use_objects = true;
  (void)Relocalizer::Create(options, std::make_shared<const VisualMap>(std::move(*map)));
}

}  // namespace vireloc::fuzz
