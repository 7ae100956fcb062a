// recover_delaunay: one call, the same result as delaunay() then
// recover_boundary(), whatever the surface (folded, nested, self-intersecting).
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "expect_error.h"
#include "lastresort/boundary_recovery.h"
#include "lastresort/delaunay.h"
#include "lastresort/errors.h"
#include "lastresort/validate.h"
#include "recovery_test_check.h"
#include "recovery_test_shapes.h"

namespace {

using namespace lastresort;
using recovery_shapes::Shape;
using lastresort::testing::expect_error;

void expect_same_as_two_calls(const Shape& s, const char* what) {
  SCOPED_TRACE(what);
  const std::vector<Tet> tets = delaunay(view(s.points)).tets;
  const RecoveryResult two = recover_boundary(view(s.points), tets, s.surface);
  const RecoveryResult one = recover_delaunay(view(s.points), s.surface);
  recovery_check::expect_same_recovery(one, two);
}

TEST(RecoverDelaunay, FoldedSphereAsTwoCalls) {
  const Shape s = recovery_shapes::bumpy_sphere(3, 1.0, 0.3);
  const RecoveryResult r = recover_delaunay(view(s.points), s.surface);
  EXPECT_GT(r.missing_faces_before, 0) << "the test needs missing faces";
  EXPECT_EQ(r.missing_faces_after, 0);
  EXPECT_TRUE(r.valid);
  EXPECT_TRUE(validate(view(r.points), r.tets, s.surface, r.materials).valid());
  expect_same_as_two_calls(s, "folded sphere");
}

TEST(RecoverDelaunay, NestedShellsAsTwoCalls) {
  Shape s = recovery_shapes::bumpy_sphere(3, 1.0, 0.3);
  recovery_shapes::append(s, recovery_shapes::bumpy_sphere(2, 0.5, 0.3));
  expect_same_as_two_calls(s, "nested shells");
}

// Crossing triangles are found though the pairs of faces already in the mesh
// are not tested: every crossing pair has a triangle missing from it.
TEST(RecoverDelaunay, SelfIntersectingSurfaceAsTwoCalls) {
  Shape s = recovery_shapes::bumpy_sphere(2, 1.0, 0.1);
  recovery_shapes::append(s, recovery_shapes::bumpy_sphere(2, 0.8, 0.1, {0.9, 0.1, 0.05}));
  const RecoveryResult r = recover_delaunay(view(s.points), s.surface);
  ASSERT_FALSE(r.unrecovered.empty());
  for (const auto& u : r.unrecovered) {
    EXPECT_EQ(u.reason, UnrecoveredReason::intersecting_input);
    EXPECT_FALSE(u.intersecting_faces.empty());
  }
  expect_same_as_two_calls(s, "two crossing spheres");
}

// The phases are laps of one clock: none negative, and they add up to no
// more than the whole call. Each call reports only the phases it ran.
void expect_consistent_timings(const RecoveryTimings& t, bool delaunay, bool improvement) {
  const double phases[] = {t.delaunay, t.input_check, t.setup, t.faces,
                           t.regions,  t.validation,  t.improvement};
  double sum = 0;
  for (double p : phases) {
    EXPECT_GE(p, 0);
    sum += p;
  }
  EXPECT_LE(sum, t.total * (1 + 1e-12));
  // The named list (what reports print) is the same fields, total last.
  double named_sum = 0;
  for (const auto& [phase, seconds] : t.named())
    if (std::string(phase) != "total") named_sum += seconds;
  EXPECT_EQ(named_sum, sum);
  EXPECT_EQ(std::string(t.named().back().first), "total");
  EXPECT_EQ(t.named().back().second, t.total);
  EXPECT_GT(t.faces, 0);
  EXPECT_GT(t.validation, 0);
  EXPECT_EQ(t.delaunay > 0, delaunay);
  EXPECT_EQ(t.improvement > 0, improvement);
}

TEST(RecoverDelaunay, TimingsCoverThePhasesRun) {
  const Shape s = recovery_shapes::bumpy_sphere(3, 1.0, 0.3);
  expect_consistent_timings(recover_delaunay(view(s.points), s.surface).timings, true, false);
  const std::vector<Tet> tets = delaunay(view(s.points)).tets;
  RecoveryOptions improving;
  improving.improve = true;
  expect_consistent_timings(recover_boundary(view(s.points), tets, s.surface, {}, improving).timings,
                            false, true);
}

TEST(RecoverDelaunay, SurfaceAndPointErrorsAreNamed) {
  Shape s = recovery_shapes::unit_icosphere(1);
  std::vector<Tri> open = s.surface;
  open.pop_back();
  expect_error([&] { recover_delaunay(view(s.points), open); }, ErrorCode::open_surface);
  s.points[3][1] = std::numeric_limits<double>::quiet_NaN();
  const Error e = expect_error([&] { recover_delaunay(view(s.points), s.surface); },
                               ErrorCode::non_finite);
  EXPECT_EQ(e.elements(), (std::vector<std::vector<Index>>{{3}}));
}

}  // namespace
