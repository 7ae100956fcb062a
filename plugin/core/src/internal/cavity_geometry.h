// Geometric facts about one cavity, decided exactly and memoized by vertex ids
// so that no predicate is evaluated twice for the same simplex.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include "internal/cavity_input.h"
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

inline constexpr double kUnusable = -std::numeric_limits<double>::infinity();

class CavityGeometry {
 public:
  CavityGeometry(const CavityProblem& problem, QualityMeasure measure, double threshold);

  const double* point(Index i) const { return problem_.point(i); }
  Box box_of(const Index* v, int count) const;

  // Quality of the tet (a,b,c,d) when it can be an element of a fill: exactly
  // positively oriented in this vertex order, no other cavity point in the
  // closed tet, quality above the threshold. kUnusable otherwise.
  double usable_quality(Index a, Index b, Index c, Index d);

  // The positively oriented vertex order the quality was computed in (sorted
  // ids, first two swapped when needed), so tet_quality of the output tet
  // reproduces the reported value bit for bit.
  Tet canonical_order(Index a, Index b, Index c, Index d) const;

  // The closed triangle meets the open interior of the tet.
  bool triangle_meets_open_tet(const Index* tri, const Index* tet) const;
  // Coplanar triangles share area, for triangles with different vertex sets.
  bool coplanar_overlap(const Index* t, const Index* u) const;

  std::int64_t cached_tets() const { return static_cast<std::int64_t>(tets_.size()); }

 private:
  struct TetInfo {
    std::int8_t sorted_sign;  // orient3d of the sorted vertex order
    double quality;           // kUnusable when flat, too poor or not empty
  };
  TetInfo compute(const Tet& sorted_ids);
  bool empty_of_other_points(const Tet& t) const;

  const CavityProblem& problem_;
  QualityMeasure measure_;
  double threshold_;
  std::unordered_map<std::uint64_t, TetInfo> tets_;
};

}  // namespace lastresort::internal
