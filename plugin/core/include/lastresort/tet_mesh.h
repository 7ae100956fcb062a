// A tetrahedral mesh over a point array, and its derived topology.
// Orientation conventions: see types.h.
#pragma once

#include <vector>

#include "lastresort/types.h"

namespace lastresort {

struct TetMesh {
  std::vector<Point> points;      // #P×3
  std::vector<Tet> tets;          // #T×4, positively oriented
  std::vector<Index> materials;   // #T material ids, or empty (one material)
};

// A face as the sorted vertex triple, for set comparisons independent of orientation.
Tri sorted_face(Tri f);
Edge sorted_edge(Index a, Index b);

// For each tet t and local face i (opposite vertex i), the tet across that face,
// or -1 on the boundary. Result is #T×4. Throws Error(invalid_mesh) naming the
// tets when a face is in more than two tets or a shared face is not oppositely oriented.
std::vector<std::array<Index, 4>> face_adjacency(TetsView tets);

// Outward-oriented faces that belong to exactly one tet (as (tet, local face) pairs
// and as vertex triples, in tet order).
struct BoundaryFace {
  Index tet;
  int local_face;
  Tri vertices;  // oriented outward
};
std::vector<BoundaryFace> boundary_faces(TetsView tets);

// Faces separating two tets of different material (oriented outward from the tet
// with the smaller material id), for multi-material meshes.
std::vector<BoundaryFace> interface_faces(TetsView tets,
                                          const std::vector<Index>& materials);

// All faces of the mesh as sorted triples, each once, sorted.
std::vector<Tri> all_faces(TetsView tets);

// All edges of the mesh as sorted pairs, each once, sorted.
std::vector<Edge> all_edges(TetsView tets);

// Vertex→tets incidence in CSR form: tets of vertex v are
// tet_ids[offsets[v] .. offsets[v+1]). `point_count` sizes offsets (#P+1).
struct VertexTets {
  std::vector<Index> offsets;
  std::vector<Index> tet_ids;
};
VertexTets vertex_tets(TetsView tets, Index point_count);

// Structural conformity problems of a tet mesh (no geometry).
struct ConformityReport {
  std::vector<Index> out_of_range_tets;     // a vertex index outside [0, #P)
  std::vector<Index> repeated_vertex_tets;  // a tet with a repeated vertex
  std::vector<Tri> overshared_faces;        // faces in more than two tets
  std::vector<Tri> misoriented_faces;       // faces shared by two tets with the same orientation
  bool ok() const {
    return out_of_range_tets.empty() && repeated_vertex_tets.empty() && overshared_faces.empty() &&
           misoriented_faces.empty();
  }
};
ConformityReport check_conformity(TetsView tets, Index point_count);

}  // namespace lastresort
