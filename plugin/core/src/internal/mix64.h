// splitmix64's finalizer: a well-mixed 64-bit hash, for the Zobrist keys of
// search fronts, the BRIO rounds of the insertion order and the seeded
// candidate orders of restarts.
#pragma once

#include <cstdint>

namespace lastresort::internal {

inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace lastresort::internal
