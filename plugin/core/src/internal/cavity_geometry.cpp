#include "internal/cavity_geometry.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "internal/predicates_inline.h"
#include "internal/quality_stats.h"
#include "lastresort/intersections.h"
#include "lastresort/predicates.h"

namespace lastresort::internal {
namespace {

// Beyond this many remembered library answers, new ones are recomputed when
// needed again (bounded memory on long searches; the answers are the same).
constexpr std::size_t kMemoCapacity = std::size_t{1} << 22;

// Above this many points the sign rows are packed and, above 117, the planes
// hashed (cavity_orient_cache.h): looking up the three planes of a tet's faces
// through its apex then misses the cache more often than evaluating them costs.
// On the 320k-triangle surface's cavities of 288 and 302 faces, searches were
// 10-25% faster evaluating them; up to 138 faces, and in bench/cavity.py's
// cavities, no different.
constexpr Index kDirectApexPlanesFrom = 96;

// Sorts four distinct ids and returns the parity of the permutation (+1 even):
// the five compare-exchanges of a sorting network, without branches (the
// order of a tet's ids is as good as random, so branches mispredict).
int sort_with_parity(Tet& t) {
  int swaps = 0;
  auto exchange = [&](int i, int j) {
    const Index a = t[i], b = t[j];
    const bool swap = a > b;
    t[i] = swap ? b : a;
    t[j] = swap ? a : b;
    swaps += swap;
  };
  exchange(0, 1);
  exchange(2, 3);
  exchange(0, 2);
  exchange(1, 3);
  exchange(1, 2);
  return swaps % 2 == 0 ? 1 : -1;
}

// The rank of a sorted 4-subset among all 4-subsets (combinatorial number system).
std::size_t tet_rank(const Tet& s) {
  const std::size_t a = s[0], b = s[1], c = s[2], d = s[3];
  return d * (d - 1) * (d - 2) * (d - 3) / 24 + c * (c - 1) * (c - 2) / 6 + b * (b - 1) / 2 + a;
}

std::uint64_t tet_key(const Tet& sorted_ids) {
  return static_cast<std::uint64_t>(sorted_ids[0]) << 48 |
         static_cast<std::uint64_t>(sorted_ids[1]) << 32 |
         static_cast<std::uint64_t>(sorted_ids[2]) << 16 | static_cast<std::uint64_t>(sorted_ids[3]);
}

}  // namespace

CavityGeometry::CavityGeometry(const CavityProblem& problem, QualityMeasure measure,
                               double threshold)
    : problem_(problem),
      measure_(measure),
      threshold_(threshold),
      orient_(problem.xyz.data(), problem.size()),
      side_rows_(problem.size() + 1) {  // the signs, then the inert flag
  sort_by_x();
  start_tets();
}

void CavityGeometry::start_tets() {
  dense_ = problem_.size() <= kDenseTetPoints;
  if (!dense_) return;
  const std::size_t n = static_cast<std::size_t>(problem_.size());
  const std::size_t entries = n >= 4 ? n * (n - 1) * (n - 2) * (n - 3) / 24 : 0;
  if (dense_tets_.size() < entries)
    dense_tets_.resize(entries, TetInfo{0, -1, false, 0, kUnusable});
  if (++dense_stamp_ == 0) {  // wrapped: forget every stamp
    for (TetInfo& t : dense_tets_) t.stamp = 0;
    dense_stamp_ = 1;
  }
}

CavityGeometry::TetInfo* CavityGeometry::find_info(const Tet& s) {
  return const_cast<TetInfo*>(static_cast<const CavityGeometry&>(*this).find_info(s));
}

const CavityGeometry::TetInfo* CavityGeometry::find_info(const Tet& s) const {
  if (dense_) {
    const TetInfo& t = dense_tets_[tet_rank(s)];
    return t.stamp == dense_stamp_ ? &t : nullptr;
  }
  return tets_.find(tet_key(s));
}

void CavityGeometry::reset(QualityMeasure measure, double threshold) {
  measure_ = measure;
  threshold_ = threshold;
  tets_.clear();
  start_tets();
  orient_.reset(problem_.xyz.data(), problem_.size());
  overlap_memo_.clear();
  sides_.clear();
  side_rows_.reset(problem_.size() + 1);
  sort_by_x();
}

void CavityGeometry::sort_by_x() {
  by_x_.clear();
  for (Index i = 0; i < problem_.size(); ++i) by_x_.push_back({point(i)[0], i});
  std::sort(by_x_.begin(), by_x_.end());
}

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
  OrientCache::Plane planes[4];
  bool planes_ready = false;
  // Only the points whose x lies in the box's x range.
  const auto first = std::lower_bound(by_x_.begin(), by_x_.end(),
                                      std::pair<double, Index>{b.lo[0], Index{-1}});
  for (auto it = first; it != by_x_.end() && it->first <= b.hi[0]; ++it) {
    const Index i = it->second;
    if (i == t[0] || i == t[1] || i == t[2] || i == t[3]) continue;
    const double* p = point(i);
    if (p[1] < b.lo[1] || p[1] > b.hi[1] || p[2] < b.lo[2] || p[2] > b.hi[2]) continue;
    if (!planes_ready) {
      for (int f = 0; f < 4; ++f) {
        const auto& lf = kTetFaces[f];
        planes[f] = orient_.plane(t[lf[0]], t[lf[1]], t[lf[2]]);
      }
      planes_ready = true;
    }
    // In the closed positive tet: on the inner closed side of every outward face.
    bool inside = true;
    for (int f = 0; f < 4 && inside; ++f) inside = orient_.side(planes[f], i) <= 0;
    if (inside) return false;
  }
  return true;
}

CavityGeometry::TetInfo CavityGeometry::compute(const Tet& s) {
  TetInfo info{0, -1, false, dense_stamp_, kUnusable};
  info.sorted_sign = static_cast<std::int8_t>(orient_(s[0], s[1], s[2], s[3]));
  if (info.sorted_sign == 0) return info;
  const Tet c = info.sorted_sign > 0 ? s : Tet{s[1], s[0], s[2], s[3]};
  // Near-flat tets stay usable, so that any valid mesh of the cavity (e.g. the
  // tets it was cut from) is a fill the search finds.
  const double q =
      fill_quality(positive_tet_quality(point(c[0]), point(c[1]), point(c[2]), point(c[3]),
                                        measure_));
  if (q > threshold_) info.quality = q;
  return info;
}

CavityGeometry::TetInfo* CavityGeometry::info(Index a, Index b, Index c, Index d, int* parity) {
  Tet s{a, b, c, d};
  *parity = sort_with_parity(s);
  if (TetInfo* found = find_info(s)) return found;
  if (dense_) {
    TetInfo& slot = dense_tets_[tet_rank(s)];
    slot = compute(s);
    return &slot;
  }
  const std::uint64_t key = tet_key(s);
  // Sorted distinct ids: the key is never 0 (the empty-slot marker).
  tets_.insert(key, compute(s));
  return tets_.find(key);
}

double CavityGeometry::shape_quality(Index a, Index b, Index c, Index d) {
  int parity = 0;
  const TetInfo* t = info(a, b, c, d, &parity);
  return t->sorted_sign * parity > 0 && !t->unfillable ? t->quality : kUnusable;
}

void CavityGeometry::mark_unfillable(Index a, Index b, Index c, Index d) {
  int parity = 0;
  info(a, b, c, d, &parity)->unfillable = true;
}

bool CavityGeometry::empty(Index a, Index b, Index c, Index d) {
  int parity = 0;
  TetInfo* t = info(a, b, c, d, &parity);
  // The emptiness scan uses the orientation memo only: `t` stays valid.
  if (t->empty < 0) t->empty = empty_of_other_points(canonical_order(a, b, c, d)) ? 1 : 0;
  return t->empty == 1;
}

Tet CavityGeometry::canonical_order(Index a, Index b, Index c, Index d) const {
  Tet s{a, b, c, d};
  sort_with_parity(s);
  const TetInfo* info = find_info(s);
  if (info != nullptr && info->sorted_sign < 0) std::swap(s[0], s[1]);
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

// meets_open_tet: triangle_meets_open_tet (intersections.h) decided on vertex
// ids, so a shared vertex gives its exact 0 without arithmetic, with the signs
// of the tet's planes from the memo in small cavities. Preconditions (checked
// by face_blocks_tet): the tet is positively oriented and has vertices
// strictly on both sides of the triangle's plane, so the triangle is not
// degenerate. `h[i]` is orient3d(tri, tet[i]).
void CavityGeometry::fetch_planes(TetProbe& probe) {
  if (probe.planes_ready) return;
  for (int f = 0; f < 3; ++f) {
    const auto& lf = kTetFaces[f];
    probe.planes[f] = orient_.plane(probe.tet[lf[0]], probe.tet[lf[1]], probe.tet[lf[2]]);
  }
  probe.planes_ready = true;
}

bool CavityGeometry::meets_open_tet(const Index* tri, const int* h, TetProbe& probe) {
  // Separated by the plane of a tet face: the triangle on its closed outer
  // side. The base first: its signs are at hand (the tet is on its positive side).
  const std::int8_t* base = probe.base_side;
  if (base[tri[0]] <= 0 && base[tri[1]] <= 0 && base[tri[2]] <= 0) return false;
  const Index* tet = probe.tet.data();
  // Orientations evaluated directly, not through the memo: the planes through
  // a triangle edge and a tet vertex (below) are too many to memoize usefully
  // (in a 288-face cavity, looking up their sign rows cost more than the
  // inline filter), and so are, in large cavities, the tet's faces through
  // its apex (kDirectApexPlanesFrom). Exact either way: the same decisions.
  auto orient = [&](Index a, Index b, Index c, Index d) {
    if (a == b || a == c || a == d || b == c || b == d || c == d) return 0;
    return orient3d_inline(point(a), point(b), point(c), point(d));
  };
  // The other three faces' planes.
  if (problem_.size() > kDirectApexPlanesFrom) {
    for (int f = 0; f < 3; ++f) {
      const auto& lf = kTetFaces[f];
      const Index a = tet[lf[0]], b = tet[lf[1]], c = tet[lf[2]];
      if (orient(a, b, c, tri[0]) >= 0 && orient(a, b, c, tri[1]) >= 0 &&
          orient(a, b, c, tri[2]) >= 0)
        return false;
    }
  } else {
    fetch_planes(probe);
    for (const OrientCache::Plane& pl : probe.planes)
      if (orient_.side(pl, tri[0]) >= 0 && orient_.side(pl, tri[1]) >= 0 &&
          orient_.side(pl, tri[2]) >= 0)
        return false;
  }
  // The plane cuts the open tet in a convex cross-section; it meets the open
  // triangle unless some edge line u→w of the triangle has the whole section
  // on the side away from the opposite vertex x.
  int off = 0;  // a tet vertex off the plane: orient(u, w, ·, off) sides within the plane
  while (h[off] == 0) ++off;
  for (int e = 0; e < 3; ++e) {
    const Index u = tri[e], w = tri[(e + 1) % 3];
    // (u, w, x) is a rotation of tri: orient(u, w, x, off) has the sign h[off],
    // so a point y of the plane is on x's side of uw iff orient(u, w, y, off) * h[off] > 0.
    bool inner = false;
    for (int i = 0; i < 4 && !inner; ++i)
      if (h[i] == 0) inner = orient(u, w, tet[i], tet[off]) * h[off] > 0;
    for (int i = 0; i < 4 && !inner; ++i)
      for (int j = i + 1; j < 4 && !inner; ++j) {
        if (h[i] * h[j] >= 0) continue;  // edge does not cross the plane strictly
        // Where edge ij crosses the plane, relative to uw: h[j] is the crossing direction.
        inner = orient(u, w, tet[i], tet[j]) * h[j] > 0;
      }
    if (!inner) return false;
  }
  return true;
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
  if (std::int8_t* const* row = sides_.find(key)) return *row;
  // Through the orientation memo: these signs serve the meet tests too, and
  // the triangle's own vertices are 0 without arithmetic.
  std::int8_t* row = side_rows_.allocate();
  const OrientCache::Plane plane = orient_.plane(a, b, c);
  int below = 0, in_plane = 0;
  for (Index p = 0; p < problem_.size(); ++p) {
    const int s = orient_.side(plane, p);
    row[p] = static_cast<std::int8_t>(s);
    below += s < 0, in_plane += s == 0;
  }
  row[problem_.size()] = below == 0 && in_plane == 3;
  sides_.insert(key, row);
  return row;
}

bool CavityGeometry::coplanar_face_overlaps(const Index* tri, const Box& tri_box,
                                            const TetProbe& probe, int off_plane) {
  const Index* tet = probe.tet.data();
  auto in_tet = [&](Index v) { return v == tet[0] || v == tet[1] || v == tet[2] || v == tet[3]; };
  if (in_tet(tri[0]) && in_tet(tri[1]) && in_tet(tri[2]))
    return false;  // a face of the tet; the caller decides about its sides
  const auto& lf = kTetFaces[off_plane];
  const Index face[3] = {tet[lf[0]], tet[lf[1]], tet[lf[2]]};
  return !box_of(face, 3).disjoint(tri_box) && library_overlap(face, tri);
}

}  // namespace lastresort::internal
