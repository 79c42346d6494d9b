// Vocabulary training: recursive k-medians on binary descriptors (k-medians++ seeds,
// each centroid bit by majority vote), nodes laid out breadth first so the children
// of a node are contiguous, then IDF weights from the training images.
#include <algorithm>
#include <cmath>
#include <deque>
#include <random>

#include "points/hamming.hpp"
#include "points/vocabulary_tree.hpp"

namespace vireloc::internal {
namespace {

struct Sample {
  OrbDescriptor descriptor;
  std::uint32_t image;
};

using Clusters = std::vector<std::pair<OrbDescriptor, std::vector<std::uint32_t>>>;

struct PendingNode {
  std::uint32_t node;
  std::uint32_t depth;
  std::vector<std::uint32_t> members;  // indices into the samples
};

// Index of the nearest centre (first on ties) and its distance.
VIRELOC_POPCNT_CLONES
std::pair<std::uint32_t, int> Nearest(const OrbDescriptor& d,
                                      const std::vector<OrbDescriptor>& centres) {
  std::uint32_t best = 0;
  int best_distance = 257;
  for (std::uint32_t c = 0; c < centres.size(); ++c) {
    const int distance = HammingDistance(d, centres[c]);
    if (distance < best_distance) {
      best_distance = distance;
      best = c;
    }
  }
  return {best, best_distance};
}

// k-medians++: the first centre uniformly, each next one with probability
// proportional to the squared distance to the nearest centre chosen so far.
std::vector<OrbDescriptor> SeedCentres(const std::vector<Sample>& samples,
                                       const std::vector<std::uint32_t>& members, int k,
                                       std::mt19937_64* rng) {
  std::vector<OrbDescriptor> centres;
  std::uniform_int_distribution<std::size_t> pick(0, members.size() - 1);
  centres.push_back(samples[members[pick(*rng)]].descriptor);
  std::vector<double> nearest_sq(members.size());
  for (std::size_t i = 0; i < members.size(); ++i) {
    const int d = HammingDistance(samples[members[i]].descriptor, centres[0]);
    nearest_sq[i] = double(d) * d;
  }
  while (static_cast<int>(centres.size()) < k) {
    double total = 0;
    for (double v : nearest_sq) total += v;
    if (total <= 0) break;  // every member equals a centre already
    std::uniform_real_distribution<double> draw(0.0, total);
    double r = draw(*rng);
    std::size_t chosen = 0;
    for (; chosen + 1 < members.size(); ++chosen) {
      r -= nearest_sq[chosen];
      if (r < 0) break;
    }
    centres.push_back(samples[members[chosen]].descriptor);
    for (std::size_t i = 0; i < members.size(); ++i) {
      const int d = HammingDistance(samples[members[i]].descriptor, centres.back());
      nearest_sq[i] = std::min(nearest_sq[i], double(d) * d);
    }
  }
  return centres;
}

// Bitwise majority vote of a cluster (ties give 0).
OrbDescriptor MajorityCentroid(const std::vector<Sample>& samples,
                               const std::vector<std::uint32_t>& cluster) {
  std::array<std::uint32_t, 256> ones{};
  for (std::uint32_t index : cluster) {
    const OrbDescriptor& d = samples[index].descriptor;
    for (int w = 0; w < 4; ++w) {
      const std::uint64_t bits = d[w];
      for (int b = 0; b < 64; ++b) ones[w * 64 + b] += (bits >> b) & 1u;
    }
  }
  OrbDescriptor centroid{0, 0, 0, 0};
  for (int bit = 0; bit < 256; ++bit) {
    if (2 * ones[bit] > cluster.size()) centroid[bit / 64] |= std::uint64_t{1} << (bit % 64);
  }
  return centroid;
}

// Splits `members` into at most k non-empty clusters; returns them with their centres.
Clusters KMedians(
    const std::vector<Sample>& samples, const std::vector<std::uint32_t>& members, int k,
    int max_iterations, std::mt19937_64* rng) {
  std::vector<OrbDescriptor> centres = SeedCentres(samples, members, k, rng);
  std::vector<std::uint32_t> assignment(members.size(), 0xFFFFFFFFu);
  std::vector<std::vector<std::uint32_t>> clusters;
  for (int iteration = 0; iteration <= max_iterations; ++iteration) {
    bool changed = false;
    clusters.assign(centres.size(), {});
    for (std::size_t i = 0; i < members.size(); ++i) {
      const std::uint32_t c = Nearest(samples[members[i]].descriptor, centres).first;
      changed |= c != assignment[i];
      assignment[i] = c;
      clusters[c].push_back(members[i]);
    }
    // The last pass only assigns, so members sit with the centre nearest to them
    // (what Transform's greedy descent will choose).
    if (!changed || iteration == max_iterations) break;
    for (std::size_t c = 0; c < centres.size(); ++c) {
      if (!clusters[c].empty()) centres[c] = MajorityCentroid(samples, clusters[c]);
    }
  }
  Clusters result;
  for (std::size_t c = 0; c < centres.size(); ++c) {
    if (!clusters[c].empty()) result.emplace_back(centres[c], std::move(clusters[c]));
  }
  return result;
}

std::uint32_t AddNode(TreeArrays* tree, const OrbDescriptor& descriptor) {
  tree->descriptors.push_back(descriptor);
  tree->first_child.push_back(0);
  tree->child_count.push_back(0);
  tree->word_of_node.push_back(kNoWord);
  return static_cast<std::uint32_t>(tree->descriptors.size() - 1);
}

// IDF of each word: ln(images / images containing the word).
void AssignWords(const std::vector<Sample>& samples, std::uint32_t image_count,
                 std::uint32_t node, const std::vector<std::uint32_t>& members,
                 TreeArrays* tree) {
  const auto word = static_cast<std::uint32_t>(tree->word_weight.size());
  tree->word_of_node[node] = word;
  std::vector<std::uint32_t> images;
  for (std::uint32_t m : members) images.push_back(samples[m].image);
  std::sort(images.begin(), images.end());
  const auto distinct = std::unique(images.begin(), images.end()) - images.begin();
  tree->word_weight.push_back(
      static_cast<float>(std::log(double(image_count) / double(std::max<long>(distinct, 1)))));
}

}  // namespace

TreeArrays TrainTree(const std::vector<std::vector<OrbDescriptor>>& images,
                     const VocabularyOptionsInternal& options, std::uint64_t seed) {
  std::vector<Sample> samples;
  std::uint32_t image_count = 0;
  for (std::uint32_t i = 0; i < images.size(); ++i) {
    if (images[i].empty()) continue;
    for (const OrbDescriptor& d : images[i]) samples.push_back({d, image_count});
    ++image_count;
  }
  TreeArrays tree;
  tree.branching = static_cast<std::uint32_t>(options.branching);
  tree.levels = static_cast<std::uint32_t>(options.levels);
  std::mt19937_64 rng(seed);

  std::deque<PendingNode> pending;
  PendingNode root{AddNode(&tree, OrbDescriptor{0, 0, 0, 0}), 0, {}};
  root.members.resize(samples.size());
  for (std::uint32_t i = 0; i < samples.size(); ++i) root.members[i] = i;
  pending.push_back(std::move(root));
  // Breadth first: all children of a node are appended together, so they are
  // contiguous and numbered after their parent.
  while (!pending.empty()) {
    PendingNode current = std::move(pending.front());
    pending.pop_front();
    const bool can_split = current.depth < tree.levels && current.members.size() > 1;
    auto clusters = can_split ? KMedians(samples, current.members, options.branching,
                                         options.max_iterations, &rng)
                              : Clusters{};
    if (clusters.size() < 2) {  // nothing to split (identical descriptors or depth L)
      AssignWords(samples, image_count, current.node, current.members, &tree);
      continue;
    }
    tree.first_child[current.node] = static_cast<std::uint32_t>(tree.descriptors.size());
    tree.child_count[current.node] = static_cast<std::uint32_t>(clusters.size());
    for (auto& [centre, members] : clusters) {
      const std::uint32_t child = AddNode(&tree, centre);
      pending.push_back({child, current.depth + 1, std::move(members)});
    }
  }
  return tree;
}

}  // namespace vireloc::internal
