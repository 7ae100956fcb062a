// Checks of a triangulated surface Θ (one or several closed shells, possibly
// sharing interface triangles between material regions).
#pragma once

#include <vector>

#include "lastresort/types.h"

namespace lastresort {

struct SurfaceReport {
  // All index lists are ascending; edge lists hold sorted pairs, ascending.
  std::vector<Index> degenerate_triangles;  // repeated vertex, or zero area (exactly collinear)
  std::vector<Index> duplicate_triangles;   // same vertex triple as an earlier triangle
  std::vector<Index> out_of_range_triangles;  // a vertex index outside [0, #P)
  std::vector<Edge> border_edges;           // edges in exactly one triangle (open surface)
  std::vector<Edge> non_manifold_edges;     // edges in more than two triangles
  // Edges whose two triangles use them in the same direction (inconsistent
  // orientation). Only meaningful at edge-manifold edges.
  std::vector<Edge> misoriented_edges;
  // Pairs (i < j, ascending) of triangle indices that cross, overlap or touch
  // (exact), excluding the contact that neighbours must have: triangles sharing
  // an edge may meet only in that edge, triangles sharing one vertex only in
  // that vertex, others not at all. Degenerate and duplicate triangles are
  // reported above and left out of this test.
  std::vector<std::array<Index, 2>> intersecting_pairs;
  // With allow_interfaces: the second copies of triangles given exactly twice,
  // in opposite orientations, as when each material's closed surface is given
  // on its own. Each pair is one interface triangle (recover_boundary takes it
  // so): not a problem, not a duplicate, and left out of the other checks.
  std::vector<Index> interface_twins;

  bool closed() const { return border_edges.empty(); }
  bool edge_manifold() const { return non_manifold_edges.empty(); }
  bool consistently_oriented() const { return misoriented_edges.empty(); }
  bool ok() const {
    return degenerate_triangles.empty() && duplicate_triangles.empty() &&
           out_of_range_triangles.empty() && border_edges.empty() && non_manifold_edges.empty() &&
           misoriented_edges.empty() && intersecting_pairs.empty();
  }
};

struct SurfaceCheckOptions {
  // Self-intersection search is O(n log n) with a bounding-box tree; it can be
  // skipped when the caller only needs topology.
  bool self_intersections = true;
  // Multi-material surfaces have interface triangles shared by two shells,
  // listed once, or twice in opposite orientations (interface_twins): an edge
  // where k interface sheets meet the outer shells is then in 2 + k triangles
  // (3 where one interface meets the outer surface). When true, edges in 3 or
  // more triangles are not reported as non-manifold, and orientation is not
  // checked at them; edges in two triangles are still checked.
  bool allow_interfaces = false;
};

// Throws Error(non_finite) naming the vertices when a triangle uses a point with
// a NaN or infinite coordinate.
SurfaceReport check_surface(PointsView points, const std::vector<Tri>& surface,
                            const SurfaceCheckOptions& options = {});

}  // namespace lastresort
