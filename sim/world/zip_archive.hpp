// Read-only access to the members of a ZIP file (the SweetHome3D furniture packs are
// ZIPs). Wraps minizip so no other file sees its types. Member names are the paths
// stored in the archive, without a leading '/'.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vireloc/status.hpp"

namespace vireloc::sim {

class ZipArchive {
 public:
  // Fails when the file is missing or not a ZIP.
  static Result<std::shared_ptr<ZipArchive>> Open(const std::string& path);
  ~ZipArchive();
  ZipArchive(const ZipArchive&) = delete;
  ZipArchive& operator=(const ZipArchive&) = delete;

  const std::string& path() const { return path_; }
  bool Contains(const std::string& member) const;
  // The whole uncompressed member; an error names the archive and the member.
  // Not thread-safe (minizip keeps one cursor per archive).
  Result<std::vector<std::uint8_t>> Read(const std::string& member) const;
  // The member's uncompressed size in bytes, without reading it (a model's OBJ size is
  // a cheap measure of its triangle count); nullopt when there is no such member.
  std::optional<std::uint64_t> MemberSize(const std::string& member) const;

  // "a/./b/../c" -> "a/c", leading '/' and "./" removed, '\\' -> '/'.
  static std::string NormalizeMemberName(const std::string& name);

 private:
  ZipArchive(std::string path, void* handle);
  // Where each member's header is, so a lookup is not a scan of the central directory
  // (Scopia.sh3f has thousands of members and assimp asks for files many times).
  struct Position {
    std::uint64_t directory_offset;
    std::uint64_t file_number;
    std::uint64_t uncompressed_size;
  };
  void IndexMembers();
  bool Seek(const std::string& normalized_member) const;

  std::string path_;
  void* handle_;  // unzFile
  std::map<std::string, Position> members_;
};

}  // namespace vireloc::sim
