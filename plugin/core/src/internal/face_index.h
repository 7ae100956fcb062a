// Θ's triangles by vertex set. Each triangle is listed once, under its
// smallest vertex, with its other two: a lookup reads one vertex's short run
// (two triangles on average on a closed surface). Recovery looks up every face
// of every tet it replaces here; the table is read-only once built, so lookups
// from several threads need no lock. 12 bytes per triangle and 4 per vertex:
// the open-addressing table it replaced held 16 bytes per slot at a load of a
// third (51 bytes per triangle), a tenth of a large recovery's peak memory.
#pragma once

#include <cstddef>
#include <vector>

#include "lastresort/tet_mesh.h"
#include "lastresort/types.h"

namespace lastresort::internal {

class FaceIndex {
 public:
  FaceIndex() = default;
  // The first of several triangles with the same vertices wins.
  explicit FaceIndex(const std::vector<Tri>& surface);

  // The surface index of the triangle with these vertices (any order), or -1.
  Index find(const Tri& face) const {
    const Tri key = sorted_face(face);
    if (key[0] < 0 || static_cast<std::size_t>(key[0]) + 1 >= first_.size()) return -1;
    const auto smallest = static_cast<std::size_t>(key[0]);
    for (Index e = first_[smallest]; e < first_[smallest + 1]; ++e)
      if (others_[e].second == key[1] && others_[e].third == key[2]) return others_[e].face;
    return -1;
  }
  bool contains(const Tri& face) const { return find(face) >= 0; }

 private:
  struct Others {
    Index second, third;  // the triangle's other vertices, ascending
    Index face;
  };
  // The triangles whose smallest vertex is v: others_[first_[v] .. first_[v + 1]),
  // in surface order.
  std::vector<Index> first_{0};
  std::vector<Others> others_;
};

}  // namespace lastresort::internal
