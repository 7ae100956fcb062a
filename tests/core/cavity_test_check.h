// The postcondition of fill_cavity, checked exactly for the tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <set>

#include "cavity_test_shapes.h"
#include "lastresort/cavity_search.h"
#include "lastresort/predicates.h"
#include "lastresort/quality.h"
#include "lastresort/validate.h"

namespace lastresort::cavity_test {

// Rotation of an oriented triangle with its smallest vertex first.
inline Tri rotated(Tri t) {
  while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
  return t;
}

// Positive tets; each oriented face at most once; a face without its reverse
// is a shell triangle in the shell's orientation; every shell triangle and both
// sides of every constraint present; only cavity vertices, all free points
// used; reported qualities match tet_quality. By the winding-number argument
// these imply that the tets tile the cavity exactly once.
inline void expect_valid_fill(const Cavity& c, const CavityResult& r,
                              QualityMeasure m = QualityMeasure::volume_ratio) {
  ASSERT_TRUE(r.status == CavityStatus::optimal || r.status == CavityStatus::feasible)
      << to_string(r.status);
  ASSERT_FALSE(r.tets.empty());
  std::set<Index> cavity_vertices(c.free_points.begin(), c.free_points.end());
  for (const auto* list : {&c.shell, &c.constraints})
    for (const Tri& t : *list) cavity_vertices.insert(t.begin(), t.end());
  std::map<Tri, int> faces;
  std::set<Index> used;
  double worst = std::numeric_limits<double>::infinity(), sum = 0;
  for (const Tet& t : r.tets) {
    for (Index v : t) {
      ASSERT_TRUE(cavity_vertices.count(v)) << "vertex " << v << " is not a cavity vertex";
      used.insert(v);
    }
    const auto& P = c.points;
    ASSERT_GT(orient3d(P[t[0]].data(), P[t[1]].data(), P[t[2]].data(), P[t[3]].data()), 0);
    const double q = tet_quality(P[t[0]].data(), P[t[1]].data(), P[t[2]].data(), P[t[3]].data(), m);
    worst = std::min(worst, q);
    sum += q;
    for (const auto& lf : kTetFaces) ++faces[rotated({t[lf[0]], t[lf[1]], t[lf[2]]})];
  }
  std::set<Tri> shell;
  for (const Tri& t : c.shell) shell.insert(rotated(t));
  for (const auto& [f, count] : faces) {
    EXPECT_EQ(count, 1) << "face (" << f[0] << "," << f[1] << "," << f[2] << ") used twice";
    const Tri rev = rotated({f[0], f[2], f[1]});
    if (!faces.count(rev))
      EXPECT_TRUE(shell.count(f)) << "boundary face (" << f[0] << "," << f[1] << "," << f[2]
                                  << ") is not a shell triangle";
  }
  for (const Tri& t : c.shell) EXPECT_TRUE(faces.count(rotated(t))) << "shell triangle missing";
  for (const Tri& t : c.constraints) {
    EXPECT_TRUE(faces.count(rotated(t))) << "constraint side missing";
    EXPECT_TRUE(faces.count(rotated({t[0], t[2], t[1]}))) << "constraint side missing";
  }
  for (Index v : cavity_vertices) EXPECT_TRUE(used.count(v)) << "cavity vertex " << v << " unused";
  // A near-flat positive tet whose quality rounds to 0 or below counts as the
  // smallest positive double (cavity_search.h).
  EXPECT_EQ(r.min_quality, worst > 0 ? worst : std::numeric_limits<double>::denorm_min());
  // The library's exact validator agrees: the shell is the boundary, constraints are faces.
  std::vector<Tri> surface = c.shell;
  surface.insert(surface.end(), c.constraints.begin(), c.constraints.end());
  const ValidationReport report = validate(view(c.points), r.tets, surface);
  EXPECT_TRUE(report.valid()) << report.summary();
  EXPECT_NEAR(r.mean_quality, sum / r.tets.size(), 1e-12);
}

}  // namespace lastresort::cavity_test
