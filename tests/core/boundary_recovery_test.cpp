#include "lastresort/boundary_recovery.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

#include "lastresort/analysis.h"
#include "lastresort/delaunay.h"
#include "lastresort/errors.h"
#include "lastresort/quality.h"
#include "lastresort/tet_mesh.h"
#include "lastresort/validate.h"
#include "recovery_test_shapes.h"

namespace {

using namespace lastresort;
using recovery_shapes::Shape;

std::vector<Tet> delaunay_of(const std::vector<Point>& points) {
  return delaunay(view(points)).tets;
}

// Faces of the output, as sorted triples.
std::set<Tri> face_set(const std::vector<Tet>& tets) {
  std::set<Tri> s;
  for (const Tri& f : all_faces(tets)) s.insert(f);
  return s;
}

void expect_full_recovery(const Shape& shape, const std::vector<Tet>& tets,
                          const RecoveryResult& r, const char* what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(r.missing_faces_after, 0);
  EXPECT_TRUE(r.unrecovered.empty());
  EXPECT_EQ(r.steiner_points, 0);
  EXPECT_EQ(r.points.size(), shape.points.size());
  EXPECT_TRUE(missing_faces(r.tets, shape.surface).empty());
  ValidationReport v = validate(view(r.points), r.tets, shape.surface, r.materials);
  EXPECT_TRUE(v.valid()) << v.summary();
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.recovered_faces, r.missing_faces_before);
  (void)tets;
}

TEST(BoundaryRecovery, FoldedSphereHullPath) {
  Shape s = recovery_shapes::bumpy_sphere(3, 1.0, 0.3);
  std::vector<Tet> tets = delaunay_of(s.points);
  const std::vector<Tet> tets_copy = tets;
  const std::vector<Tri> surface_copy = s.surface;
  ASSERT_GT(missing_faces(tets, s.surface).size(), 20u) << "the test needs missing faces";
  auto t0 = std::chrono::steady_clock::now();
  RecoveryResult r = recover_boundary(view(s.points), tets, s.surface);
  double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("folded sphere: %d missing, %d flips, %d cavities, %lld nodes, %.3f ms (%.1f us/face)\n",
              r.missing_faces_before, r.flips, r.cavities, static_cast<long long>(r.nodes), sec * 1e3,
              sec * 1e6 / std::max(1, r.missing_faces_before));
  EXPECT_EQ(r.path_used, RecoveryPath::hull);
  expect_full_recovery(s, tets, r, "folded sphere");
  // Many missing faces of a Delaunay mesh lack one edge that a 2-3 flip makes;
  // the others need cavities.
  EXPECT_GT(r.flips, 0);
  EXPECT_GT(r.cavities, 0);
  // The report's statistics are those of the input and of the output.
  const QualityStats before = quality_stats(view(s.points), tets);
  const QualityStats after = quality_stats(view(r.points), r.tets);
  EXPECT_EQ(r.quality_before.count, static_cast<Index>(tets.size()));
  EXPECT_EQ(r.quality_after.count, static_cast<Index>(r.tets.size()));
  EXPECT_EQ(r.quality_before.min, before.min);
  EXPECT_EQ(r.quality_before.slivers, before.slivers);
  EXPECT_EQ(r.quality_after.mean, after.mean);
  EXPECT_EQ(r.quality_after.histogram, after.histogram);
  EXPECT_EQ(tets, tets_copy);
  EXPECT_EQ(s.surface, surface_copy);
  // One region, numbered 1.
  for (Index m : r.materials) EXPECT_EQ(m, 1);
}

TEST(BoundaryRecovery, Deterministic) {
  Shape s = recovery_shapes::bumpy_sphere(2, 1.0, 0.3);
  std::vector<Tet> tets = delaunay_of(s.points);
  RecoveryResult a = recover_boundary(view(s.points), tets, s.surface);
  RecoveryResult b = recover_boundary(view(s.points), tets, s.surface);
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.materials, b.materials);
  EXPECT_EQ(a.nodes, b.nodes);
}

TEST(BoundaryRecovery, SubdividedThinBoxFacesOnTheHull) {
  // Coplanar hull facets: Delaunay triangulates them its own way, so Θ's
  // diagonals are missing on the hull itself.
  Shape s = recovery_shapes::subdivided_box(4, 1.0, 0.7, 0.15);
  // A few interior points.
  s.points.push_back({0.31, 0.29, 0.07});
  s.points.push_back({0.62, 0.41, 0.08});
  std::vector<Tet> tets = delaunay_of(s.points);
  ASSERT_FALSE(missing_faces(tets, s.surface).empty()) << "the test needs missing faces";
  RecoveryResult r = recover_boundary(view(s.points), tets, s.surface);
  EXPECT_EQ(r.path_used, RecoveryPath::hull);
  expect_full_recovery(s, tets, r, "thin box");
}

TEST(BoundaryRecovery, NestedShellsTwoMaterials) {
  Shape s = recovery_shapes::bumpy_sphere(3, 1.0, 0.3);
  const Index outer_count = static_cast<Index>(s.points.size());
  recovery_shapes::append(s, recovery_shapes::bumpy_sphere(2, 0.5, 0.3));
  std::vector<Tet> tets = delaunay_of(s.points);
  ASSERT_FALSE(missing_faces(tets, s.surface).empty());
  RecoveryResult r = recover_boundary(view(s.points), tets, s.surface);
  expect_full_recovery(s, tets, r, "nested shells");
  // The inner shell is star-shaped but not convex, so classify by the validator's
  // guarantee instead: a tet with an outer-shell vertex cannot be inside the inner
  // shell; the region numbering puts each shell's tets under one id.
  std::set<Index> inner_ids, outer_ids;
  for (std::size_t t = 0; t < r.tets.size(); ++t) {
    bool touches_outer = false;
    for (Index v : r.tets[t]) touches_outer |= v < outer_count;
    (touches_outer ? outer_ids : inner_ids).insert(r.materials[t]);
  }
  ASSERT_EQ(outer_ids.size(), 1u);
  ASSERT_LE(inner_ids.size(), 2u);
  std::set<Index> all(r.materials.begin(), r.materials.end());
  EXPECT_EQ(all.size(), 2u);
  // Tets across each inner-shell triangle carry different ids: check via the
  // validator with materials (interfaces must separate materials).
  EXPECT_TRUE(validate(view(r.points), r.tets, s.surface, r.materials).valid());
}

// Each material's own closed surface: the inner shell twice, outward for the
// inner material and inward for the outer one. The pairs are one interface:
// the same mesh as from Θ with the interface once, reported in the caller's
// triangles (both copies of a missing pair), and errors name them too.
TEST(BoundaryRecovery, PerMaterialSurfacesShareTheirInterface) {
  Shape s = recovery_shapes::bumpy_sphere(3, 1.0, 0.3);
  const std::size_t outer_faces = s.surface.size();
  recovery_shapes::append(s, recovery_shapes::bumpy_sphere(2, 0.5, 0.3));
  std::vector<Tri> per_material = s.surface;
  for (std::size_t f = outer_faces; f < s.surface.size(); ++f)
    per_material.push_back({s.surface[f][0], s.surface[f][2], s.surface[f][1]});
  std::vector<Tet> tets = delaunay_of(s.points);
  const RecoveryResult once = recover_boundary(view(s.points), tets, s.surface);
  const RecoveryResult twice = recover_boundary(view(s.points), tets, per_material);
  EXPECT_EQ(twice.tets, once.tets);
  EXPECT_EQ(twice.materials, once.materials);
  EXPECT_EQ(std::set<Index>(twice.materials.begin(), twice.materials.end()).size(), 2u);
  EXPECT_EQ(twice.missing_faces_before,
            static_cast<Index>(missing_faces(tets, per_material).size()));
  EXPECT_GT(twice.missing_faces_before, once.missing_faces_before);
  EXPECT_EQ(twice.missing_faces_after, 0);
  EXPECT_TRUE(validate(view(twice.points), twice.tets, per_material, twice.materials).valid());

  // Out of budget: `unrecovered` is exactly what the output lacks of the input.
  RecoveryOptions short_run;
  short_run.total_node_budget = 1;
  const RecoveryResult cut = recover_boundary(view(s.points), tets, per_material, {}, short_run);
  std::vector<Index> named;
  for (const UnrecoveredFace& u : cut.unrecovered) {
    named.push_back(u.face);
    EXPECT_EQ(sorted_face(u.vertices), sorted_face(per_material[u.face]));
  }
  const std::vector<Index> lacking = missing_faces(cut.tets, per_material);
  ASSERT_FALSE(lacking.empty()) << "the test needs faces left";
  EXPECT_EQ(named, lacking);
  EXPECT_EQ(cut.missing_faces_after, static_cast<Index>(lacking.size()));

  // A repeat in the same orientation is no interface: refused, the repeat named.
  std::vector<Tri> repeated = s.surface;
  repeated.push_back(s.surface[0]);
  try {
    recover_boundary(view(s.points), tets, repeated);
    FAIL() << "expected duplicate_triangle";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::duplicate_triangle);
    EXPECT_EQ(e.elements(),
              (std::vector<std::vector<Index>>{{static_cast<Index>(repeated.size() - 1)}}));
  }
  // Errors after the pairs name the caller's index, not Θ's.
  std::vector<Tri> degenerate = per_material;
  degenerate.push_back({0, 0, 1});
  try {
    recover_delaunay(view(s.points), degenerate);
    FAIL() << "expected degenerate_triangle";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::degenerate_triangle);
    EXPECT_EQ(e.elements(), (std::vector<std::vector<Index>>{
                                {static_cast<Index>(degenerate.size() - 1)}}));
  }
}

TEST(BoundaryRecovery, InputMaterialsMajority) {
  Shape s = recovery_shapes::bumpy_sphere(2, 1.0, 0.2);
  std::vector<Tet> tets = delaunay_of(s.points);
  std::vector<Index> materials(tets.size(), 7);
  RecoveryResult r = recover_boundary(view(s.points), tets, s.surface, materials);
  EXPECT_EQ(r.missing_faces_after, 0);
  for (Index m : r.materials) EXPECT_EQ(m, 7);
}

TEST(BoundaryRecovery, OpenSurfaceNamesBorderEdges) {
  Shape s = recovery_shapes::unit_icosphere(1);
  std::vector<Tet> tets = delaunay_of(s.points);
  Tri removed = s.surface.back();
  s.surface.pop_back();
  try {
    recover_boundary(view(s.points), tets, s.surface);
    FAIL() << "expected open_surface";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::open_surface);
    EXPECT_EQ(e.element_kind(), ElementKind::edge);
    std::set<Edge> expected = {sorted_edge(removed[0], removed[1]),
                               sorted_edge(removed[1], removed[2]),
                               sorted_edge(removed[2], removed[0])};
    std::set<Edge> got;
    for (const auto& el : e.elements()) got.insert(sorted_edge(el.at(0), el.at(1)));
    EXPECT_EQ(got, expected);
  }
}

TEST(BoundaryRecovery, SelfIntersectingSurfaceReportsCrossingFaces) {
  Shape s = recovery_shapes::bumpy_sphere(2, 1.0, 0.1);
  recovery_shapes::append(s, recovery_shapes::bumpy_sphere(2, 0.8, 0.1, {0.9, 0.1, 0.05}));
  std::vector<Tet> tets = delaunay_of(s.points);
  RecoveryResult r = recover_boundary(view(s.points), tets, s.surface);
  ASSERT_FALSE(r.unrecovered.empty());
  std::set<Index> crossing;
  for (const auto& u : r.unrecovered) {
    EXPECT_EQ(u.reason, UnrecoveredReason::intersecting_input) << "face " << u.face;
    EXPECT_FALSE(u.intersecting_faces.empty());
    crossing.insert(u.face);
  }
  EXPECT_FALSE(r.valid);
  // Every triangle that crosses nothing is a face of the output.
  std::set<Tri> faces = face_set(r.tets);
  for (Index f = 0; f < static_cast<Index>(s.surface.size()); ++f)
    if (!crossing.count(f)) {
      EXPECT_TRUE(faces.count(sorted_face(s.surface[f]))) << "face " << f;
    }
}

TEST(BoundaryRecovery, CarveByCentroidKeepsTheInside) {
  Shape s = recovery_shapes::bumpy_sphere(2, 1.0, 0.3);
  std::vector<Tet> tets = delaunay_of(s.points);
  std::vector<Tet> carved = carve_by_centroid(view(s.points), tets, s.surface);
  EXPECT_LT(carved.size(), tets.size());
  EXPECT_GT(carved.size(), tets.size() / 3);
  // After a full recovery (which drops the outside by flood fill), the carve of
  // the recovered mesh keeps everything: the two exact classifications agree.
  RecoveryResult r = recover_boundary(view(s.points), tets, s.surface);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(carve_by_centroid(view(r.points), r.tets, s.surface).size(), r.tets.size());
}

TEST(BoundaryRecovery, CarvedPathOpenCavities) {
  Shape s = recovery_shapes::bumpy_sphere(3, 1.0, 0.3);
  std::vector<Tet> tets = carve_by_centroid(view(s.points), delaunay_of(s.points), s.surface);
  const std::size_t missing = missing_faces(tets, s.surface).size();
  ASSERT_GT(missing, 10u) << "the carve should leave outer faces missing";
  auto t0 = std::chrono::steady_clock::now();
  RecoveryResult r = recover_boundary(view(s.points), tets, s.surface);
  double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("carved folded sphere: %d missing, %d cavities, %.3f ms (%.1f us/face)\n",
              r.missing_faces_before, r.cavities, sec * 1e3,
              sec * 1e6 / std::max(1, r.missing_faces_before));
  EXPECT_EQ(r.path_used, RecoveryPath::carved);
  expect_full_recovery(s, tets, r, "carved folded sphere");
}

TEST(BoundaryRecovery, CarvedNestedShellsInterfacesAsClosedCavities) {
  Shape s = recovery_shapes::bumpy_sphere(3, 1.0, 0.3);
  recovery_shapes::append(s, recovery_shapes::bumpy_sphere(2, 0.5, 0.3));
  std::vector<Tet> tets = carve_by_centroid(view(s.points), delaunay_of(s.points), s.surface);
  ASSERT_FALSE(missing_faces(tets, s.surface).empty());
  RecoveryResult r = recover_boundary(view(s.points), tets, s.surface);
  EXPECT_EQ(r.path_used, RecoveryPath::carved);
  expect_full_recovery(s, tets, r, "carved nested shells");
  std::set<Index> ids(r.materials.begin(), r.materials.end());
  EXPECT_EQ(ids.size(), 2u);
}

TEST(BoundaryRecovery, ForcedHullPathOnCarvedMeshNeverClaimsValid) {
  Shape s = recovery_shapes::bumpy_sphere(2, 1.0, 0.3);
  std::vector<Tet> tets = carve_by_centroid(view(s.points), delaunay_of(s.points), s.surface);
  RecoveryOptions o;
  o.path = RecoveryPath::hull;
  RecoveryResult r = recover_boundary(view(s.points), tets, s.surface, {}, o);
  EXPECT_EQ(r.path_used, RecoveryPath::hull);
  EXPECT_EQ(r.valid, validate(view(r.points), r.tets, s.surface, r.materials).valid());
  EXPECT_EQ(r.valid, r.missing_faces_after == 0);
  EXPECT_EQ(static_cast<Index>(r.unrecovered.size()), r.missing_faces_after);
}

TEST(BoundaryRecovery, BudgetKeepsWhatWasRecovered) {
  Shape s = recovery_shapes::bumpy_sphere(3, 1.0, 0.3);
  std::vector<Tet> tets = delaunay_of(s.points);
  RecoveryOptions o;
  o.total_node_budget = 20;
  RecoveryResult r = recover_boundary(view(s.points), tets, s.surface, {}, o);
  EXPECT_GT(r.missing_faces_after, 0);
  EXPECT_FALSE(r.valid);
  for (const auto& u : r.unrecovered) EXPECT_EQ(u.reason, UnrecoveredReason::budget);
  // Still a conforming mesh of positive tets.
  EXPECT_TRUE(validate(view(r.points), r.tets, {}).valid());
}

TEST(BoundaryRecovery, TimeBudgetStopsEarly) {
  Shape s = recovery_shapes::bumpy_sphere(3, 1.0, 0.3);
  std::vector<Tet> tets = delaunay_of(s.points);
  RecoveryOptions o;
  o.time_budget_seconds = 1e-9;
  RecoveryResult r = recover_boundary(view(s.points), tets, s.surface, {}, o);
  EXPECT_EQ(r.missing_faces_after, r.missing_faces_before);
  EXPECT_FALSE(r.valid);
  for (const auto& u : r.unrecovered) EXPECT_EQ(u.reason, UnrecoveredReason::budget);
  EXPECT_TRUE(validate(view(r.points), r.tets, {}).valid());
}

TEST(BoundaryRecovery, SchonhardtIsInfeasibleWithoutSteiner) {
  Shape s = recovery_shapes::schonhardt();
  std::vector<Tet> tets = delaunay_of(s.points);
  RecoveryResult r = recover_boundary(view(s.points), tets, s.surface);
  ASSERT_FALSE(r.unrecovered.empty());
  for (const auto& u : r.unrecovered) EXPECT_EQ(u.reason, UnrecoveredReason::infeasible);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.steiner_points, 0);

  RecoveryOptions o;
  o.allow_steiner = true;
  RecoveryResult rs = recover_boundary(view(s.points), tets, s.surface, {}, o);
  EXPECT_EQ(rs.missing_faces_after, 0);
  EXPECT_EQ(rs.steiner_points, 1);
  ASSERT_EQ(rs.points.size(), s.points.size() + 1);
  EXPECT_TRUE(rs.valid);
  EXPECT_TRUE(validate(view(rs.points), rs.tets, s.surface).valid());
  // The Steiner point is used and strictly inside (it is no Θ vertex).
  bool used = false;
  for (const Tet& t : rs.tets)
    for (Index v : t) used |= v == static_cast<Index>(s.points.size());
  EXPECT_TRUE(used);
}

// The improvement in the recovery's call works on any output: one with a
// face left unrecovered (it keeps the mesh's boundary, so the face stays
// missing and is still reported) and one with a Steiner point.
TEST(BoundaryRecovery, ImprovementInTheCallKeepsWhatTheRecoveryReports) {
  Shape s = recovery_shapes::schonhardt();
  std::vector<Tet> tets = delaunay_of(s.points);
  for (bool steiner : {false, true}) {
    RecoveryOptions o;
    o.allow_steiner = steiner;
    const RecoveryResult plain = recover_boundary(view(s.points), tets, s.surface, {}, o);
    o.improve = true;
    o.improvement.threshold = 0.5;
    const RecoveryResult r = recover_boundary(view(s.points), tets, s.surface, {}, o);
    ASSERT_TRUE(r.improved);
    EXPECT_EQ(r.points.size(), plain.points.size());
    EXPECT_EQ(r.missing_faces_after, plain.missing_faces_after);
    EXPECT_EQ(r.unrecovered.size(), plain.unrecovered.size());
    EXPECT_EQ(r.valid, plain.valid);
    EXPECT_EQ(r.valid, steiner);
    EXPECT_GE(r.quality_after.min, plain.quality_after.min);
    // A conforming mesh of positive tets, with every recovered face still there.
    EXPECT_TRUE(validate(view(r.points), r.tets, {}).valid());
    EXPECT_EQ(missing_faces(r.tets, s.surface).size(), static_cast<std::size_t>(r.missing_faces_after));
  }
}

TEST(BoundaryRecovery, ParseAndNames) {
  EXPECT_EQ(parse_recovery_path("auto"), RecoveryPath::automatic);
  EXPECT_EQ(parse_recovery_path("carved"), RecoveryPath::carved);
  EXPECT_STREQ(to_string(RecoveryPath::hull), "hull");
  EXPECT_STREQ(to_string(UnrecoveredReason::infeasible), "infeasible");
  EXPECT_THROW(parse_recovery_path("nope"), Error);
}

}  // namespace
