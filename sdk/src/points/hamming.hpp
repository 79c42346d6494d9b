// Hamming distance between ORB descriptors. The SDK is built for baseline x86-64
// (no -march=native), where __builtin_popcountll is a slow library call; hot loops
// are therefore compiled twice with VIRELOC_POPCNT_CLONES and the loader picks the
// POPCNT version on CPUs that have it (GCC function multiversioning).
#pragma once

#include "vireloc/orb_features.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define VIRELOC_POPCNT_CLONES __attribute__((target_clones("popcnt", "default")))
#else
#define VIRELOC_POPCNT_CLONES
#endif

namespace vireloc::internal {

// Number of differing bits, in [0, 256]. Inlined into its callers so it takes their
// target (POPCNT instruction inside a VIRELOC_POPCNT_CLONES function).
inline int HammingDistance(const OrbDescriptor& a, const OrbDescriptor& b) {
  return __builtin_popcountll(a[0] ^ b[0]) + __builtin_popcountll(a[1] ^ b[1]) +
         __builtin_popcountll(a[2] ^ b[2]) + __builtin_popcountll(a[3] ^ b[3]);
}

}  // namespace vireloc::internal
