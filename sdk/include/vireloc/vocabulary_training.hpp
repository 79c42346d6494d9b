// Training a vocabulary from a folder of photographs: read each image, shrink it,
// extract ORB, cap the descriptor count, then Vocabulary::Train. Used by the build
// (the default vocabulary) and by `vireloc vocab train`; a robot team can call it on
// their own images. The images should be real photographs of the kind of places the
// robot will see, never the test scenes themselves.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vireloc/orb_features.hpp"
#include "vireloc/status.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc {

struct ImageTrainingOptions {
  VocabularyOptions vocabulary;
  OrbOptions orb{600, 1.2, 8, 10, 19};
  int max_image_side_px = 1024;        // larger images are shrunk first, > 0
  std::size_t max_descriptors = 150000;  // evenly subsampled beyond this, > 0
};

struct ImageTrainingReport {
  int images_used = 0;
  int images_unreadable = 0;
  std::size_t descriptors_extracted = 0;
  std::size_t descriptors_used = 0;
};

// Every .jpg/.jpeg/.png file below the given folders (recursively), sorted, so the
// training set and thus the vocabulary do not depend on directory order. A missing
// folder is an error naming it.
Result<std::vector<std::string>> ListImageFiles(const std::vector<std::string>& folders);

// Trains on the given image files. Unreadable files are counted, not fatal; no
// readable image at all is an error. Deterministic for the same files and seed.
Result<Vocabulary> TrainVocabularyFromImages(const std::vector<std::string>& image_files,
                                             const ImageTrainingOptions& options,
                                             std::uint64_t seed,
                                             ImageTrainingReport* report = nullptr);

}  // namespace vireloc
