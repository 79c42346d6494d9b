#include "vireloc/vocabulary.hpp"

#include <algorithm>
#include <cmath>

#include "common/atomic_file.hpp"
#include "points/hamming.hpp"
#include "points/vocabulary_tree.hpp"

namespace vireloc {

struct Vocabulary::Impl {
  internal::TreeBuffer buffer;
};

namespace {

// Descends the tree for every descriptor; writes its word and (when wanted) the node
// it passed at `group_depth` (or its leaf, when the leaf is shallower). The descent
// runs level by level over all descriptors rather than one descriptor at a time:
// the tree (~4 MB) does not fit in cache, and independent descriptors let the CPU
// overlap their cache misses, helped by prefetching a few descriptors ahead.
VIRELOC_POPCNT_CLONES
void DescendAll(const internal::TreeView& tree, const OrbDescriptor* descriptors,
                std::size_t count, std::uint32_t group_depth, std::uint32_t* words,
                std::uint32_t* group_nodes) {
  constexpr std::size_t kAhead = 8;
  std::vector<std::uint32_t> node(count, 0);
  std::vector<std::uint32_t> group(count, 0);
  for (std::uint32_t depth = 1; depth <= tree.levels; ++depth) {
    for (std::size_t i = 0; i < count; ++i) {
      if (i + 2 * kAhead < count) __builtin_prefetch(&tree.first_child[node[i + 2 * kAhead]]);
      if (i + kAhead < count) {
        __builtin_prefetch(&tree.descriptors[tree.first_child[node[i + kAhead]]]);
        __builtin_prefetch(&tree.descriptors[tree.first_child[node[i + kAhead]]] + 2);
        __builtin_prefetch(&tree.descriptors[tree.first_child[node[i + kAhead]]] + 4);
        __builtin_prefetch(&tree.descriptors[tree.first_child[node[i + kAhead]]] + 6);
        __builtin_prefetch(&tree.descriptors[tree.first_child[node[i + kAhead]]] + 8);
      }
      const std::uint32_t first = tree.first_child[node[i]];
      if (first == 0) continue;  // reached a leaf above depth L
      const std::uint32_t end = first + tree.child_count[node[i]];
      const OrbDescriptor& d = descriptors[i];
      std::uint32_t best = first;
      int best_distance = internal::HammingDistance(d, tree.descriptors[first]);
      for (std::uint32_t c = first + 1; c < end; ++c) {
        const int distance = internal::HammingDistance(d, tree.descriptors[c]);
        const bool closer = distance < best_distance;  // first wins ties
        best_distance = closer ? distance : best_distance;
        best = closer ? c : best;
      }
      node[i] = best;
      if (depth <= group_depth) group[i] = best;
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    words[i] = tree.word_of_node[node[i]];
    if (group_nodes) group_nodes[i] = group[i];
  }
}

}  // namespace

Status ValidateVocabularyOptions(const VocabularyOptions& options) {
  if (options.branching < 2 || options.branching > 64) {
    return Status::Error("vocabulary.branching = " + std::to_string(options.branching) +
                         ": must be in [2, 64]");
  }
  if (options.levels < 1 || options.levels > 8) {
    return Status::Error("vocabulary.levels = " + std::to_string(options.levels) +
                         ": must be in [1, 8]");
  }
  if (options.max_iterations < 1 || options.max_iterations > 100) {
    return Status::Error("vocabulary.max_iterations = " + std::to_string(options.max_iterations) +
                         ": must be in [1, 100]");
  }
  return Status::Ok();
}

Vocabulary::Vocabulary(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Vocabulary::Vocabulary(Vocabulary&&) noexcept = default;
Vocabulary& Vocabulary::operator=(Vocabulary&&) noexcept = default;
Vocabulary::~Vocabulary() = default;

Result<Vocabulary> Vocabulary::Train(const std::vector<std::vector<OrbDescriptor>>& images,
                                     const VocabularyOptions& options, std::uint64_t seed) {
  if (Status s = ValidateVocabularyOptions(options); !s.ok()) return s;
  std::size_t total = 0;
  for (const auto& image : images) total += image.size();
  if (total == 0) return Status::Error("vocabulary training: no descriptors in any image");
  if (total >= 0xFFFFFFFFull) return Status::Error("vocabulary training: too many descriptors");
  const internal::TreeArrays tree = internal::TrainTree(
      images, {options.branching, options.levels, options.max_iterations}, seed);
  const std::vector<std::uint8_t> bytes = internal::SerializeTree(tree);
  return FromBytes(bytes.data(), bytes.size(), "trained vocabulary");
}

Result<Vocabulary> Vocabulary::Load(const std::string& path) {
  auto impl = std::make_unique<Impl>();
  if (Status s = internal::ReadTreeFile(path, &impl->buffer); !s.ok()) return s;
  return Vocabulary(std::move(impl));
}

Result<Vocabulary> Vocabulary::FromBytes(const std::uint8_t* data, std::size_t size,
                                         const std::string& what) {
  auto impl = std::make_unique<Impl>();
  if (Status s = internal::TreeFromBytes(data, size, what, &impl->buffer); !s.ok()) return s;
  return Vocabulary(std::move(impl));
}

std::vector<std::uint8_t> Vocabulary::ToBytes() const {
  const auto* p = reinterpret_cast<const std::uint8_t*>(impl_->buffer.storage.get());
  return std::vector<std::uint8_t>(p, p + impl_->buffer.size_bytes);
}

Status Vocabulary::Save(const std::string& path) const {
  return internal::WriteFileAtomically(path, ToBytes());
}

int Vocabulary::branching() const { return static_cast<int>(impl_->buffer.view.branching); }
int Vocabulary::levels() const { return static_cast<int>(impl_->buffer.view.levels); }
std::uint32_t Vocabulary::node_count() const { return impl_->buffer.view.node_count; }
std::uint32_t Vocabulary::word_count() const { return impl_->buffer.view.word_count; }
std::uint32_t Vocabulary::checksum() const { return impl_->buffer.view.checksum; }

float Vocabulary::WordWeight(std::uint32_t word) const {
  return word < word_count() ? impl_->buffer.view.word_weight[word] : 0.0f;
}

std::uint32_t Vocabulary::WordOf(const OrbDescriptor& descriptor) const {
  std::uint32_t word = 0;
  DescendAll(impl_->buffer.view, &descriptor, 1, 0, &word, nullptr);
  return word;
}

void Vocabulary::Transform(const std::vector<OrbDescriptor>& descriptors, BowVector* bow,
                           FeatureGroups* groups, int direct_index_levels_up) const {
  const internal::TreeView& tree = impl_->buffer.view;
  const std::size_t n = descriptors.size();
  const int depth = std::max(1, static_cast<int>(tree.levels) - std::max(0, direct_index_levels_up));
  std::vector<std::uint32_t> words(n);
  std::vector<std::uint32_t> group_nodes(groups ? n : 0);
  DescendAll(tree, descriptors.data(), n, static_cast<std::uint32_t>(depth), words.data(),
             groups ? group_nodes.data() : nullptr);

  // BoW: sum the IDF weight per occurrence (TF-IDF up to the per-image constant that
  // the L1 normalisation removes).
  std::vector<std::uint32_t> sorted_words = words;
  std::sort(sorted_words.begin(), sorted_words.end());
  bow->clear();
  double total = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && sorted_words[j] == sorted_words[i]) ++j;
    const double weight = double(tree.word_weight[sorted_words[i]]) * double(j - i);
    if (weight > 0) {
      bow->push_back({sorted_words[i], static_cast<float>(weight)});
      total += weight;
    }
    i = j;
  }
  if (total > 0) {
    for (BowEntry& entry : *bow) entry.weight = static_cast<float>(entry.weight / total);
  }

  if (!groups) return;
  std::vector<std::uint64_t> keyed(n);  // node << 32 | feature: one sort groups them
  for (std::size_t i = 0; i < n; ++i) keyed[i] = (std::uint64_t{group_nodes[i]} << 32) | i;
  std::sort(keyed.begin(), keyed.end());
  groups->node_ids.clear();
  groups->group_begin.clear();
  groups->features.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto node = static_cast<std::uint32_t>(keyed[i] >> 32);
    if (groups->node_ids.empty() || groups->node_ids.back() != node) {
      groups->node_ids.push_back(node);
      groups->group_begin.push_back(static_cast<std::uint32_t>(i));
    }
    groups->features[i] = static_cast<std::uint32_t>(keyed[i] & 0xFFFFFFFFu);
  }
  groups->group_begin.push_back(static_cast<std::uint32_t>(n));
}

double Vocabulary::Score(const BowVector& a, const BowVector& b) {
  // For non-negative L1-normalised vectors |a - b|_1 = 2 - sum over shared words of
  // (a_i + b_i - |a_i - b_i|), so 1 - 0.5 |a - b|_1 needs the shared words only.
  double shared = 0;
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (a[i].word < b[j].word) {
      ++i;
    } else if (b[j].word < a[i].word) {
      ++j;
    } else {
      const double x = a[i].weight, y = b[j].weight;
      shared += x + y - std::abs(x - y);
      ++i;
      ++j;
    }
  }
  return 0.5 * shared;
}

}  // namespace vireloc
