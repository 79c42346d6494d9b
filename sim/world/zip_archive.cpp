#include "sim/world/zip_archive.hpp"

#include <unzip.h>

#include <sstream>

namespace vireloc::sim {

Result<std::shared_ptr<ZipArchive>> ZipArchive::Open(const std::string& path) {
  unzFile handle = unzOpen64(path.c_str());
  if (handle == nullptr) {
    return Status::Error(path + ": cannot open as a ZIP archive (missing or corrupt)");
  }
  std::shared_ptr<ZipArchive> archive(new ZipArchive(path, handle));
  archive->IndexMembers();
  return archive;
}

void ZipArchive::IndexMembers() {
  unzFile zip = static_cast<unzFile>(handle_);
  for (int status = unzGoToFirstFile(zip); status == UNZ_OK; status = unzGoToNextFile(zip)) {
    char name[1024];
    unz_file_info64 info{};
    if (unzGetCurrentFileInfo64(zip, &info, name, sizeof(name), nullptr, 0, nullptr, 0) != UNZ_OK) {
      continue;
    }
    unz64_file_pos position{};
    if (unzGetFilePos64(zip, &position) != UNZ_OK) continue;
    members_[NormalizeMemberName(name)] = {position.pos_in_zip_directory, position.num_of_file,
                                           info.uncompressed_size};
  }
}

bool ZipArchive::Seek(const std::string& normalized_member) const {
  const auto it = members_.find(normalized_member);
  if (it == members_.end()) return false;
  unz64_file_pos position{it->second.directory_offset, it->second.file_number};
  return unzGoToFilePos64(static_cast<unzFile>(handle_), &position) == UNZ_OK;
}

ZipArchive::ZipArchive(std::string path, void* handle) : path_(std::move(path)), handle_(handle) {}

ZipArchive::~ZipArchive() { unzClose(static_cast<unzFile>(handle_)); }

std::string ZipArchive::NormalizeMemberName(const std::string& name) {
  std::string unified = name;
  for (char& c : unified) {
    if (c == '\\') c = '/';
  }
  std::vector<std::string> parts;
  std::stringstream stream(unified);
  std::string part;
  while (std::getline(stream, part, '/')) {
    if (part.empty() || part == ".") continue;
    if (part == "..") {
      if (!parts.empty()) parts.pop_back();
      continue;
    }
    parts.push_back(part);
  }
  std::string joined;
  for (const std::string& p : parts) {
    if (!joined.empty()) joined += '/';
    joined += p;
  }
  return joined;
}

bool ZipArchive::Contains(const std::string& member) const {
  // Case-sensitive: ZIP member names are.
  return members_.count(NormalizeMemberName(member)) != 0;
}

std::optional<std::uint64_t> ZipArchive::MemberSize(const std::string& member) const {
  const auto it = members_.find(NormalizeMemberName(member));
  if (it == members_.end()) return std::nullopt;
  return it->second.uncompressed_size;
}

Result<std::vector<std::uint8_t>> ZipArchive::Read(const std::string& member) const {
  unzFile zip = static_cast<unzFile>(handle_);
  const std::string name = NormalizeMemberName(member);
  const std::string where = path_ + ": member '" + name + "'";
  if (!Seek(name)) {
    return Status::Error(where + " not found in the archive");
  }
  unz_file_info64 info{};
  if (unzGetCurrentFileInfo64(zip, &info, nullptr, 0, nullptr, 0, nullptr, 0) != UNZ_OK ||
      unzOpenCurrentFile(zip) != UNZ_OK) {
    return Status::Error(where + " cannot be opened");
  }
  std::vector<std::uint8_t> bytes(info.uncompressed_size);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const int got = unzReadCurrentFile(zip, bytes.data() + done,
                                       static_cast<unsigned>(bytes.size() - done));
    if (got <= 0) break;
    done += static_cast<std::size_t>(got);
  }
  // unzCloseCurrentFile checks the CRC once everything was read.
  const int close_status = unzCloseCurrentFile(zip);
  if (done != bytes.size() || close_status != UNZ_OK) {
    return Status::Error(where + " is truncated or corrupt");
  }
  return bytes;
}

}  // namespace vireloc::sim
