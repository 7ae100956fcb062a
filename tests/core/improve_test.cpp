#include "lastresort/improve.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>

#include "lastresort/analysis.h"
#include "lastresort/boundary_recovery.h"
#include "lastresort/delaunay.h"
#include "lastresort/errors.h"
#include "lastresort/quality.h"
#include "lastresort/tet_mesh.h"
#include "lastresort/validate.h"
#include "recovery_test_shapes.h"

namespace {

using namespace lastresort;

// Deterministic pseudo-random points in the unit cube plus its 8 corners: a
// Delaunay mesh of these has slivers.
std::vector<Point> jittered_points(int n, unsigned seed) {
  std::vector<Point> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                          {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  unsigned s = seed;
  auto next = [&] {
    s = s * 1664525u + 1013904223u;
    return 0.05 + 0.9 * ((s >> 8) & 0xFFFFFF) / double(0x1000000);
  };
  for (int i = 0; i < n; ++i) p.push_back({next(), next(), next()});
  return p;
}

std::set<Tri> boundary_set(const std::vector<Tet>& tets) {
  std::set<Tri> out;
  for (const BoundaryFace& f : boundary_faces(tets)) out.insert(sorted_face(f.vertices));
  return out;
}

TEST(Improve, WorstQualityRisesAndBoundaryStays) {
  std::vector<Point> pts = jittered_points(80, 7);
  std::vector<Tet> tets = delaunay(view(pts)).tets;
  const std::vector<Tet> copy = tets;
  ImproveOptions o;
  o.threshold = 0.1;
  o.cavity_node_budget = 200;
  o.max_passes = 1;
  ImproveResult r = improve_quality(view(pts), tets, {}, {}, o);
  std::printf("improve: min %.4f -> %.4f, mean %.4f -> %.4f, %d improved, %d left, %d cavities\n",
              r.min_quality_before, r.min_quality_after, r.mean_quality_before,
              r.mean_quality_after, r.improved_elements, static_cast<int>(r.unimproved.size()),
              r.cavities);
  EXPECT_EQ(tets, copy);
  EXPECT_GT(r.improved_elements, 0);
  EXPECT_GT(r.min_quality_after, r.min_quality_before);
  EXPECT_TRUE(r.valid);
  EXPECT_TRUE(validate(view(pts), r.tets, {}).valid());
  EXPECT_EQ(boundary_set(r.tets), boundary_set(tets));
  // Every vertex is still used.
  std::set<Index> used;
  for (const Tet& t : r.tets) used.insert(t.begin(), t.end());
  EXPECT_EQ(used.size(), pts.size());
  for (const auto& u : r.unimproved) EXPECT_LE(u.quality, o.threshold);
}

// The report's statistics are quality_stats of the input and of the output,
// in the options' measure and threshold.
TEST(Improve, StatisticsAreThoseOfInputAndOutput) {
  const std::vector<Point> pts = jittered_points(60, 3);
  const std::vector<Tet> tets = delaunay(view(pts)).tets;
  ImproveOptions o;
  o.threshold = 0.2;
  o.measure = QualityMeasure::radius_ratio;
  const ImproveResult r = improve_quality(view(pts), tets, {}, {}, o);
  ASSERT_GT(r.improved_elements, 0);
  for (const auto& [got, of] : {std::pair{&r.quality_before, &tets}, std::pair{&r.quality_after, &r.tets}}) {
    const QualityStats want = quality_stats(view(pts), *of, o.measure, o.threshold);
    EXPECT_EQ(got->measure, QualityMeasure::radius_ratio);
    EXPECT_EQ(got->count, want.count);
    EXPECT_EQ(got->min, want.min);
    EXPECT_EQ(got->mean, want.mean);
    EXPECT_EQ(got->below_threshold, want.below_threshold);
    EXPECT_EQ(got->slivers, want.slivers);
    EXPECT_EQ(got->histogram, want.histogram);
  }
  EXPECT_EQ(r.quality_after.min, r.min_quality_after);
}

TEST(Improve, KeepsSurfaceAndMaterials) {
  recovery_shapes::Shape s = recovery_shapes::bumpy_sphere(2, 1.0, 0.2);
  recovery_shapes::append(s, recovery_shapes::bumpy_sphere(1, 0.5, 0.1));
  RecoveryResult rec = recover_boundary(view(s.points), delaunay(view(s.points)).tets, s.surface);
  ASSERT_TRUE(rec.valid);
  ImproveOptions o;
  o.threshold = 0.1;
  o.cavity_node_budget = 300;
  ImproveResult r = improve_quality(view(rec.points), rec.tets, s.surface, rec.materials, o);
  std::printf("improve nested: min %.4f -> %.4f, mean %.4f -> %.4f, %d improved, %d cavities\n",
              r.min_quality_before, r.min_quality_after, r.mean_quality_before,
              r.mean_quality_after, r.improved_elements, r.cavities);
  EXPECT_GE(r.min_quality_after, r.min_quality_before);
  EXPECT_TRUE(r.valid);
  ValidationReport v = validate(view(rec.points), r.tets, s.surface, r.materials);
  EXPECT_TRUE(v.valid()) << v.summary();
  EXPECT_TRUE(missing_faces(r.tets, s.surface).empty());
  ASSERT_EQ(r.materials.size(), r.tets.size());
  std::set<Index> before(rec.materials.begin(), rec.materials.end());
  std::set<Index> after(r.materials.begin(), r.materials.end());
  EXPECT_EQ(before, after);
  // The surface-only diagnosis of the elements left poor.
  std::set<Index> surface_vertices;
  for (const Tri& f : s.surface) surface_vertices.insert(f.begin(), f.end());
  for (const auto& u : r.unimproved)
    EXPECT_EQ(u.on_surface, std::all_of(u.vertices.begin(), u.vertices.end(), [&](Index v) {
                return surface_vertices.count(v) > 0;
              }));
}

TEST(Improve, Deterministic) {
  std::vector<Point> pts = jittered_points(40, 3);
  std::vector<Tet> tets = delaunay(view(pts)).tets;
  ImproveOptions o;
  o.threshold = 0.1;
  o.cavity_node_budget = 200;
  ImproveResult a = improve_quality(view(pts), tets, {}, {}, o);
  ImproveResult b = improve_quality(view(pts), tets, {}, {}, o);
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.nodes, b.nodes);
}

TEST(Improve, BudgetIsHonoured) {
  std::vector<Point> pts = jittered_points(80, 11);
  std::vector<Tet> tets = delaunay(view(pts)).tets;
  ImproveOptions o;
  o.total_node_budget = 50;
  o.cavity_node_budget = 100;
  ImproveResult r = improve_quality(view(pts), tets, {}, {}, o);
  EXPECT_LE(r.nodes, 50 + o.cavity_node_budget);
  EXPECT_TRUE(r.valid);
}

// recover_boundary with options.improve: the same mesh as recover_boundary
// then improve_quality, with the improvement's report, in one call.
TEST(Improve, InRecoveryEqualsRecoveryThenImprovement) {
  recovery_shapes::Shape s = recovery_shapes::bumpy_sphere(2, 1.0, 0.2);
  recovery_shapes::append(s, recovery_shapes::bumpy_sphere(1, 0.5, 0.1));
  const std::vector<Tet> tets = delaunay(view(s.points)).tets;
  ImproveOptions io;
  io.threshold = 0.2;
  io.cavity_node_budget = 300;
  const RecoveryResult rec = recover_boundary(view(s.points), tets, s.surface);
  ASSERT_TRUE(rec.valid);
  const ImproveResult two_calls =
      improve_quality(view(rec.points), rec.tets, s.surface, rec.materials, io);
  RecoveryOptions ro;
  ro.improve = true;
  ro.improvement = io;
  const RecoveryResult one_call = recover_boundary(view(s.points), tets, s.surface, {}, ro);
  ASSERT_TRUE(one_call.improved);
  EXPECT_GT(two_calls.improved_elements, 0);
  EXPECT_EQ(one_call.tets, two_calls.tets);
  EXPECT_EQ(one_call.materials, two_calls.materials);
  EXPECT_EQ(one_call.improvement.improved_elements, two_calls.improved_elements);
  EXPECT_EQ(one_call.improvement.nodes, two_calls.nodes);
  EXPECT_TRUE(one_call.improvement.tets.empty());
  EXPECT_TRUE(one_call.valid);
  EXPECT_EQ(one_call.missing_faces_after, 0);
  // Statistics: the recovered mesh's before the improvement, the output's after.
  EXPECT_EQ(one_call.improvement.quality_before.min, rec.quality_after.min);
  EXPECT_EQ(one_call.improvement.quality_before.mean, rec.quality_after.mean);
  EXPECT_EQ(one_call.quality_after.min, two_calls.quality_after.min);
  EXPECT_EQ(one_call.quality_before.min, rec.quality_before.min);
  EXPECT_GT(one_call.quality_after.min, rec.quality_after.min);
  const ValidationReport v = validate(view(s.points), one_call.tets, s.surface, one_call.materials);
  EXPECT_TRUE(v.valid()) << v.summary();
  // Without the option nothing changes.
  const RecoveryResult plain = recover_boundary(view(s.points), tets, s.surface, {}, {});
  EXPECT_FALSE(plain.improved);
  EXPECT_EQ(plain.tets, rec.tets);
}

// A node budget that ends the run early: the worst elements come first (the
// small cavities' sweeps, and a refill's own poor tets in its pass), so a
// small fraction of the full run's nodes already gives most of its rise of
// the worst element.
TEST(Improve, BudgetedRunRaisesTheWorstElementFirst) {
  std::vector<Point> pts = jittered_points(150, 5);
  const std::vector<Tet> tets = delaunay(view(pts)).tets;
  ImproveOptions o;
  o.threshold = 0.3;
  const ImproveResult full = improve_quality(view(pts), tets, {}, {}, o);
  ImproveOptions budgeted = o;
  budgeted.total_node_budget = full.nodes / 10;
  const ImproveResult quick = improve_quality(view(pts), tets, {}, {}, budgeted);
  std::printf("worst element: %.4f, after a tenth of the nodes %.4f, after all %.4f\n",
              full.min_quality_before, quick.min_quality_after, full.min_quality_after);
  EXPECT_TRUE(quick.valid);
  EXPECT_LT(quick.nodes, full.nodes);
  EXPECT_GT(quick.min_quality_after - full.min_quality_before,
            0.5 * (full.min_quality_after - full.min_quality_before));
}

// A vertex-star cavity is refilled only when every new tet clears
// star_cavity_floor: a floor above every possible quality leaves exactly what
// the two small cavities give, while a floor of 0 lets star refills change the
// result (so the comparison is not vacuous).
TEST(Improve, StarCavityFloorGatesTheStarRefills) {
  const std::vector<Point> pts = jittered_points(40, 7);
  const std::vector<Tet> tets = delaunay(view(pts)).tets;
  ImproveOptions o;
  o.threshold = 0.3;
  o.star_cavity_threshold = 0.3;  // every target also gets the paper's cavity
  auto run = [&](double star_threshold, double floor) {
    ImproveOptions with = o;
    with.star_cavity_threshold = star_threshold;
    with.star_cavity_floor = floor;
    ImproveResult r = improve_quality(view(pts), tets, {}, {}, with);
    EXPECT_TRUE(r.valid);
    EXPECT_TRUE(validate(view(pts), r.tets, {}).valid());
    return r;
  };
  const ImproveResult no_star = run(-1.0, 0.05);
  EXPECT_EQ(run(0.3, 2.0).tets, no_star.tets);  // the volume ratio is at most 1
  EXPECT_NE(run(0.3, 0.0).tets, no_star.tets);
}

TEST(Improve, BadInputThrows) {
  std::vector<Point> pts = jittered_points(10, 1);
  std::vector<Tet> tets = delaunay(view(pts)).tets;
  EXPECT_THROW(improve_quality(view(pts), tets, {}, {1, 2}), Error);
  std::vector<Tet> bad = tets;
  bad[0][0] = 99;
  EXPECT_THROW(improve_quality(view(pts), bad), Error);
  EXPECT_STREQ(to_string(UnimprovedReason::budget), "budget");
}

}  // namespace
