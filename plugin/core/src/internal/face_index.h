// Θ's triangles by vertex set: a static open-addressing table from a sorted
// triple to its index in the surface array. Recovery looks up every face of
// every tet it replaces here (an unordered_map took 3-4% of a recovery run in
// hashing and pointer chasing); the table is read-only once built, so lookups
// from several threads need no lock, and it holds 16 bytes per slot instead
// of a heap node per triangle.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lastresort/tet_mesh.h"
#include "lastresort/types.h"

namespace lastresort::internal {

class FaceIndex {
 public:
  FaceIndex() = default;
  // The first of several triangles with the same vertices wins.
  explicit FaceIndex(const std::vector<Tri>& surface) {
    std::size_t capacity = 16;
    while (capacity < 2 * surface.size()) capacity *= 2;
    slots_.assign(capacity, Slot{});
    mask_ = capacity - 1;
    for (Index f = 0; f < static_cast<Index>(surface.size()); ++f) {
      const Tri key = sorted_face(surface[f]);
      std::size_t i = hash(key) & mask_;
      while (slots_[i].face >= 0 && slots_[i].key != key) i = (i + 1) & mask_;
      if (slots_[i].face < 0) slots_[i] = {key, f};
    }
  }

  // The surface index of the triangle with these vertices (any order), or -1.
  Index find(const Tri& face) const {
    if (slots_.empty()) return -1;
    const Tri key = sorted_face(face);
    for (std::size_t i = hash(key) & mask_;; i = (i + 1) & mask_) {
      if (slots_[i].face < 0) return -1;
      if (slots_[i].key == key) return slots_[i].face;
    }
  }
  bool contains(const Tri& face) const { return find(face) >= 0; }

 private:
  struct Slot {
    Tri key{};
    Index face = -1;
  };
  static std::size_t hash(const Tri& t) {
    std::uint64_t h = static_cast<std::uint32_t>(t[0]);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(t[1]);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(t[2]);
    h *= 0x9E3779B97F4A7C15ull;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
};

}  // namespace lastresort::internal
