#include "internal/cavity_geometry.h"

#include <algorithm>
#include <utility>

#include "lastresort/intersections.h"
#include "lastresort/predicates.h"

namespace lastresort::internal {
namespace {

// Sorts four distinct ids and returns the parity of the permutation (+1 even).
int sort_with_parity(Tet& t) {
  int parity = 1;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j + 1 < 4 - i; ++j)
      if (t[j] > t[j + 1]) {
        std::swap(t[j], t[j + 1]);
        parity = -parity;
      }
  return parity;
}

std::uint64_t tet_key(const Tet& sorted_ids) {
  return static_cast<std::uint64_t>(sorted_ids[0]) << 48 |
         static_cast<std::uint64_t>(sorted_ids[1]) << 32 |
         static_cast<std::uint64_t>(sorted_ids[2]) << 16 | static_cast<std::uint64_t>(sorted_ids[3]);
}

}  // namespace

CavityGeometry::CavityGeometry(const CavityProblem& problem, QualityMeasure measure,
                               double threshold)
    : problem_(problem), measure_(measure), threshold_(threshold) {}

Box CavityGeometry::box_of(const Index* v, int count) const {
  Box b;
  const double* p = point(v[0]);
  for (int k = 0; k < 3; ++k) b.lo[k] = b.hi[k] = p[k];
  for (int i = 1; i < count; ++i) {
    p = point(v[i]);
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = std::min(b.lo[k], p[k]);
      b.hi[k] = std::max(b.hi[k], p[k]);
    }
  }
  return b;
}

bool CavityGeometry::empty_of_other_points(const Tet& t) const {
  const Box b = box_of(t.data(), 4);
  const double *pa = point(t[0]), *pb = point(t[1]), *pc = point(t[2]), *pd = point(t[3]);
  for (Index i = 0; i < problem_.size(); ++i) {
    if (i == t[0] || i == t[1] || i == t[2] || i == t[3]) continue;
    const double* p = point(i);
    if (p[0] < b.lo[0] || p[0] > b.hi[0] || p[1] < b.lo[1] || p[1] > b.hi[1] || p[2] < b.lo[2] ||
        p[2] > b.hi[2])
      continue;
    if (point_in_tet(p, pa, pb, pc, pd) != Containment::outside) return false;
  }
  return true;
}

CavityGeometry::TetInfo CavityGeometry::compute(const Tet& s) {
  TetInfo info{0, kUnusable};
  info.sorted_sign =
      static_cast<std::int8_t>(orient3d(point(s[0]), point(s[1]), point(s[2]), point(s[3])));
  if (info.sorted_sign == 0) return info;
  const Tet c = info.sorted_sign > 0 ? s : Tet{s[1], s[0], s[2], s[3]};
  const double q = tet_quality(point(c[0]), point(c[1]), point(c[2]), point(c[3]), measure_);
  if (q > threshold_ && empty_of_other_points(s)) info.quality = q;
  return info;
}

double CavityGeometry::usable_quality(Index a, Index b, Index c, Index d) {
  Tet s{a, b, c, d};
  const int parity = sort_with_parity(s);
  const std::uint64_t key = tet_key(s);
  auto it = tets_.find(key);
  if (it == tets_.end()) it = tets_.emplace(key, compute(s)).first;
  return it->second.sorted_sign * parity > 0 ? it->second.quality : kUnusable;
}

Tet CavityGeometry::canonical_order(Index a, Index b, Index c, Index d) const {
  Tet s{a, b, c, d};
  sort_with_parity(s);
  const auto it = tets_.find(tet_key(s));
  if (it != tets_.end() && it->second.sorted_sign < 0) std::swap(s[0], s[1]);
  return s;
}

bool CavityGeometry::triangle_meets_open_tet(const Index* tri, const Index* tet) const {
  if (box_of(tri, 3).disjoint(box_of(tet, 4))) return false;
  return lastresort::triangle_meets_open_tet(point(tri[0]), point(tri[1]), point(tri[2]),
                                             point(tet[0]), point(tet[1]), point(tet[2]),
                                             point(tet[3]));
}

bool CavityGeometry::coplanar_overlap(const Index* t, const Index* u) const {
  if (box_of(t, 3).disjoint(box_of(u, 3))) return false;
  return lastresort::coplanar_triangles_overlap(point(t[0]), point(t[1]), point(t[2]),
                                                point(u[0]), point(u[1]), point(u[2]));
}

}  // namespace lastresort::internal
