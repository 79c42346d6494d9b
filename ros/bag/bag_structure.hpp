// A structural check of a ROS 1 bag (format 2.0) before rosbag reads it. rosbag trusts
// the offsets and lengths it finds: a damaged index entry that points past its chunk's
// records makes it read outside its buffer and crash (found by the `bag` fuzz target).
// This walks every record of the file and of every chunk (decompressed: none, lz4, bz2)
// and checks that each length fits what holds it, that every index entry points at a
// message record of the chunk before it, and that the bag header and the chunk infos
// point at records. What rosbag then reads is in bounds. Encrypted bags (an encryptor
// plugin named in the bag header) are refused.
#pragma once

#include <string>

#include "vireloc/status.hpp"

namespace vireloc::ros1 {

// Ok, or "byte N: <what is wrong>" (the caller adds the file). Chunks larger than 1 GiB
// decompressed are refused as damage.
Status CheckBagStructure(const std::string& path);

}  // namespace vireloc::ros1
