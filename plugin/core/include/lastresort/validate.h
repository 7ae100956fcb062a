// The exact validator: the postcondition of every pipeline in the core.
//
// A mesh (points, tets) is a valid Steiner-free conforming mesh of a surface Θ iff
//  1. every tet is strictly positively oriented (exact orient3d > 0);
//  2. each face is in at most two tets, and a shared face is used with opposite
//     orientations by its two tets;
//  3. every outward-oriented boundary face of the mesh is a triangle of Θ with
//     Θ's orientation (so, with 4, the boundary is exactly Θ's outer shells and
//     Θ's interface triangles are interior faces);
//  4. every triangle of Θ (interfaces included) is a face of the mesh;
//  5. the vertex set is unchanged: the caller's point array is used as given and
//     every vertex of Θ is a mesh vertex.
// 1-3 imply that the tets tile the volume enclosed by Θ exactly once: the number
// of tets covering a generic point equals the winding number of the oriented
// boundary around it, which is 1 inside an embedded Θ and 0 outside.
#pragma once

#include <string>
#include <vector>

#include "lastresort/types.h"

namespace lastresort {

// Index lists are ascending. Face lists are in ascending order of the sorted
// vertex triple; overshared/misoriented faces are given as sorted triples,
// extra/flipped boundary faces as the mesh's outward-oriented face.
struct ValidationReport {
  std::vector<Index> out_of_range_tets;     // vertex index outside [0, #P)
  // orient3d <= 0 (inverted or flat), a repeated vertex, or a non-finite coordinate
  std::vector<Index> non_positive_tets;
  std::vector<Tri> overshared_faces;        // in more than two tets
  std::vector<Tri> misoriented_faces;       // shared by two tets with the same orientation
  // Tets covered twice: for each set of tets connected through shared faces,
  // the first tet with a representable interior point, when the mesh boundary
  // winds around that point other than once (another part of the mesh overlaps
  // it); and the tets of mesh boundary faces that cross or overlap (a part
  // folding over itself: positive tets matched face to face cover a point as
  // often as the boundary winds around it).
  std::vector<Index> overlapping_tets;
  std::vector<Tri> extra_boundary_faces;    // mesh boundary faces that are not outer Θ triangles
  std::vector<Tri> flipped_boundary_faces;  // on Θ but oriented against it
  std::vector<Index> missing_surface_faces; // Θ triangles (indices) that are not mesh faces
  std::vector<Index> missing_vertices;      // Θ vertices that no tet uses
  std::vector<Index> material_mismatch_faces; // Θ interface triangles not separating materials (when given)

  bool valid() const {
    return out_of_range_tets.empty() && non_positive_tets.empty() && overshared_faces.empty() &&
           misoriented_faces.empty() && overlapping_tets.empty() && extra_boundary_faces.empty() &&
           flipped_boundary_faces.empty() && missing_surface_faces.empty() &&
           missing_vertices.empty() && material_mismatch_faces.empty();
  }
  // One line per kind of problem, naming up to a few elements; "valid" when valid().
  std::string summary() const;
};

// Validates `tets` over `points` against the surface Θ. When `surface` is empty,
// checks 1-2 only (a mesh on its own). Throws Error(invalid_argument) naming the
// triangles when a Θ vertex index is outside [0, #P), or when `materials` has
// the wrong size. When `materials` is given (#T), every
// Θ triangle that is interior to the mesh must separate two different materials.
ValidationReport validate(PointsView points, TetsView tets,
                          const std::vector<Tri>& surface,
                          const std::vector<Index>& materials = {});

}  // namespace lastresort
