// A hierarchical bag-of-words vocabulary for 256-bit ORB descriptors (a vocabulary
// tree in the manner of DBoW2, our own implementation): training by recursive
// k-medians, TF-IDF word weights, the L1 score, the direct index, and a flat binary
// file that loads in one read into one allocation. Keyframe storage and queries are
// in visual_map.hpp; this class only maps descriptors to words.
//
// The build trains a default vocabulary (k=10, L=5) from real photographs of the
// mate-backgrounds and opencv-doc packages (sdk/CMakeLists.txt, once, cached) into
// <build>/vocabulary/orb_k10_l5.vvoc; `cmake --install` puts it in
// <prefix>/share/vireloc/. LoadDefaultVocabulary() finds it (see below).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vireloc/orb_features.hpp"
#include "vireloc/status.hpp"

namespace vireloc {

// One non-zero entry of a bag-of-words vector.
struct BowEntry {
  std::uint32_t word = 0;
  float weight = 0;
};

// A bag-of-words vector: entries sorted by word, no duplicates, weights TF-IDF and
// L1-normalised (they sum to 1; an image without features gives an empty vector).
using BowVector = std::vector<BowEntry>;

// The direct index of one image: its features grouped by the tree node they pass
// through `levels_up` levels above the leaves. Node ids are sorted ascending; the
// features of node_ids[i] are features[group_begin[i] .. group_begin[i + 1]).
struct FeatureGroups {
  std::vector<std::uint32_t> node_ids;
  std::vector<std::uint32_t> group_begin;  // node_ids.size() + 1 entries
  std::vector<std::uint32_t> features;     // indices into the image's descriptors
};

struct VocabularyOptions {
  int branching = 10;      // k, children per node, in [2, 64]
  int levels = 5;          // L, depth of the tree below the root, in [1, 8]
  int max_iterations = 10; // k-medians iterations per node, in [1, 100]
};

// "vocabulary.branching = 1: must be in [2, 64]" style message, or Ok.
Status ValidateVocabularyOptions(const VocabularyOptions& options);

class Vocabulary {
 public:
  // The file format version Save writes and Load accepts.
  static constexpr std::uint32_t kFormatVersion = 1;

  // Trains a tree on the descriptors of a set of training images (one inner vector
  // per image; the image count sets the IDF weights). Every random choice (k-medians++
  // seeds) draws from a generator seeded with `seed`: same input and seed, same tree.
  // Fails on invalid options or when there are no descriptors at all.
  static Result<Vocabulary> Train(const std::vector<std::vector<OrbDescriptor>>& images,
                                  const VocabularyOptions& options, std::uint64_t seed);

  // Reads a file written by Save. A missing, truncated, corrupted (checksum) or
  // wrong-version file or an inconsistent tree is an error naming the file.
  static Result<Vocabulary> Load(const std::string& path);
  // The same from bytes in memory; `what` names the source in error messages.
  static Result<Vocabulary> FromBytes(const std::uint8_t* data, std::size_t size,
                                      const std::string& what);

  // Writes the file atomically (temporary file + rename).
  Status Save(const std::string& path) const;
  // The exact bytes Save writes.
  std::vector<std::uint8_t> ToBytes() const;

  int branching() const;
  int levels() const;
  std::uint32_t node_count() const;  // including the root
  std::uint32_t word_count() const;  // leaves
  // CRC-32 of the tree payload: the vocabulary's identity, recorded in visual maps.
  std::uint32_t checksum() const;
  // IDF weight of a word (ln(N / n_w) over the training images).
  float WordWeight(std::uint32_t word) const;

  // The word (leaf) a descriptor falls into, by greedy descent on Hamming distance.
  std::uint32_t WordOf(const OrbDescriptor& descriptor) const;

  // Turns an image's descriptors into its BoW vector and, when `groups` is non-null,
  // its direct index at `direct_index_levels_up` levels above the leaves (0 = the
  // leaves themselves; values beyond the depth clamp to the root's children).
  void Transform(const std::vector<OrbDescriptor>& descriptors, BowVector* bow,
                 FeatureGroups* groups = nullptr, int direct_index_levels_up = 3) const;

  // DBoW2's L1 score of two L1-normalised vectors: 1 - 0.5 * |a - b|_1, in [0, 1],
  // computed over their shared words only.
  static double Score(const BowVector& a, const BowVector& b);

  Vocabulary(Vocabulary&&) noexcept;
  Vocabulary& operator=(Vocabulary&&) noexcept;
  ~Vocabulary();

  // Thread-safety: a Vocabulary is immutable once built or loaded; every const
  // method may run concurrently from any number of threads.

 private:
  struct Impl;
  explicit Vocabulary(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The default vocabulary's file, the first that exists of: $VIRELOC_VOCABULARY (an
// explicit override: an error when it names no file), `package_file` (the installed
// package's copy, passed by DefaultVocabularyFile), the build tree's copy, and
// <configured prefix>/share/vireloc/orb_k10_l5.vvoc. The error lists what was tried.
Result<std::string> FindDefaultVocabularyFile(const std::string& package_file = "");

// FindDefaultVocabularyFile with the copy of the CMake package this program was built
// against (find_package(vireloc) defines VIRELOC_PACKAGE_VOCABULARY).
inline Result<std::string> DefaultVocabularyFile() {
#ifdef VIRELOC_PACKAGE_VOCABULARY
  return FindDefaultVocabularyFile(VIRELOC_PACKAGE_VOCABULARY);
#else
  return FindDefaultVocabularyFile();
#endif
}

// Loads DefaultVocabularyFile(); errors name the file.
inline Result<Vocabulary> LoadDefaultVocabulary() {
  auto file = DefaultVocabularyFile();
  if (!file.ok()) return file.status();
  return Vocabulary::Load(*file);
}

}  // namespace vireloc
