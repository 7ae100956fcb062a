// Exact contact tests between mesh elements given by vertex ids, for the hot
// loops of boundary recovery. Elements that share vertices make the general
// tests of intersections.h evaluate orientations of repeated points, which are
// exactly zero but defeat the floating-point filter and take the slow exact
// path. Here an orientation with a repeated id is answered 0 without any
// predicate, and cheap exact rejections (a separating plane) settle most pairs
// before the general test is called. Every answer equals the general test's.
#pragma once

#include <cstdint>
#include <vector>

#include "internal/carving.h"
#include "lastresort/intersections.h"

namespace lastresort::internal {

// orient3d of four mesh vertices; exactly 0 when two ids coincide.
int orient_ids(const WorkMesh& mesh, Index a, Index b, Index c, Index d);

// Whether triangle t and triangle s (ids; t nondegenerate or not) are proven
// not to cross beyond their shared vertices: the vertices of one that are not
// shared lie strictly on one side of the other's plane. Then they meet in the
// shared vertices (and the edge between them) only: triangle_triangle gives
// disjoint (no shared vertex) or touching.
bool separated_by_plane(const WorkMesh& mesh, const Tri& t, const Tri& s);

// triangle_triangle(t, s) on mesh vertices, settled without it when
// separated_by_plane proves the answer.
Contact triangle_contact(const WorkMesh& mesh, const Tri& t, const Tri& s);

// triangle_meets_open_tet(tri, tet) on mesh vertices, rejecting first by the
// tet's face planes (a face with the whole triangle on its closed outer side).
bool triangle_meets_open_tet_ids(const WorkMesh& mesh, const Tri& tri, const Tet& tet);

// The sides of mesh vertices relative to the plane of one triangle, each
// computed once (the seed search asks about the same vertices many times).
class PlaneSides {
 public:
  // A collinear triangle has no plane: then cuts_open_tet answers true.
  void reset(const WorkMesh& mesh, const Tri& tri);
  // False only when no point of the open tet is on the plane: then no open
  // tet point is on the triangle either (triangle_meets_open_tet is false).
  bool cuts_open_tet(const Tet& tet);

 private:
  int side(Index v);
  const WorkMesh* mesh_ = nullptr;
  Tri tri_{};
  bool flat_ = false;
  std::vector<std::uint32_t> stamp_;
  std::vector<signed char> side_;
  std::uint32_t current_ = 0;
};

}  // namespace lastresort::internal
