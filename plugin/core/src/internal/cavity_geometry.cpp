#include "internal/cavity_geometry.h"

#include <algorithm>
#include <utility>

#include "lastresort/intersections.h"
#include "lastresort/predicates.h"

namespace lastresort::internal {
namespace {

// Beyond this many remembered library answers, new ones are recomputed when
// needed again (bounded memory on long searches; the answers are the same).
constexpr std::size_t kMemoCapacity = std::size_t{1} << 22;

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
    : problem_(problem), measure_(measure), threshold_(threshold), orient_(problem.xyz.data()) {}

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

bool CavityGeometry::empty_of_other_points(const Tet& t) {
  const Box b = box_of(t.data(), 4);
  const double* q[4] = {point(t[0]), point(t[1]), point(t[2]), point(t[3])};
  for (Index i = 0; i < problem_.size(); ++i) {
    if (i == t[0] || i == t[1] || i == t[2] || i == t[3]) continue;
    const double* p = point(i);
    if (p[0] < b.lo[0] || p[0] > b.hi[0] || p[1] < b.lo[1] || p[1] > b.hi[1] || p[2] < b.lo[2] ||
        p[2] > b.hi[2])
      continue;
    // In the closed positive tet: on the inner closed side of every outward face.
    bool inside = true;
    for (int f = 0; f < 4 && inside; ++f) {
      const auto& lf = kTetFaces[f];
      inside = orient3d(q[lf[0]], q[lf[1]], q[lf[2]], p) <= 0;
    }
    if (inside) return false;
  }
  return true;
}

CavityGeometry::TetInfo CavityGeometry::compute(const Tet& s) {
  TetInfo info{0, kUnusable};
  info.sorted_sign = static_cast<std::int8_t>(orient_(s[0], s[1], s[2], s[3]));
  if (info.sorted_sign == 0) return info;
  const Tet c = info.sorted_sign > 0 ? s : Tet{s[1], s[0], s[2], s[3]};
  const double q = tet_quality(point(c[0]), point(c[1]), point(c[2]), point(c[3]), measure_);
  if (q > threshold_ && empty_of_other_points(c)) info.quality = q;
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

static std::uint64_t sorted_key(const Index* v, int count) {
  Index s[4];
  std::copy(v, v + count, s);
  std::sort(s, s + count);
  std::uint64_t key = 0;
  for (int i = 0; i < count; ++i) key = key << 16 | static_cast<std::uint64_t>(s[i]);
  return key;
}

bool CavityGeometry::library_meets(const Index* tri, const Index* tet) {
  const PairKey key{sorted_key(tri, 3), sorted_key(tet, 4)};
  const auto it = meets_memo_.find(key);
  if (it != meets_memo_.end()) return it->second;
  const bool meets = lastresort::triangle_meets_open_tet(point(tri[0]), point(tri[1]), point(tri[2]),
                                                         point(tet[0]), point(tet[1]),
                                                         point(tet[2]), point(tet[3]));
  if (meets_memo_.size() < kMemoCapacity) meets_memo_.emplace(key, meets);
  return meets;
}

bool CavityGeometry::library_overlap(const Index* t, const Index* u) {
  std::uint64_t kt = sorted_key(t, 3), ku = sorted_key(u, 3);
  if (kt > ku) std::swap(kt, ku);
  const PairKey key{kt, ku};
  const auto it = overlap_memo_.find(key);
  if (it != overlap_memo_.end()) return it->second;
  const bool overlap = lastresort::coplanar_triangles_overlap(
      point(t[0]), point(t[1]), point(t[2]), point(u[0]), point(u[1]), point(u[2]));
  if (overlap_memo_.size() < kMemoCapacity) overlap_memo_.emplace(key, overlap);
  return overlap;
}

const std::int8_t* CavityGeometry::sides(Index a, Index b, Index c) {
  // Rotations are the same oriented plane: key by the smallest-first rotation.
  while (a > b || a > c) {
    const Index t = a;
    a = b, b = c, c = t;
  }
  const std::uint64_t key = static_cast<std::uint64_t>(a) << 42 |
                            static_cast<std::uint64_t>(b) << 21 | static_cast<std::uint64_t>(c);
  auto it = sides_.find(key);
  if (it == sides_.end()) {
    // One filtered orient3d per point; the triangle's own vertices are 0
    // without arithmetic (an exact zero would cost the exact fallback).
    std::vector<std::int8_t> s(static_cast<std::size_t>(problem_.size()));
    const double *pa = point(a), *pb = point(b), *pc = point(c);
    for (Index p = 0; p < problem_.size(); ++p)
      s[p] = p == a || p == b || p == c
                 ? 0
                 : static_cast<std::int8_t>(orient3d(pa, pb, pc, point(p)));
    it = sides_.emplace(key, std::move(s)).first;
  }
  return it->second.data();
}

bool CavityGeometry::face_blocks_tet(const Index* tri, const std::int8_t* tri_sides,
                                     const Index* tet) {
  auto in_tet = [&](Index v) { return v == tet[0] || v == tet[1] || v == tet[2] || v == tet[3]; };
  if (in_tet(tri[0]) && in_tet(tri[1]) && in_tet(tri[2]))
    return false;  // a face of the tet; the caller decides about its sides
  int positive = 0, negative = 0, off_plane = -1;
  for (int i = 0; i < 4; ++i) {
    const int o = tri_sides[tet[i]];
    positive += o > 0, negative += o < 0;
    if (o != 0) off_plane = off_plane == -1 ? i : 4;
  }
  if (positive == 0 || negative == 0) {
    // The tet is on one closed side of the triangle's plane, so it cannot meet
    // the open tet; but a new face of the tet (not the base, opposite local
    // vertex 3) lying in that plane may overlap the triangle.
    if (off_plane < 0 || off_plane >= 3) return false;
    const auto& lf = kTetFaces[off_plane];
    const Index face[3] = {tet[lf[0]], tet[lf[1]], tet[lf[2]]};
    return !box_of(face, 3).disjoint(box_of(tri, 3)) && library_overlap(face, tri);
  }
  if (box_of(tri, 3).disjoint(box_of(tet, 4))) return false;
  // Separated by the plane of a tet face: the triangle on its closed outer side.
  for (const auto& lf : kTetFaces) {
    const Index a = tet[lf[0]], b = tet[lf[1]], c = tet[lf[2]];
    if (orient_(a, b, c, tri[0]) >= 0 && orient_(a, b, c, tri[1]) >= 0 &&
        orient_(a, b, c, tri[2]) >= 0)
      return false;
  }
  return library_meets(tri, tet);
}

}  // namespace lastresort::internal
