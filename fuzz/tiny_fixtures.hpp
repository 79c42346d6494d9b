// Small, valid, deterministic inputs built in memory with the SDK's own writers: a
// vocabulary, a visual map made with it (two keyframes and an object section), an
// object map, a grid. The map and vocabulary targets load with the tiny vocabulary
// (the default one takes seconds to load), and the seed tool writes all of them as the
// binary targets' seed corpus, so every seed matches the vocabulary its target uses.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "vireloc/object_map.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc::fuzz {

// k = 4, L = 3, trained on pseudo-random descriptors with a fixed seed.
std::shared_ptr<const Vocabulary> TinyVocabulary();
ObjectMap TinyObjectMap();
// A map file built with TinyVocabulary(): two keyframes of 120 features and TinyObjectMap() in
// OBJM.
std::vector<std::uint8_t> TinyMapBytes();
// A 40 x 30 binary PGM (P5): free inside, walls around, a block in the middle.
std::vector<std::uint8_t> TinyGridPgm();
// The map_server YAML for it, naming `image`.
std::vector<std::uint8_t> TinyGridYaml(const std::string& image);

}  // namespace vireloc::fuzz
