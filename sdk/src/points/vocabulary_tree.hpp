// The vocabulary tree's storage, private to the SDK. TreeArrays is the growable form
// training fills; TreeView points into one flat buffer (the file's bytes) and is what
// transforms read. Children of a node are contiguous and always have larger indices
// than their parent, so a descent can never loop.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vireloc/orb_features.hpp"
#include "vireloc/status.hpp"

namespace vireloc::internal {

inline constexpr std::uint32_t kNoWord = 0xFFFFFFFFu;

struct TreeArrays {
  std::uint32_t branching = 0;
  std::uint32_t levels = 0;
  std::vector<OrbDescriptor> descriptors;   // per node (the root's is unused)
  std::vector<std::uint32_t> first_child;   // per node; 0 for a leaf
  std::vector<std::uint32_t> child_count;   // per node; 0 for a leaf
  std::vector<std::uint32_t> word_of_node;  // per node; kNoWord for inner nodes
  std::vector<float> word_weight;           // per word
};

struct TreeView {
  std::uint32_t branching = 0;
  std::uint32_t levels = 0;
  std::uint32_t node_count = 0;
  std::uint32_t word_count = 0;
  std::uint32_t checksum = 0;
  const OrbDescriptor* descriptors = nullptr;
  const std::uint32_t* first_child = nullptr;
  const std::uint32_t* child_count = nullptr;
  const std::uint32_t* word_of_node = nullptr;
  const float* word_weight = nullptr;
};

// A parsed vocabulary file: the one allocation and the view into it.
struct TreeBuffer {
  std::unique_ptr<std::uint64_t[]> storage;  // 8-byte aligned file bytes
  std::size_t size_bytes = 0;
  TreeView view;
};

// The file bytes of a tree (header + payload, see vocabulary_file.cpp).
std::vector<std::uint8_t> SerializeTree(const TreeArrays& tree);

// Parses and validates file bytes already placed in `buffer->storage`.
Status ParseTree(TreeBuffer* buffer, const std::string& what);

// Reads a file into a TreeBuffer with a single allocation.
Status ReadTreeFile(const std::string& path, TreeBuffer* buffer);

// Copies bytes into a TreeBuffer (one allocation) and parses them.
Status TreeFromBytes(const std::uint8_t* data, std::size_t size, const std::string& what,
                     TreeBuffer* buffer);

// Builds the tree by recursive k-medians (see vocabulary_training.cpp).
struct VocabularyOptionsInternal {
  int branching;
  int levels;
  int max_iterations;
};
TreeArrays TrainTree(const std::vector<std::vector<OrbDescriptor>>& images,
                     const VocabularyOptionsInternal& options, std::uint64_t seed);

}  // namespace vireloc::internal
