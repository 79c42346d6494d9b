// The vocabulary file: a 64-byte header then flat arrays, all little-endian.
//
//   header:  magic "VVOC" (u32), version (u32), branching k (u32), levels L (u32),
//            node_count (u32), word_count (u32), payload_bytes (u64),
//            payload_crc (u32, CRC-32 of the payload, computed by slicing-by-8),
//            header_crc (u32, CRC-32 of the 36 bytes before it), zero padding
//            to 64 bytes.
//   payload: descriptors[node_count] (32 bytes each), first_child[node_count],
//            child_count[node_count], word_of_node[node_count] (u32 each),
//            word_weight[word_count] (f32).
//
// The payload is used in place: loading is one read into one buffer plus checks.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <vector>

#include "common/binary_io.hpp"
#include "points/vocabulary_tree.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc::internal {
namespace {

constexpr std::uint32_t kMagic = 0x434F5656u;  // "VVOC"
constexpr std::size_t kHeaderBytes = 64;
constexpr std::size_t kHeaderCrcOffset = 36;

std::size_t PayloadBytes(std::uint64_t node_count, std::uint64_t word_count) {
  return node_count * (sizeof(OrbDescriptor) + 3 * sizeof(std::uint32_t)) +
         word_count * sizeof(float);
}

// Every node but the root is the child of exactly one node, and no node deeper than
// the header's L has children: descent stops after L levels, and the node it stops at
// must be a leaf with a word (an inner node's word is kNoWord, no index).
Status CheckDepth(const TreeView& view, const std::string& what) {
  std::vector<std::uint32_t> depth(view.node_count, 0);
  std::vector<bool> has_parent(view.node_count, false);
  for (std::uint32_t i = 0; i < view.node_count; ++i) {
    if (i > 0 && !has_parent[i]) {
      return Status::Error(what + ": node " + std::to_string(i) +
                           " is nobody's child (corrupted tree)");
    }
    const std::uint32_t first = view.first_child[i];
    if (first == 0) continue;
    if (depth[i] >= view.levels) {
      return Status::Error(what + ": node " + std::to_string(i) + " at depth " +
                           std::to_string(depth[i]) + " has children, but the header says L = " +
                           std::to_string(view.levels) + " (corrupted header or tree)");
    }
    for (std::uint32_t c = first; c < first + view.child_count[i]; ++c) {
      if (has_parent[c]) {
        return Status::Error(what + ": node " + std::to_string(c) +
                             " is the child of two nodes (corrupted tree)");
      }
      has_parent[c] = true;
      depth[c] = depth[i] + 1;
    }
  }
  return Status::Ok();
}

Status CheckNodes(const TreeView& view, const std::string& what) {
  for (std::uint32_t i = 0; i < view.node_count; ++i) {
    const std::uint32_t first = view.first_child[i];
    const std::uint32_t count = view.child_count[i];
    const std::uint32_t word = view.word_of_node[i];
    auto where = [&] { return what + ": node " + std::to_string(i) + ": "; };
    if (first == 0) {
      if (count != 0 || word >= view.word_count) {
        return Status::Error(where() + "leaf with child_count " + std::to_string(count) +
                             " and word " + std::to_string(word) +
                             ": a leaf needs no children and a word < " +
                             std::to_string(view.word_count) + " (corrupted tree)");
      }
      continue;
    }
    if (first <= i || count == 0 || count > view.branching ||
        std::uint64_t{first} + count > view.node_count || word != kNoWord) {
      return Status::Error(where() + "children [" + std::to_string(first) + ", +" +
                           std::to_string(count) +
                           ") must follow the node, number 1..k and lie inside the tree "
                           "(corrupted tree)");
    }
  }
  if (Status shape = CheckDepth(view, what); !shape.ok()) return shape;
  for (std::uint32_t w = 0; w < view.word_count; ++w) {
    if (!std::isfinite(view.word_weight[w]) || view.word_weight[w] < 0) {
      return Status::Error(what + ": word " + std::to_string(w) + " has weight " +
                           std::to_string(view.word_weight[w]) + ": must be finite and >= 0");
    }
  }
  return Status::Ok();
}

template <typename T>
void Append(std::vector<std::uint8_t>* out, const std::vector<T>& values) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(values.data());
  out->insert(out->end(), p, p + values.size() * sizeof(T));
}

}  // namespace

std::vector<std::uint8_t> SerializeTree(const TreeArrays& tree) {
  std::vector<std::uint8_t> payload;
  payload.reserve(PayloadBytes(tree.descriptors.size(), tree.word_weight.size()));
  Append(&payload, tree.descriptors);
  Append(&payload, tree.first_child);
  Append(&payload, tree.child_count);
  Append(&payload, tree.word_of_node);
  Append(&payload, tree.word_weight);

  ByteWriter header;
  header.Put(kMagic);
  header.Put(Vocabulary::kFormatVersion);
  header.Put(tree.branching);
  header.Put(tree.levels);
  header.Put(static_cast<std::uint32_t>(tree.descriptors.size()));
  header.Put(static_cast<std::uint32_t>(tree.word_weight.size()));
  header.Put(static_cast<std::uint64_t>(payload.size()));
  header.Put(Crc32(payload.data(), payload.size()));
  header.Put(Crc32(header.bytes().data(), kHeaderCrcOffset));
  header.bytes().resize(kHeaderBytes, 0);

  std::vector<std::uint8_t> bytes = std::move(header.bytes());
  bytes.insert(bytes.end(), payload.begin(), payload.end());
  return bytes;
}

Status ParseTree(TreeBuffer* buffer, const std::string& what) {
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(buffer->storage.get());
  ByteReader reader(bytes, buffer->size_bytes, what);
  std::uint32_t magic = 0, version = 0, node_count = 0, word_count = 0, payload_crc = 0,
                header_crc = 0;
  std::uint64_t payload_bytes = 0;
  TreeView& view = buffer->view;
  if (buffer->size_bytes < kHeaderBytes) {
    return Status::Error(what + ": truncated: " + std::to_string(buffer->size_bytes) +
                         " bytes, shorter than the 64-byte vocabulary header");
  }
  for (Status s : {reader.Get(&magic), reader.Get(&version), reader.Get(&view.branching),
                   reader.Get(&view.levels), reader.Get(&node_count), reader.Get(&word_count),
                   reader.Get(&payload_bytes), reader.Get(&payload_crc), reader.Get(&header_crc)}) {
    if (!s.ok()) return s;
  }
  if (magic != kMagic) return Status::Error(what + ": not a vireloc vocabulary file (bad magic)");
  if (version != Vocabulary::kFormatVersion) {
    return Status::Error(what + ": vocabulary format version " + std::to_string(version) +
                         ": this build reads version " +
                         std::to_string(Vocabulary::kFormatVersion));
  }
  if (Crc32(bytes, kHeaderCrcOffset) != header_crc) {
    return Status::Error(what + ": header checksum mismatch (corrupted file)");
  }
  // The padding is not checksummed: it must be what the writer wrote.
  for (std::size_t i = kHeaderCrcOffset + 4; i < kHeaderBytes; ++i) {
    if (bytes[i] != 0) {
      return Status::Error(what + ": header byte " + std::to_string(i) +
                           " is not zero padding (corrupted file)");
    }
  }
  if (view.branching < 2 || view.branching > 64 || view.levels < 1 || view.levels > 8 ||
      node_count == 0 || word_count == 0 || word_count > node_count) {
    return Status::Error(what + ": header k=" + std::to_string(view.branching) + " L=" +
                         std::to_string(view.levels) + " nodes=" + std::to_string(node_count) +
                         " words=" + std::to_string(word_count) + ": out of range");
  }
  if (payload_bytes != PayloadBytes(node_count, word_count)) {
    return Status::Error(what + ": payload_bytes " + std::to_string(payload_bytes) +
                         " does not match " + std::to_string(node_count) + " nodes and " +
                         std::to_string(word_count) + " words (corrupted header)");
  }
  if (buffer->size_bytes - kHeaderBytes != payload_bytes) {
    return Status::Error(what + ": " + (buffer->size_bytes - kHeaderBytes < payload_bytes
                                            ? std::string("truncated")
                                            : std::string("trailing bytes")) +
                         ": header says " + std::to_string(payload_bytes) +
                         " payload bytes, file has " +
                         std::to_string(buffer->size_bytes - kHeaderBytes));
  }
  const std::uint8_t* payload = bytes + kHeaderBytes;
  if (Crc32(payload, payload_bytes) != payload_crc) {
    return Status::Error(what + ": payload checksum mismatch (corrupted file)");
  }
  view.node_count = node_count;
  view.word_count = word_count;
  view.checksum = payload_crc;
  view.descriptors = reinterpret_cast<const OrbDescriptor*>(payload);
  const auto* u32 = reinterpret_cast<const std::uint32_t*>(payload + node_count * 32ull);
  view.first_child = u32;
  view.child_count = u32 + node_count;
  view.word_of_node = u32 + 2ull * node_count;
  view.word_weight = reinterpret_cast<const float*>(u32 + 3ull * node_count);
  return CheckNodes(view, what);
}

Status TreeFromBytes(const std::uint8_t* data, std::size_t size, const std::string& what,
                     TreeBuffer* buffer) {
  buffer->storage.reset(new std::uint64_t[(size + 7) / 8]);
  buffer->size_bytes = size;
  if (size > 0) std::memcpy(buffer->storage.get(), data, size);
  return ParseTree(buffer, what);
}

Status ReadTreeFile(const std::string& path, TreeBuffer* buffer) {
  struct stat kind {};
  // A FIFO would block open() until a writer comes: refuse what is not a file.
  if (::stat(path.c_str(), &kind) == 0 && !S_ISREG(kind.st_mode)) {
    return Status::Error(path + ": not a regular file");
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Status::Error(path + ": cannot open vocabulary: " + std::strerror(errno));
  struct stat info {};
  if (::fstat(fd, &info) != 0 || info.st_size < 0) {
    ::close(fd);
    return Status::Error(path + ": cannot determine file size");
  }
  const auto size = static_cast<std::size_t>(info.st_size);
  // new[] of a trivial type leaves the memory uninitialised: one allocation, no fill.
  buffer->storage.reset(new std::uint64_t[(size + 7) / 8]);
  buffer->size_bytes = size;
  auto* out = reinterpret_cast<char*>(buffer->storage.get());
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, out + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      return Status::Error(path + ": read failed after " + std::to_string(done) + " bytes");
    }
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return ParseTree(buffer, path);
}

}  // namespace vireloc::internal
