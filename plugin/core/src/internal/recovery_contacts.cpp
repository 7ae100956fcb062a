#include "internal/recovery_contacts.h"

#include <algorithm>

#include "internal/predicates_inline.h"
#include "lastresort/predicates.h"

namespace lastresort::internal {

namespace {

bool has(const Tri& t, Index v) { return t[0] == v || t[1] == v || t[2] == v; }

// True when the vertices of `s` not in `t` are at least one and all strictly
// on one side of t's plane.
bool others_on_one_side(const WorkMesh& mesh, const Tri& t, const Tri& s) {
  int side = 0;
  for (Index v : s) {
    if (has(t, v)) continue;
    const int o = orient_ids(mesh, t[0], t[1], t[2], v);
    if (o == 0 || (side != 0 && o != side)) return false;
    side = o;
  }
  return side != 0;
}

}  // namespace

int orient_ids(const WorkMesh& mesh, Index a, Index b, Index c, Index d) {
  if (a == b || a == c || a == d || b == c || b == d || c == d) return 0;
  return orient3d_inline(mesh.point(a), mesh.point(b), mesh.point(c), mesh.point(d));
}

bool separated_by_plane(const WorkMesh& mesh, const Tri& t, const Tri& s) {
  return others_on_one_side(mesh, t, s) || others_on_one_side(mesh, s, t);
}

Contact triangle_contact(const WorkMesh& mesh, const Tri& t, const Tri& s) {
  if (separated_by_plane(mesh, t, s))
    return has(t, s[0]) || has(t, s[1]) || has(t, s[2]) ? Contact::touching : Contact::disjoint;
  return triangle_triangle(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]),
                           mesh.point(s[0]), mesh.point(s[1]), mesh.point(s[2]));
}

bool triangle_meets_open_tet_ids(const WorkMesh& mesh, const Tri& tri, const Tet& tet) {
  const int orientation = orient_ids(mesh, tet[0], tet[1], tet[2], tet[3]);
  if (orientation == 0) return false;  // a flat tet has no interior
  // The open tet lies strictly inside each face's half-space (the side of the
  // opposite vertex): a triangle on the closed other side of one misses it.
  for (int i = 0; i < 4; ++i) {
    bool all_outside = true;
    for (int k = 0; k < 3 && all_outside; ++k) {
      Tet w = tet;
      w[i] = tri[k];
      all_outside = orientation * orient_ids(mesh, w[0], w[1], w[2], w[3]) <= 0;
    }
    if (all_outside) return false;
  }
  // A triangle vertex x off the tet, seen from a shared vertex v strictly inside
  // the three face planes through v: points of the segment vx near v are inside
  // the open tet (strictly inside those planes, and near v, which is strictly
  // inside the fourth), so the triangle meets it.
  for (int iv = 0; iv < 4; ++iv) {
    if (tet[iv] != tri[0] && tet[iv] != tri[1] && tet[iv] != tri[2]) continue;
    for (Index x : tri) {
      if (x == tet[0] || x == tet[1] || x == tet[2] || x == tet[3]) continue;
      bool inside = true;
      for (int i = 0; i < 4 && inside; ++i) {
        if (i == iv) continue;
        Tet w = tet;
        w[i] = x;
        inside = orientation * orient_ids(mesh, w[0], w[1], w[2], w[3]) > 0;
      }
      if (inside) return true;
    }
  }
  return triangle_meets_open_tet(mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2]),
                                 mesh.point(tet[0]), mesh.point(tet[1]), mesh.point(tet[2]),
                                 mesh.point(tet[3]));
}

void PlaneSides::reset(const WorkMesh& mesh, const Tri& tri) {
  mesh_ = &mesh;
  tri_ = tri;
  const double *a = mesh.point(tri[0]), *b = mesh.point(tri[1]), *c = mesh.point(tri[2]);
  flat_ = orient2d_projected(a, b, c, 0) == 0 && orient2d_projected(a, b, c, 1) == 0 &&
          orient2d_projected(a, b, c, 2) == 0;
  if (stamp_.size() < mesh.points.size()) {
    stamp_.resize(mesh.points.size(), 0);
    side_.resize(mesh.points.size(), 0);
  }
  if (++current_ == 0) {  // wrapped: forget every mark
    std::fill(stamp_.begin(), stamp_.end(), 0);
    current_ = 1;
  }
}

int PlaneSides::side(Index v) {
  if (stamp_[v] != current_) {
    stamp_[v] = current_;
    side_[v] = static_cast<signed char>(orient_ids(*mesh_, tri_[0], tri_[1], tri_[2], v));
  }
  return side_[v];
}

bool PlaneSides::cuts_open_tet(const Tet& tet) {
  if (flat_) return true;
  bool above = false, below = false;
  for (Index v : tet) {
    const int s = side(v);
    above = above || s > 0;
    below = below || s < 0;
  }
  return above && below;
}

}  // namespace lastresort::internal
