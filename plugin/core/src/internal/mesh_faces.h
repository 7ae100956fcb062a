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

#include "internal/page_allocator.h"
#include "lastresort/types.h"

namespace lastresort::internal {

// One use of a face by a tet, in 12 bytes (the tables of a 10-million-tet mesh
// hold 40 million of these): the two larger sorted vertices, and the tet, the
// local face index (opposite vertex `local`) and whether the tet's outward face
// is an odd permutation of the sorted triple, packed as tet << 3 | local << 1 | odd.
struct FaceUse {
  std::uint32_t b, c;
  std::uint32_t code;
  FaceUse() {}  // left uninitialized: tables fill every entry
  FaceUse(Index b_, Index c_, Index tet, int local, bool odd_)
      : b(static_cast<std::uint32_t>(b_)),
        c(static_cast<std::uint32_t>(c_)),
        code(static_cast<std::uint32_t>(tet) << 3 | static_cast<std::uint32_t>(local) << 1 |
             static_cast<std::uint32_t>(odd_)) {}
  Index tet() const { return static_cast<Index>(code >> 3); }
  int local() const { return static_cast<int>(code >> 1 & 3u); }
  bool odd() const { return (code & 1u) != 0; }
  bool same_face(const FaceUse& o) const { return b == o.b && c == o.c; }
};

// Tets a face table can index (the packed code above).
inline constexpr std::size_t kMaxTableTets = std::size_t{1} << 29;

// Sorts three indices ascending; returns true when that took an odd number of swaps.
// Inline: it runs once per face of every table.
inline bool sort_triple(Index& a, Index& b, Index& c) {
  bool odd = false;
  if (a > b) { std::swap(a, b); odd = !odd; }
  if (b > c) { std::swap(b, c); odd = !odd; }
  if (a > b) { std::swap(a, b); odd = !odd; }
  return odd;
}

// Vertex ids of a table. When the tets use few vertices out of a large index
// range (a local patch of a big mesh), the table works on compact local ids,
// the ranks of the used vertices; the mapping is monotone, so sorted order and
// orientation parity are the same in both numberings.
struct VertexIds {
  bool remapped = false;
  std::vector<Index> global;  // when remapped: local id → global id, ascending
  Index to_global(Index v) const { return remapped ? global[v] : v; }
  Index to_local(Index v) const;  // -1 when v is not a vertex of the table
};

struct FaceTable {
  // Uses of the faces whose smallest (local) vertex is a: uses[offsets[a] .. offsets[a+1]),
  // sorted by (b, c, tet, local).
  std::vector<std::size_t> offsets;
  PageVector<FaceUse> uses;  // its own mapping (page_allocator.h): freed after each check
  VertexIds ids;

  // Local vertex ids run over [0, vertex_count()).
  Index vertex_count() const { return static_cast<Index>(offsets.size()) - 1; }

  // The uses of the face with sorted (global) vertices key; empty when absent.
  std::pair<const FaceUse*, const FaceUse*> find(const Tri& key) const;

  // Calls f(Tri sorted_key, const FaceUse* first, const FaceUse* last) for each
  // distinct face, in ascending key order; keys are global vertex ids.
  template <class F>
  void for_each_face(F&& f) const {
    for_each_face(0, vertex_count(), f);
  }
  // The same for the faces whose smallest (local) vertex is in [first_vertex,
  // last_vertex): disjoint ranges visit disjoint faces, so they can run on
  // threads of their own.
  template <class F>
  void for_each_face(Index first_vertex, Index last_vertex, F&& f) const {
    for (Index a = first_vertex; a < last_vertex; ++a) {
      const FaceUse* it = uses.data() + offsets[a];
      const FaceUse* end = uses.data() + offsets[a + 1];
      while (it != end) {
        const FaceUse* run = it;
        while (run != end && run->same_face(*it)) ++run;
        f(Tri{ids.to_global(a), ids.to_global(static_cast<Index>(it->b)),
              ids.to_global(static_cast<Index>(it->c))},
          it, run);
        it = run;
      }
    }
  }
};

// Face table of the tets t with !skip[t] (skip empty: all tets). Every vertex
// index of an included tet must be in [0, vertex_bound) and the tet's vertices
// distinct; callers check that first. At most kMaxTableTets tets (else Error).
// The buckets are sorted on up to `threads` threads (<= 0: every core); the
// table is the same for any count.
FaceTable build_face_table(TetsView tets, Index vertex_bound,
                           const std::vector<char>& skip = {}, int threads = 0);

// Distinct edges: the larger vertices of the edges whose smaller vertex is a are
// others[offsets[a] .. offsets[a+1]), ascending.
struct EdgeTable {
  std::vector<std::size_t> offsets;  // by local id, as in FaceTable
  std::vector<Index> others;         // local ids
  VertexIds ids;
  bool contains(Index a, Index b) const;  // global a, b in any order; false when absent
  Edge edge(Index local_a, std::size_t k) const {
    return {ids.to_global(local_a), ids.to_global(others[k])};
  }
};

EdgeTable build_edge_table(TetsView tets, Index vertex_bound);

// Largest vertex index + 1 over the tets (0 for none). Throws Error(invalid_argument)
// naming the first tet with a negative index.
Index vertex_bound_of(TetsView tets);

}  // namespace lastresort::internal
