// Sort-based face and edge tables of a tet mesh: the one place where faces
// are matched between tets (face_adjacency, check_conformity, the validator
// and the analysis all build on it).
//
// Faces are bucketed by their smallest vertex with a counting sort, then each
// (small) bucket is sorted by the packed pair of the two other vertices. That
// is linear in the number of faces apart from tiny per-vertex sorts, and needs
// no hash map or per-face allocation, so it scales to millions of tets.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "lastresort/types.h"

namespace lastresort::internal {

// One use of a face by a tet.
struct FaceUse {
  std::uint64_t bc;   // the two larger sorted vertices, b << 32 | c
  Index tet;
  std::uint8_t local; // local face index in the tet (opposite vertex `local`)
  std::uint8_t odd;   // 1 when the tet's outward face is an odd permutation of the sorted triple
};

inline Index high_vertex(std::uint64_t bc) { return static_cast<Index>(bc >> 32); }
inline Index low_vertex(std::uint64_t bc) { return static_cast<Index>(bc & 0xffffffffu); }
inline std::uint64_t pack_pair(Index b, Index c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(b)) << 32) |
         static_cast<std::uint32_t>(c);
}

// Sorts three indices ascending; returns true when that took an odd number of swaps.
bool sort_triple(Index& a, Index& b, Index& c);

struct FaceTable {
  // Uses of the faces whose smallest vertex is a: uses[offsets[a] .. offsets[a+1]),
  // sorted by (bc, tet, local).
  std::vector<std::size_t> offsets;
  std::vector<FaceUse> uses;

  // The uses of the face with sorted vertices key (empty range when absent or out of range).
  std::pair<const FaceUse*, const FaceUse*> find(const Tri& key) const;

  // Calls f(Tri sorted_key, const FaceUse* first, const FaceUse* last) for each
  // distinct face, in ascending key order.
  template <class F>
  void for_each_face(F&& f) const {
    const Index vertex_bound = static_cast<Index>(offsets.size()) - 1;
    for (Index a = 0; a < vertex_bound; ++a) {
      const FaceUse* it = uses.data() + offsets[a];
      const FaceUse* end = uses.data() + offsets[a + 1];
      while (it != end) {
        const FaceUse* run = it;
        while (run != end && run->bc == it->bc) ++run;
        f(Tri{a, high_vertex(it->bc), low_vertex(it->bc)}, it, run);
        it = run;
      }
    }
  }
};

// Face table of the tets t with !skip[t] (skip empty: all tets). Every vertex
// index of an included tet must be in [0, vertex_bound) and the tet's vertices
// distinct; callers check that first.
FaceTable build_face_table(const std::vector<Tet>& tets, Index vertex_bound,
                           const std::vector<char>& skip = {});

// Distinct edges: the larger vertices of the edges whose smaller vertex is a are
// others[offsets[a] .. offsets[a+1]), ascending.
struct EdgeTable {
  std::vector<std::size_t> offsets;
  std::vector<Index> others;
  bool contains(Index a, Index b) const;  // a, b in any order; false when out of range
};

EdgeTable build_edge_table(const std::vector<Tet>& tets, Index vertex_bound);

// Largest vertex index + 1 over the tets (0 for none). Throws Error(invalid_argument)
// naming the first tet with a negative index.
Index vertex_bound_of(const std::vector<Tet>& tets);

}  // namespace lastresort::internal
