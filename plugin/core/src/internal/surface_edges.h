// The edges of a triangulated surface grouped by their smaller vertex: the one
// edge table behind the surface checks (border, misoriented and non-manifold
// edges) and the surface's connected parts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lastresort/types.h"

namespace lastresort::internal {

// One use of an edge by a triangle, packed so that a plain sort orders a group
// by (larger vertex, triangle, direction): larger << 32 | triangle << 1 | reversed,
// where reversed means the triangle runs along the edge from the larger vertex
// to the smaller.
struct SurfaceEdgeUse {
  std::uint64_t key;
  Index larger() const { return static_cast<Index>(key >> 32); }
  Index triangle() const { return static_cast<Index>((key & 0xffffffffu) >> 1); }
  bool reversed() const { return (key & 1u) != 0; }
};

struct SurfaceEdges {
  // The uses of edges whose smaller vertex is a: uses[offsets[a] .. offsets[a+1]),
  // sorted; uses of one edge are adjacent.
  std::vector<std::size_t> offsets;
  std::vector<SurfaceEdgeUse> uses;
};

// Edge table of the triangles f with usable[f] (usable empty: all). Vertex
// indices must be in [0, vertex_bound). Linear apart from the sorts of the
// (small) groups.
SurfaceEdges surface_edges(const std::vector<Tri>& surface, Index vertex_bound,
                           const std::vector<char>& usable = {});

}  // namespace lastresort::internal
