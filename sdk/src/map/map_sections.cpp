#include "map/map_sections.hpp"

#include <set>

#include "common/binary_io.hpp"

namespace vireloc::internal {
namespace {

constexpr std::uint32_t kMagic = 0x50414D56u;  // "VMAP"
constexpr std::uint32_t kMaxSections = 1024;

}  // namespace

Status ValidateSectionTag(const std::string& tag) {
  bool printable = tag.size() == 4;
  for (char c : tag) printable = printable && c > ' ' && c < 127;
  if (!printable) {
    return Status::Error("section tag '" + tag + "': must be 4 printable ASCII characters");
  }
  return Status::Ok();
}

std::vector<std::uint8_t> WriteSections(std::uint32_t version,
                                        const std::vector<SectionBytes>& sections) {
  ByteWriter writer;
  writer.Put(kMagic);
  writer.Put(version);
  writer.Put(static_cast<std::uint32_t>(sections.size()));
  writer.Put(Crc32(writer.bytes().data(), 12));
  for (const SectionBytes& section : sections) {
    writer.PutArray(section.tag.data(), 4);
    writer.Put(static_cast<std::uint64_t>(section.bytes.size()));
    writer.Put(Crc32(section.bytes.data(), section.bytes.size()));
    writer.PutArray(section.bytes.data(), section.bytes.size());
  }
  return std::move(writer.bytes());
}

Result<std::vector<SectionView>> ReadSections(const std::vector<std::uint8_t>& bytes,
                                              std::uint32_t expected_version,
                                              const std::string& what) {
  ByteReader reader(bytes.data(), bytes.size(), what);
  std::uint32_t magic = 0, version = 0, count = 0, header_crc = 0;
  if (bytes.size() < 16) {
    return Status::Error(what + ": truncated: " + std::to_string(bytes.size()) +
                         " bytes, shorter than the 16-byte map header");
  }
  for (Status s : {reader.Get(&magic), reader.Get(&version), reader.Get(&count),
                   reader.Get(&header_crc)}) {
    if (!s.ok()) return s;
  }
  if (magic != kMagic) return Status::Error(what + ": not a vireloc visual map file (bad magic)");
  if (Crc32(bytes.data(), 12) != header_crc) {
    return Status::Error(what + ": header checksum mismatch (corrupted file)");
  }
  if (version != expected_version) {
    return Status::Error(what + ": map format version " + std::to_string(version) +
                         ": this build reads version " + std::to_string(expected_version));
  }
  if (count > kMaxSections) {
    return Status::Error(what + ": section_count = " + std::to_string(count) +
                         ": must be <= " + std::to_string(kMaxSections));
  }
  std::vector<SectionView> sections;
  std::set<std::string> seen;
  for (std::uint32_t i = 0; i < count; ++i) {
    char tag[4];
    std::uint64_t size = 0;
    std::uint32_t crc = 0;
    for (Status s : {reader.GetArray(tag, 4), reader.Get(&size), reader.Get(&crc)}) {
      if (!s.ok()) return Status::Error(s.message() + " (header of section " + std::to_string(i) + ")");
    }
    SectionView view;
    view.tag.assign(tag, 4);
    if (Status s = ValidateSectionTag(view.tag); !s.ok()) {
      return Status::Error(what + ": section " + std::to_string(i) + ": " + s.message() +
                           " (corrupted file)");
    }
    if (size > reader.remaining()) {
      return Status::Error(what + ": truncated: section '" + view.tag + "' needs " +
                           std::to_string(size) + " bytes, " +
                           std::to_string(reader.remaining()) + " remain");
    }
    if (Status s = reader.Skip(static_cast<std::size_t>(size), &view.data); !s.ok()) return s;
    view.size = static_cast<std::size_t>(size);
    if (Crc32(view.data, view.size) != crc) {
      return Status::Error(what + ": section '" + view.tag + "' checksum mismatch (corrupted file)");
    }
    if (!seen.insert(view.tag).second) {
      return Status::Error(what + ": section '" + view.tag + "' appears twice");
    }
    sections.push_back(view);
  }
  if (reader.remaining() != 0) {
    return Status::Error(what + ": " + std::to_string(reader.remaining()) +
                         " trailing bytes after the last section (corrupted file)");
  }
  return sections;
}

}  // namespace vireloc::internal
