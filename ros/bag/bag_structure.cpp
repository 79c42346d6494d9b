#include "ros/bag/bag_structure.hpp"

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <vector>

namespace vireloc::ros1 {
namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;
constexpr std::uint64_t kMaxChunkBytes = 1ULL << 30;
// The record ops of format 2.0.
constexpr std::uint8_t kMessageData = 0x02, kBagHeader = 0x03, kIndexData = 0x04, kChunk = 0x05,
                       kChunkInfo = 0x06, kConnection = 0x07;

using Fields = std::map<std::string, std::string>;

std::string At(std::uint64_t offset, const std::string& what) {
  return "byte " + std::to_string(offset) + ": " + what;
}

std::uint32_t U32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);  // format 2.0 is little-endian, as are our machines
  return v;
}

// A record header's fields: (u32 length, "name=value") repeated over `size` bytes.
Result<Fields> ParseFields(const std::uint8_t* p, std::uint64_t size, std::uint64_t offset) {
  Fields fields;
  std::uint64_t i = 0;
  while (i < size) {
    if (size - i < 4) return Status::Error(At(offset, "a header field's length is cut off"));
    const std::uint32_t length = U32(p + i);
    i += 4;
    if (length > size - i) return Status::Error(At(offset, "a header field runs past its header"));
    const std::string field(reinterpret_cast<const char*>(p + i), length);
    const std::size_t equals = field.find('=');
    if (equals == std::string::npos) return Status::Error(At(offset, "a header field without '='"));
    fields[field.substr(0, equals)] = field.substr(equals + 1);
    i += length;
  }
  return fields;
}

// A field of exactly `bytes` bytes (a u32 or u64), or an error.
template <typename T>
Result<T> Number(const Fields& fields, const std::string& name, std::uint64_t offset) {
  auto found = fields.find(name);
  if (found == fields.end() || found->second.size() != sizeof(T))
    return Status::Error(
        At(offset, "field '" + name + "' missing or not " + std::to_string(sizeof(T)) + " bytes"));
  T value;
  std::memcpy(&value, found->second.data(), sizeof(T));
  return value;
}

Result<std::uint8_t> Op(const Fields& fields, std::uint64_t offset) {
  auto found = fields.find("op");
  if (found == fields.end() || found->second.size() != 1)
    return Status::Error(At(offset, "a record without its one-byte 'op'"));
  return static_cast<std::uint8_t>(found->second[0]);
}

// The records inside a decompressed chunk: all in bounds, only messages and
// connections; the offsets of the message records.
Result<std::set<std::uint32_t>> ChunkMessages(const std::vector<std::uint8_t>& chunk,
                                              std::uint64_t chunk_offset) {
  std::set<std::uint32_t> messages;
  std::uint64_t i = 0;
  while (i < chunk.size()) {
    const std::uint64_t left = chunk.size() - i;
    if (left < 4) return Status::Error(At(chunk_offset, "a record in the chunk is cut off"));
    const std::uint32_t header_length = U32(&chunk[i]);
    if (header_length > left - 4 || left - 4 - header_length < 4)
      return Status::Error(At(chunk_offset, "a record header in the chunk runs past it"));
    auto fields = ParseFields(&chunk[i + 4], header_length, chunk_offset);
    if (!fields.ok()) return fields.status();
    const std::uint32_t data_length = U32(&chunk[i + 4 + header_length]);
    if (data_length > left - 8 - header_length)
      return Status::Error(At(chunk_offset, "a record's data in the chunk runs past it"));
    auto op = Op(*fields, chunk_offset);
    if (!op.ok()) return op.status();
    if (*op == kMessageData) {
      if (!Number<std::uint32_t>(*fields, "conn", chunk_offset).ok() ||
          !Number<std::uint64_t>(*fields, "time", chunk_offset).ok())
        return Status::Error(At(chunk_offset, "a message record without conn and time"));
      messages.insert(static_cast<std::uint32_t>(i));
    } else if (*op == kConnection) {
      if (Status s = ParseFields(&chunk[i + 8 + header_length], data_length, chunk_offset).status();
          !s.ok())
        return s;
    } else {
      return Status::Error(At(chunk_offset, "a chunk holds a record of op " + std::to_string(*op)));
    }
    i += 8ULL + header_length + data_length;
  }
  return messages;
}

// The chunk's records into `out` (its buffer reused from chunk to chunk: a bag's chunks
// are all about the same size, and fresh buffers cost more than the decompression).
Status Decompress(const Fields& fields, std::vector<std::uint8_t>* data,
                  std::vector<std::uint8_t>* out, std::uint64_t offset) {
  auto size = Number<std::uint32_t>(fields, "size", offset);
  if (!size.ok()) return size.status();
  auto compression = fields.find("compression");
  if (compression == fields.end()) return Status::Error(At(offset, "a chunk without compression"));
  if (*size > kMaxChunkBytes) return Status::Error(At(offset, "a chunk of more than 1 GiB"));
  if (compression->second == "none") {
    if (data->size() != *size) return Status::Error(At(offset, "a chunk's size is not its data's"));
    out->swap(*data);
    return Status::Ok();
  }
  out->resize(*size);
  unsigned int out_size = *size;
  bool ok = false;
  if (compression->second == "lz4") {
    ok = roslz4_buffToBuffDecompress(reinterpret_cast<char*>(data->data()),
                                     static_cast<unsigned int>(data->size()),
                                     reinterpret_cast<char*>(out->data()), &out_size) == ROSLZ4_OK;
  } else if (compression->second == "bz2") {
    ok = BZ2_bzBuffToBuffDecompress(reinterpret_cast<char*>(out->data()), &out_size,
                                    reinterpret_cast<char*>(data->data()),
                                    static_cast<unsigned int>(data->size()), 0, 0) == BZ_OK;
  } else {
    return Status::Error(At(offset, "a chunk compressed as '" + compression->second + "'"));
  }
  if (!ok || out_size != *size)
    return Status::Error(At(offset, "a chunk that does not decompress to its size"));
  return Status::Ok();
}

// Walks the file's records in order.
class Walker {
 public:
  explicit Walker(std::ifstream& in, std::uint64_t size) : in_(in), size_(size) {}

  Status Walk() {
    std::uint64_t offset = kMagicSize;
    while (offset < size_) {
      if (Status s = Record(offset); !s.ok()) return s;
    }
    if (!have_header_) return Status::Error(At(kMagicSize, "no bag header record"));
    if (index_pos_ != 0 && !starts_.count(index_pos_))
      return Status::Error(At(kMagicSize, "the bag header's index_pos is not a record"));
    for (std::uint64_t position : chunk_positions_) {
      if (!chunks_.count(position))
        return Status::Error(At(position, "a chunk info points at no chunk"));
    }
    return Status::Ok();
  }

 private:
  Result<std::vector<std::uint8_t>> Read(std::uint64_t offset, std::uint64_t length) {
    std::vector<std::uint8_t> bytes;
    if (Status s = ReadInto(offset, length, &bytes); !s.ok()) return s;
    return bytes;
  }

  Status ReadInto(std::uint64_t offset, std::uint64_t length, std::vector<std::uint8_t>* bytes) {
    if (length > size_ - offset) return Status::Error(At(offset, "a record runs past the file"));
    if (length > kMaxChunkBytes) return Status::Error(At(offset, "a record of more than 1 GiB"));
    bytes->resize(length);
    in_.seekg(static_cast<std::streamoff>(offset));
    in_.read(reinterpret_cast<char*>(bytes->data()), static_cast<std::streamsize>(length));
    if (!in_) return Status::Error(At(offset, "cannot read"));
    return Status::Ok();
  }

  Status Record(std::uint64_t& offset) {
    const std::uint64_t start = offset;
    starts_.insert(start);
    auto header_length = Read(offset, 4);
    if (!header_length.ok()) return header_length.status();
    auto header = Read(offset + 4, U32(header_length->data()));
    if (!header.ok()) return header.status();
    auto fields = ParseFields(header->data(), header->size(), start);
    if (!fields.ok()) return fields.status();
    auto data_length = Read(offset + 4 + header->size(), 4);
    if (!data_length.ok()) return data_length.status();
    const std::uint64_t data_offset = offset + 8 + header->size();
    const std::uint32_t length = U32(data_length->data());
    if (length > size_ - data_offset)
      return Status::Error(At(start, "a record runs past the file"));
    offset = data_offset + length;
    auto op = Op(*fields, start);
    if (!op.ok()) return op.status();
    switch (*op) {
      case kBagHeader: {
        auto index_pos = Number<std::uint64_t>(*fields, "index_pos", start);
        if (!index_pos.ok()) return index_pos.status();
        index_pos_ = *index_pos;
        have_header_ = true;
        // An encrypted bag makes rosbag load the named plugin (pluginlib) and ask GPG for
        // keys; the chunks would not be records we could check anyway.
        if (auto encryptor = fields->find("encryptor");
            encryptor != fields->end() && encryptor->second != "rosbag/NoEncryptor") {
          return Status::Error(At(start, "an encrypted bag ('" + encryptor->second +
                                             "'): decrypt it with rosbag first"));
        }
        return Status::Ok();
      }
      case kChunk: {
        if (Status s = ReadInto(data_offset, length, &compressed_); !s.ok()) return s;
        if (Status s = Decompress(*fields, &compressed_, &chunk_, start); !s.ok()) return s;
        auto messages = ChunkMessages(chunk_, start);
        if (!messages.ok()) return messages.status();
        chunk_messages_ = std::move(*messages);
        chunks_.insert(start);
        have_chunk_ = true;
        return Status::Ok();
      }
      case kIndexData:
        return IndexData(*fields, data_offset, length, start);
      case kChunkInfo: {
        auto position = Number<std::uint64_t>(*fields, "chunk_pos", start);
        auto count = Number<std::uint32_t>(*fields, "count", start);
        if (!position.ok() || !count.ok())
          return Status::Error(At(start, "a chunk info without chunk_pos and count"));
        if (length != 8ULL * *count)
          return Status::Error(At(start, "a chunk info's data is not 8 bytes per connection"));
        chunk_positions_.insert(*position);
        return Status::Ok();
      }
      case kConnection: {
        auto data = Read(data_offset, length);
        if (!data.ok()) return data.status();
        if (!Number<std::uint32_t>(*fields, "conn", start).ok())
          return Status::Error(At(start, "a connection record without conn"));
        return ParseFields(data->data(), data->size(), start).status();
      }
      case kMessageData:
        return Status::Ok();  // outside chunks rosbag 2.0 never reads them
      default:
        return Status::Error(At(start, "a record of unknown op " + std::to_string(*op)));
    }
  }

  // Entries (time u32 + u32, offset u32) into the chunk just before.
  Status IndexData(const Fields& fields, std::uint64_t data_offset, std::uint32_t length,
                   std::uint64_t start) {
    if (!have_chunk_) return Status::Error(At(start, "an index record before any chunk"));
    auto version = Number<std::uint32_t>(fields, "ver", start);
    auto count = Number<std::uint32_t>(fields, "count", start);
    if (!version.ok() || !count.ok() || *version != 1)
      return Status::Error(At(start, "an index record without ver 1 and count"));
    if (length != 12ULL * *count)
      return Status::Error(At(start, "an index record's data is not 12 bytes per entry"));
    auto entries = Read(data_offset, length);
    if (!entries.ok()) return entries.status();
    for (std::uint32_t e = 0; e < *count; ++e) {
      if (!chunk_messages_.count(U32(&(*entries)[12 * e + 8])))
        return Status::Error(At(start, "an index entry points at no message of its chunk"));
    }
    return Status::Ok();
  }

  std::ifstream& in_;
  std::uint64_t size_;
  std::set<std::uint64_t> starts_, chunks_, chunk_positions_;
  std::set<std::uint32_t> chunk_messages_;
  std::vector<std::uint8_t> compressed_, chunk_;  // reused
  std::uint64_t index_pos_ = 0;
  bool have_header_ = false, have_chunk_ = false;
};

}  // namespace

Status CheckBagStructure(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return Status::Error("cannot open");
  const auto end = in.tellg();
  if (end < 0) return Status::Error("cannot read");
  const std::uint64_t size = static_cast<std::uint64_t>(end);
  char magic[kMagicSize] = {};
  in.seekg(0);
  in.read(magic, kMagicSize);
  if (!in || std::memcmp(magic, kMagic, kMagicSize) != 0)
    return Status::Error("byte 0: not a ROS bag of format 2.0 (no '#ROSBAG V2.0' line)");
  return Walker(in, size).Walk();
}

}  // namespace vireloc::ros1
