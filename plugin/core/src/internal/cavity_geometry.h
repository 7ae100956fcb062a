// Geometric facts about one cavity, decided exactly and memoized by vertex ids
// so that no predicate is evaluated twice for the same simplex.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "internal/cavity_input.h"
#include "internal/cavity_orient_cache.h"
#include "lastresort/quality.h"

namespace lastresort::internal {

// Axis-aligned box; comparisons of input coordinates are exact, so a box test
// only ever skips pairs that provably do not meet.
struct Box {
  double lo[3], hi[3];
  // Closed boxes share no point.
  bool disjoint(const Box& o) const {
    return o.lo[0] > hi[0] || o.hi[0] < lo[0] || o.lo[1] > hi[1] || o.hi[1] < lo[1] ||
           o.lo[2] > hi[2] || o.hi[2] < lo[2];
  }
};

// A positively oriented tet being tested against many faces: its box, and the
// planes of its outward faces, fetched from the orientation memo on first use.
struct TetProbe {
  TetProbe(const Tet& t, const Box& b, const std::int8_t* base) : tet(t), box(b), base_side(base) {}
  Tet tet;  // base face first, apex last
  Box box;
  const std::int8_t* base_side;  // orient3d(tet[0], tet[1], tet[2], p) for every point p
  bool planes_ready = false;
  OrientCache::Plane planes[3] = {};  // of kTetFaces[0..2], outward (the base is base_side)
};

inline constexpr double kUnusable = -std::numeric_limits<double>::infinity();

// The quality a fill's tet counts with, given an exactly positive tet's
// computed quality: one that rounded to 0 or below (a near-flat tet) counts as
// the smallest positive double, so it is usable at threshold 0 and ranked last.
inline double fill_quality(double computed) {
  return computed > 0 ? computed : std::numeric_limits<double>::denorm_min();
}

class CavityGeometry {
 public:
  CavityGeometry(const CavityProblem& problem, QualityMeasure measure, double threshold);
  // Forgets everything memoized, for the problem's new contents (the same
  // CavityProblem object, refilled): a search reuses the memory of the last.
  void reset(QualityMeasure measure, double threshold);

  const double* point(Index i) const { return problem_.point(i); }
  Box box_of(const Index* v, int count) const;

  // Whether the tet (a,b,c,d) can be an element of a fill, in two halves so that
  // a caller can try a cheap rejection in between: its quality when exactly
  // positively oriented in this vertex order and above the threshold
  // (kUnusable otherwise; a positive tet whose computed quality rounds to 0 or
  // below counts as the smallest positive double), and whether no other cavity
  // point is in the closed tet (call only when shape_quality is usable).
  double shape_quality(Index a, Index b, Index c, Index d);
  bool empty(Index a, Index b, Index c, Index d);
  // Records that the tet can be in no fill whatever the front (it meets a
  // shell or constraint triangle the wrong way): shape_quality is kUnusable
  // from now on, so the search never tests it again.
  void mark_unfillable(Index a, Index b, Index c, Index d);

  // The positively oriented vertex order the quality was computed in (sorted
  // ids, first two swapped when needed), so tet_quality of the output tet
  // reproduces the reported value bit for bit (but for the near-flat tets
  // counted as the smallest positive double).
  Tet canonical_order(Index a, Index b, Index c, Index d) const;

  // Whether a front face forbids the positively oriented tet (base face
  // first, apex last): the closed triangle meets the open tet, or one of the
  // tet's three other faces overlaps the coplanar triangle without having the
  // same vertices. Exact; memoized where the library is called.
  // `tri_sides` is sides(tri): the test starts with the plane of the triangle.
  // Inline: most calls end in the first sign test.
  bool face_blocks_tet(const Index* tri, const std::int8_t* tri_sides, const Box& tri_box,
                       TetProbe& probe) {
    const Index* tet = probe.tet.data();
    int h[4];
    int positive = 0, negative = 0, off_plane = -1;
    for (int i = 0; i < 4; ++i) {
      const int o = h[i] = tri_sides[tet[i]];
      positive += o > 0, negative += o < 0;
      if (o != 0) off_plane = off_plane == -1 ? i : 4;
    }
    if (positive == 0 || negative == 0) {
      // The tet is on one closed side of the triangle's plane, so it cannot
      // meet the open tet; but a new face of the tet (not the base, opposite
      // local vertex 3) lying in that plane may overlap the triangle.
      if (off_plane < 0 || off_plane >= 3) return false;
      return coplanar_face_overlaps(tri, tri_box, probe, off_plane);
    }
    if (tri_box.disjoint(probe.box)) return false;
    return meets_open_tet(tri, h, probe);
  }

  // orient3d(a, b, c, p) for every cavity point p, computed once per oriented
  // triangle; the pointer stays valid for the lifetime of this object.
  const std::int8_t* sides(Index a, Index b, Index c);
  // Whether the triangle of a sides() row has no cavity point strictly on its
  // negative side and none but its own vertices in its plane: then it can
  // block no tet on cavity points (a blocked tet has a vertex strictly below
  // the triangle's plane, or a face in that plane other than the triangle).
  bool inert(const std::int8_t* sides_row) const { return sides_row[problem_.size()] != 0; }
  int orient(Index a, Index b, Index c, Index d) { return orient_(a, b, c, d); }


 private:
  struct TetInfo {
    std::int8_t sorted_sign;  // orient3d of the sorted vertex order
    std::int8_t empty;        // no other cavity point in the closed tet: 1, 0, or -1 unknown
    bool unfillable;          // see mark_unfillable
    std::uint32_t stamp;      // in dense_tets_: the cavity it was computed for
    double quality;           // kUnusable when flat or too poor
  };
  void sort_by_x();
  TetInfo compute(const Tet& sorted_ids);
  TetInfo* info(Index a, Index b, Index c, Index d, int* parity);
  bool empty_of_other_points(const Tet& positive);

  const CavityProblem& problem_;
  QualityMeasure measure_;
  double threshold_;
  FlatKeyMap<TetInfo> tets_{8};  // by sorted ids; grows (small cavities stay cheap)
  // Cavities of up to kDenseTetPoints points index their tets directly by the
  // combinatorial number of the sorted ids, with no hashing (a tenth of an
  // improvement's search time went to the hash table); an entry is valid when
  // its stamp is this cavity's, so a new cavity clears nothing.
  static constexpr Index kDenseTetPoints = 32;  // C(32, 4) = 35,960 entries
  std::vector<TetInfo> dense_tets_;
  std::uint32_t dense_stamp_ = 0;
  bool dense_ = false;
  TetInfo* find_info(const Tet& sorted_ids);
  const TetInfo* find_info(const Tet& sorted_ids) const;
  void start_tets();
  OrientCache orient_;
  struct PairKey {
    std::uint64_t a, b;
    bool operator==(const PairKey& o) const { return a == o.a && b == o.b; }
  };
  struct PairHash {
    std::size_t operator()(const PairKey& k) const { return k.a * 0x9e3779b97f4a7c15ULL ^ k.b; }
  };
  // Library answers by (triangle, triangle) ids.
  std::unordered_map<PairKey, bool, PairHash> overlap_memo_;
  std::vector<std::pair<double, Index>> by_x_;  // (x, id) of every point, ascending
  FlatKeyMap<std::int8_t*> sides_{8};  // by oriented key, rows in side_rows_
  RowPool<std::int8_t> side_rows_;
  bool meets_open_tet(const Index* tri, const int* h, TetProbe& probe);
  void fetch_planes(TetProbe& probe);
  // The tet face opposite local vertex off_plane (< 3) lies in tri's plane:
  // whether it overlaps tri without being tri.
  bool coplanar_face_overlaps(const Index* tri, const Box& tri_box, const TetProbe& probe,
                              int off_plane);
  bool library_overlap(const Index* t, const Index* u);
};

}  // namespace lastresort::internal
