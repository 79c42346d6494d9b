// Fuzz target `vocabulary`: Vocabulary::FromBytes (what Vocabulary::Load runs on the
// file), then descent and BoW transforms on the loaded tree (the depth check exists
// because a tree that loaded once crashed here), and a save that must load again.
#include "checksum_repair.hpp"
#include "fuzz_target.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc::fuzz {

std::vector<std::uint8_t> LoaderBytes(const std::uint8_t* data, std::size_t size) {
  const bool repair = TakeRepairFlag(&data, &size);
  std::vector<std::uint8_t> bytes(data, data + size);
  if (repair) RepairVocabularyChecksums(&bytes);
  return bytes;
}

void Exercise(const std::vector<std::uint8_t>& file) {
  auto vocabulary = Vocabulary::FromBytes(file.data(), file.size(), "fuzz.vvoc");
  if (!vocabulary.ok()) return;
  std::vector<OrbDescriptor> descriptors;
  std::uint64_t bits = 0x0123456789ABCDEFull;
  for (int i = 0; i < 16; ++i) {
    bits = bits * 6364136223846793005ull + 1442695040888963407ull;
    descriptors.push_back({bits, ~bits, bits << 7, bits >> 3});
  }
  for (const OrbDescriptor& d : descriptors) {
    if (vocabulary->WordOf(d) >= vocabulary->word_count()) Broken("WordOf returned no word");
  }
  for (int levels_up = 0; levels_up <= 3; ++levels_up) {
    BowVector bow;
    FeatureGroups groups;
    vocabulary->Transform(descriptors, &bow, &groups, levels_up);
  }
  const std::vector<std::uint8_t> saved = vocabulary->ToBytes();
  if (!Vocabulary::FromBytes(saved.data(), saved.size(), "saved").ok())
    Broken("a vocabulary that loaded does not load after ToBytes");
}

}  // namespace vireloc::fuzz
