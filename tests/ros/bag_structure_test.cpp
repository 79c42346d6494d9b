// The structural check before rosbag reads a bag (ros/bag/bag_structure.hpp): a bag
// rosbag wrote passes; the damaged bags the `bag` fuzz target found, on which rosbag
// itself crashed, are refused with the byte and the reason; so are a truncated bag and
// a file of another kind.
#include "ros/bag/bag_structure.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace vireloc::ros1 {
namespace {

const std::string kInputs = std::string(VIRELOC_SOURCE_DIR) + "/tests/data/fuzz/bag/";

std::string Copy(const std::string& from, std::size_t bytes, const std::string& name) {
  std::ifstream in(from, std::ios::binary);
  std::vector<char> data((std::istreambuf_iterator<char>(in)), {});
  data.resize(std::min(bytes, data.size()));
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path, std::ios::binary)
      .write(data.data(), static_cast<std::streamsize>(data.size()));
  return path;
}

// One record of format 2.0: the header's fields, then the data.
std::string Record(const std::vector<std::pair<std::string, std::string>>& fields,
                   const std::string& data) {
  const auto U32 = [](std::uint32_t v) {
    return std::string(reinterpret_cast<const char*>(&v), 4);
  };
  std::string header;
  for (const auto& [name, value] : fields) {
    header += U32(static_cast<std::uint32_t>(name.size() + 1 + value.size())) + name + "=" + value;
  }
  return U32(static_cast<std::uint32_t>(header.size())) + header +
         U32(static_cast<std::uint32_t>(data.size())) + data;
}

}  // namespace

TEST_CASE("bag structure: an encrypted bag is refused before rosbag loads its plugin", "[ros]") {
  const std::string index_pos(8, '\0'), count(4, '\0');
  const std::string bag = "#ROSBAG V2.0\n" + Record({{"op", std::string(1, '\x03')},
                                                     {"index_pos", index_pos},
                                                     {"conn_count", count},
                                                     {"chunk_count", count},
                                                     {"encryptor", "rosbag/AesCbcEncryptor"}},
                                                    std::string(16, ' '));
  const std::string path =
      (std::filesystem::temp_directory_path() / "vireloc_structure_encrypted.bag").string();
  std::ofstream(path, std::ios::binary) << bag;
  const Status refused = CheckBagStructure(path);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.message() ==
        "byte 13: an encrypted bag ('rosbag/AesCbcEncryptor'): decrypt it with rosbag first");
  // The same header without the encryptor is a (empty, unindexed) bag.
  const std::string plain = "#ROSBAG V2.0\n" + Record({{"op", std::string(1, '\x03')},
                                                       {"index_pos", index_pos},
                                                       {"conn_count", count},
                                                       {"chunk_count", count}},
                                                      std::string(16, ' '));
  std::ofstream(path, std::ios::binary | std::ios::trunc) << plain;
  CHECK(CheckBagStructure(path).ok());
}

TEST_CASE("bag structure: a bag rosbag wrote passes", "[ros]") {
  CHECK(CheckBagStructure(kInputs + "small_mapping_run.bag").ok());
}

TEST_CASE("bag structure: index entries outside their chunk are refused before rosbag reads them",
          "[ros]") {
  Status refused = CheckBagStructure(kInputs + "index_entry_outside_its_chunk_crashes_rosbag.bag");
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.message() == "byte 27071: an index entry points at no message of its chunk");
  refused = CheckBagStructure(kInputs + "index_entry_outside_its_chunk_crashes_rosbag_2.bag");
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.message() == "byte 4117: a record's data in the chunk runs past it");
}

TEST_CASE("bag structure: a truncated bag and another file are refused", "[ros]") {
  const std::string whole = kInputs + "small_mapping_run.bag";
  const auto size = std::filesystem::file_size(whole);
  for (std::size_t bytes : {std::size_t{5}, std::size_t{20}, size / 3, size - 1}) {
    INFO(bytes);
    CHECK_FALSE(CheckBagStructure(Copy(whole, bytes, "vireloc_structure_cut.bag")).ok());
  }
  const Status other = CheckBagStructure(
      Copy(kInputs + "../../../../README.md", 4096, "vireloc_structure_text.bag"));
  REQUIRE_FALSE(other.ok());
  CHECK(other.message() == "byte 0: not a ROS bag of format 2.0 (no '#ROSBAG V2.0' line)");
  CHECK(CheckBagStructure("/nonexistent/x.bag").message() == "cannot open");
}

}  // namespace vireloc::ros1
