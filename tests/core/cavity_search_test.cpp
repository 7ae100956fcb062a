#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <thread>

#include "cavity_test_check.h"
#include "cavity_test_shapes.h"
#include "lastresort/cavity_search.h"
#include "lastresort/errors.h"
#include "lastresort/intersections.h"
#include "lastresort/predicates.h"
#include "lastresort/quality.h"

namespace lastresort {
namespace {

using cavity_test::Cavity;
using cavity_test::expect_valid_fill;

CavityResult fill(const Cavity& c, const CavityOptions& o = {}) {
  return fill_cavity(view(c.points), c.shell, c.constraints, c.free_points, o);
}

TEST(CavitySearch, SingleTetIsItsOwnFill) {
  Cavity c;
  c.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  c.shell = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  const CavityResult r = fill(c);
  EXPECT_EQ(r.status, CavityStatus::optimal);
  ASSERT_EQ(r.tets.size(), 1u);
  EXPECT_EQ(r.nodes, 1);
  expect_valid_fill(c, r);
}

// A tet positive by the exact predicate whose floating-point volume ratio
// rounds to 0: at threshold 0 the cavity it bounds is still filled (by it), so
// recovery can always rebuild the tets a cavity was cut from. (Found on the
// twin-boxes sample, where such a Delaunay sliver made a cavity "infeasible".)
TEST(CavitySearch, NearFlatTetWhoseQualityRoundsToZeroIsUsable) {
  Cavity c;
  c.points = {{0x1.98b3a1d3b7f8fp+6, 0x1.9d2d84e9f53dep+6, 0x1.9503fe3f5d9bdp+6},
              {0x1.a18863af2037bp+6, 0x1.91e40b513b16ap+6, 0x1.99c9d53bcae00p+6},
              {0x1.a2d90d22456aep+6, 0x1.ab83a6eb48a1dp+6, 0x1.9d8ea1d654c27p+6},
              {0x1.9a79ae6d79f58p+6, 0x1.b262e11df5135p+6, 0x1.989a742c5da63p+6}};
  const auto p = [&](int i) { return c.points[i].data(); };
  ASSERT_GT(orient3d(p(0), p(1), p(2), p(3)), 0);
  ASSERT_LE(tet_quality(p(0), p(1), p(2), p(3)), 0.0);
  c.shell = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  const CavityResult r = fill(c);
  ASSERT_EQ(r.status, CavityStatus::optimal);
  ASSERT_EQ(r.tets.size(), 1u);
  EXPECT_GT(r.min_quality, 0.0);
  expect_valid_fill(c, r);
  CavityOptions strict;
  strict.threshold = 1e-300;  // any positive threshold refuses it
  EXPECT_EQ(fill(c, strict).status, CavityStatus::infeasible);
}

TEST(CavitySearch, CubeIsFilledOptimally) {
  const Cavity c = cavity_test::unit_cube();
  const CavityResult r = fill(c);
  EXPECT_EQ(r.status, CavityStatus::optimal);
  expect_valid_fill(c, r);
  EXPECT_GE(r.tets.size(), 5u);
  EXPECT_LE(r.tets.size(), 6u);
}

TEST(CavitySearch, FreePointShieldedFromEveryShellFaceIsStillReached) {
  // Centre point 4 of a tet, with a free point 5+i between it and the centre
  // of shell face i: every tet on a shell face with apex 4 contains a shielding
  // point, so 4 is no apex of any first-layer tet. Yet a fill exists (the
  // points are in convex position inside the hull: Delaunay fills it); only
  // faces made later reach 4. Regression: the search used to answer
  // `infeasible` after 0 nodes here.
  Cavity c;
  c.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.25, 0.25, 0.25}};
  c.shell = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  for (const Tri& f : c.shell) {
    Point p;
    for (int k = 0; k < 3; ++k) {
      const double face_centre = (c.points[f[0]][k] + c.points[f[1]][k] + c.points[f[2]][k]) / 3;
      p[k] = 0.5 * (0.25 + face_centre);
    }
    c.points.push_back(p);
  }
  c.free_points = {4, 5, 6, 7, 8};
  const CavityResult r = fill(c);
  EXPECT_EQ(r.status, CavityStatus::optimal) << r.nodes << " nodes";
  expect_valid_fill(c, r);
}

TEST(CavitySearch, CubeWithCentreUsesTheFreePoint) {
  Cavity c = cavity_test::unit_cube();
  c.free_points = {8};
  c.points.push_back({0.5, 0.5, 0.5});
  const CavityResult r = fill(c);
  EXPECT_EQ(r.status, CavityStatus::optimal);
  expect_valid_fill(c, r);
  EXPECT_EQ(r.tets.size(), 12u);  // the only fill: a cone over the 12 shell triangles
}

TEST(CavitySearch, GridCubeWithManyCoplanarPoints) {
  for (bool centre : {true, false}) {
    const Cavity c = cavity_test::grid_cube(centre);
    CavityOptions o;
    o.node_budget = 5000;
    const CavityResult r = fill(c, o);
    SCOPED_TRACE(centre ? "with centre" : "without centre");
    expect_valid_fill(c, r);
  }
}

TEST(CavitySearch, PrismsWithFillableDiagonalsAreFilled) {
  for (double twist : {0.0, 0.3, -0.3}) {
    const Cavity c = cavity_test::twisted_prism(twist, false);
    const CavityResult r = fill(c);
    EXPECT_EQ(r.status, CavityStatus::optimal) << twist;
    expect_valid_fill(c, r);
    EXPECT_GE(r.tets.size(), 3u);
  }
  // Cyclic diagonals on convex edges (negative twist): a convex polyhedron, coning works.
  const Cavity convex = cavity_test::twisted_prism(-M_PI / 6);
  expect_valid_fill(convex, fill(convex));
}

TEST(CavitySearch, StraightPrismWithCyclicDiagonalsIsInfeasible) {
  // The classic fact: of the 8 diagonal patterns of a prism, the 2 cyclic ones
  // admit no tetrahedralization, even without a twist (coplanar side quads).
  const Cavity c = cavity_test::twisted_prism(0.0, true);
  EXPECT_EQ(fill(c).status, CavityStatus::infeasible);
}

TEST(CavitySearch, SchonhardtPrismIsProvenInfeasibleQuickly) {
  const Cavity c = cavity_test::twisted_prism(M_PI / 6);
  const CavityResult r = fill(c);
  EXPECT_EQ(r.status, CavityStatus::infeasible);
  EXPECT_TRUE(r.tets.empty());
  EXPECT_LE(r.nodes, 10);
  // Same verdict without the paper's rule and without the table.
  CavityOptions o;
  o.fail_first = false;
  o.transposition_table = false;
  EXPECT_EQ(fill(c, o).status, CavityStatus::infeasible);
}

// The proof at the root names a shell face that no tet can take; checked here
// by brute force: every other vertex, as the apex on the face's inner side,
// gives a flat or inverted tet or one that a shell triangle passes into.
TEST(CavitySearch, SchonhardtPrismNamesAShellFaceNoTetCanTake) {
  const Cavity c = cavity_test::twisted_prism(M_PI / 6);
  const CavityResult r = fill(c);
  ASSERT_EQ(r.status, CavityStatus::infeasible);
  ASSERT_EQ(r.dead_faces.size(), 1u);
  const Tri d = r.dead_faces[0];
  auto same_rotation = [&](const Tri& s) {
    for (int k = 0; k < 3; ++k)
      if (s[k] == d[0] && s[(k + 1) % 3] == d[1] && s[(k + 2) % 3] == d[2]) return true;
    return false;
  };
  ASSERT_TRUE(std::any_of(c.shell.begin(), c.shell.end(), same_rotation));
  auto p = [&](Index i) { return c.points[i].data(); };
  for (Index apex = 0; apex < static_cast<Index>(c.points.size()); ++apex) {
    if (apex == d[0] || apex == d[1] || apex == d[2]) continue;
    // Inward: the shell face reversed, then the apex.
    if (orient3d(p(d[0]), p(d[2]), p(d[1]), p(apex)) <= 0) continue;
    bool crossed = false;
    for (const Tri& s : c.shell)
      crossed = crossed || triangle_meets_open_tet(p(s[0]), p(s[1]), p(s[2]), p(d[0]), p(d[2]),
                                                   p(d[1]), p(apex));
    EXPECT_TRUE(crossed) << "apex " << apex << " makes a valid tet on the dead face";
  }
  // A fillable cavity names none.
  Cavity centred = c;
  centred.free_points = {6};
  centred.points.push_back({0, 0, 0.5});
  EXPECT_TRUE(fill(centred).dead_faces.empty());
}

TEST(CavitySearch, SchonhardtPrismWithCentreIsFillable) {
  Cavity c = cavity_test::twisted_prism(M_PI / 6);
  c.free_points = {6};
  c.points.push_back({0, 0, 0.5});
  const CavityResult r = fill(c);
  EXPECT_EQ(r.status, CavityStatus::optimal);
  expect_valid_fill(c, r);
}

TEST(CavitySearch, RandomConvexHullsAreAlwaysFillable) {
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 5 + trial % 16;
    const Cavity c = cavity_test::random_convex_cavity(n, trial % 3, rng);
    for (bool fail_first : {true, false}) {
      CavityOptions o;
      o.fail_first = fail_first;
      o.node_budget = 500;  // a fill is found long before; optimality is not the point here
      const CavityResult r = fill(c, o);
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " n " << n << " ff " << fail_first);
      expect_valid_fill(c, r);
    }
  }
}

TEST(CavitySearch, ThresholdIsRespectedAndCanMakeACavityInfeasible) {
  const Cavity c = cavity_test::unit_cube();
  const CavityResult best = fill(c);
  ASSERT_EQ(best.status, CavityStatus::optimal);
  CavityOptions o;
  o.threshold = best.min_quality;  // strictly above the optimum: nothing qualifies
  EXPECT_EQ(fill(c, o).status, CavityStatus::infeasible);
  o.threshold = best.min_quality * 0.999;
  const CavityResult r = fill(c, o);
  EXPECT_EQ(r.status, CavityStatus::optimal);
  EXPECT_EQ(r.min_quality, best.min_quality);
  for (const Tet& t : r.tets)
    EXPECT_GT(tet_quality(c.points[t[0]].data(), c.points[t[1]].data(), c.points[t[2]].data(),
                          c.points[t[3]].data()),
              o.threshold);
}

TEST(CavitySearch, OptimizationNeverWorsensTheFirstFill) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    const Cavity c = cavity_test::random_convex_cavity(6 + trial % 4, 1, rng);
    CavityOptions first;
    first.optimize = false;
    const CavityResult a = fill(c, first);
    const CavityResult b = fill(c);
    expect_valid_fill(c, a);
    expect_valid_fill(c, b);
    EXPECT_NE(a.status, CavityStatus::budget);
    EXPECT_EQ(b.status, CavityStatus::optimal);
    EXPECT_GE(b.min_quality, a.min_quality);
  }
}

TEST(CavitySearch, StarShapedWithKernelPointIsFilled) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 6; ++trial) {
    const int rings = 3 + trial % 4, segments = 4 + trial;  // up to 100 shell faces
    const Cavity c = cavity_test::star_shaped(rings, segments, 0.3, true, rng);
    ASSERT_LE(c.shell.size(), 100u);
    CavityOptions o;
    o.node_budget = 2000;
    const CavityResult r = fill(c, o);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " faces " << c.shell.size());
    expect_valid_fill(c, r);
  }
}

TEST(CavitySearch, StarShapedWithoutKernelPoint) {
  std::mt19937 rng(5);
  int filled = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const Cavity c = cavity_test::star_shaped(3 + trial % 4, 4 + trial, 0.15, false, rng);
    CavityOptions o;
    o.node_budget = 2000;
    const CavityResult r = fill(c, o);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " faces " << c.shell.size());
    if (r.status == CavityStatus::optimal || r.status == CavityStatus::feasible) {
      expect_valid_fill(c, r);
      ++filled;
    }
  }
  EXPECT_GE(filled, 4);
}

TEST(CavitySearch, ConstraintSquareSplitsTheCube) {
  // The cube cut at x = 0.5 by an internal square (two triangles) over midpoints.
  Cavity c;
  const double xs[3] = {0, 0.5, 1};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) c.points.push_back({xs[i], double(j), double(k)});
  auto id = [](int i, int j, int k) { return static_cast<Index>(4 * i + 2 * j + k); };
  // Outward shell: x=0 and x=1 squares, and the four side faces, each split at x=0.5.
  c.shell = {{id(0, 0, 0), id(0, 0, 1), id(0, 1, 1)}, {id(0, 0, 0), id(0, 1, 1), id(0, 1, 0)},
             {id(2, 0, 0), id(2, 1, 1), id(2, 0, 1)}, {id(2, 0, 0), id(2, 1, 0), id(2, 1, 1)}};
  for (int i = 0; i < 2; ++i) {
    // y = 0 (normal -y), y = 1 (+y), z = 0 (-z), z = 1 (+z).
    c.shell.push_back({id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 0, 1)});
    c.shell.push_back({id(i, 0, 0), id(i + 1, 0, 1), id(i, 0, 1)});
    c.shell.push_back({id(i, 1, 0), id(i + 1, 1, 1), id(i + 1, 1, 0)});
    c.shell.push_back({id(i, 1, 0), id(i, 1, 1), id(i + 1, 1, 1)});
    c.shell.push_back({id(i, 0, 0), id(i + 1, 1, 0), id(i + 1, 0, 0)});
    c.shell.push_back({id(i, 0, 0), id(i, 1, 0), id(i + 1, 1, 0)});
    c.shell.push_back({id(i, 0, 1), id(i + 1, 0, 1), id(i + 1, 1, 1)});
    c.shell.push_back({id(i, 0, 1), id(i + 1, 1, 1), id(i, 1, 1)});
  }
  c.constraints = {{id(1, 0, 0), id(1, 1, 0), id(1, 1, 1)}, {id(1, 0, 0), id(1, 1, 1), id(1, 0, 1)}};
  const CavityResult r = fill(c);
  EXPECT_EQ(r.status, CavityStatus::optimal);
  expect_valid_fill(c, r);
  // No tet crosses the wall: every tet lies on one side of x = 0.5.
  for (const Tet& t : r.tets) {
    bool left = false, right = false;
    for (Index v : t) left |= c.points[v][0] < 0.5, right |= c.points[v][0] > 0.5;
    EXPECT_FALSE(left && right);
  }
}

TEST(CavitySearch, ConstraintTriangleInsideOctahedron) {
  // Octahedron split by the triangle through three equatorial vertices is not
  // possible (they are not a face-closed wall); use the equatorial square instead.
  Cavity c;
  c.points = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int i = 0; i < 4; ++i) {
    const Index a = i, b = (i + 1) % 4;
    c.shell.push_back({a, b, 4});
    c.shell.push_back({b, a, 5});
  }
  c.constraints = {{0, 1, 2}, {0, 2, 3}};
  const CavityResult r = fill(c);
  EXPECT_EQ(r.status, CavityStatus::optimal);
  expect_valid_fill(c, r);
  EXPECT_EQ(r.tets.size(), 4u);
  // The other diagonal as constraint gives another valid fill.
  c.constraints = {{0, 1, 3}, {1, 2, 3}};
  const CavityResult s = fill(c);
  expect_valid_fill(c, s);
}

TEST(CavitySearch, ImpossibleConstraintIsInfeasible) {
  // A constraint triangle through the cube's interior that no tet set can
  // carry on both sides without using a missing vertex: its plane cuts cube
  // edges away from any vertex. (0,3,5) is a corner-cutting triangle of the cube:
  // the wall is fine; but (0,3,6) + (0,5,6) ... keep it simple: an internal
  // triangle (1,2,4): the corner tet (0,1,2,4) on one side, the rest on the other.
  Cavity c = cavity_test::unit_cube();
  c.constraints = {{1, 2, 4}};
  const CavityResult r = fill(c);
  // The wall must be closed for a two-sided fill: an isolated triangle is not
  // (its edges are not cube edges), so no fill exists.
  EXPECT_EQ(r.status, CavityStatus::infeasible);
}

TEST(CavitySearch, DeterministicForTheSameInput) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 5; ++trial) {
    const Cavity c = cavity_test::star_shaped(4, 6, 0.25, trial & 1, rng);
    CavityOptions o;
    o.node_budget = 3000;
    const CavityResult a = fill(c, o), b = fill(c, o);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.tets, b.tets);
    EXPECT_EQ(a.nodes, b.nodes);
    EXPECT_EQ(a.min_quality, b.min_quality);
  }
}

// order_seed: restarts of a first-fill search try candidates in other orders;
// each order gives a valid fill, the same one every time, and the orders
// differ (else restarts would repeat the first search); it never applies
// to branch and bound, whose lists must stay best first.
TEST(CavitySearch, SeededOrdersGiveValidDeterministicFills) {
  std::mt19937 rng(99);
  int differing = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const Cavity c = cavity_test::random_convex_cavity(10 + trial % 6, trial % 3, rng);
    CavityOptions first;
    first.optimize = false;
    const CavityResult base = fill(c, first);
    expect_valid_fill(c, base);
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      CavityOptions o = first;
      o.order_seed = seed;
      const CavityResult a = fill(c, o), b = fill(c, o);
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " seed " << seed);
      expect_valid_fill(c, a);
      EXPECT_EQ(a.tets, b.tets);
      EXPECT_EQ(a.nodes, b.nodes);
      differing += a.tets != base.tets;
    }
    CavityOptions optimizing;
    optimizing.order_seed = 5;
    const CavityResult seeded = fill(c, optimizing), plain = fill(c);
    EXPECT_EQ(seeded.tets, plain.tets);
    EXPECT_EQ(seeded.nodes, plain.nodes);
  }
  EXPECT_GT(differing, 0);
}

// Each thread keeps one search workspace: what an earlier search left in it
// (a larger cavity, a refused shell, another measure) must not change an answer.
TEST(CavitySearch, SameAnswerWhateverTheThreadSearchedBefore) {
  std::mt19937 rng(77);
  const Cavity small = cavity_test::star_shaped(3, 5, 0.2, true, rng);
  const Cavity large = cavity_test::star_shaped(6, 8, 0.25, true, rng);
  CavityOptions o;
  o.node_budget = 3000;
  const CavityResult first = fill(small, o);
  ASSERT_TRUE(first.status == CavityStatus::optimal || first.status == CavityStatus::feasible);
  auto expect_same = [&](const CavityResult& r) {
    EXPECT_EQ(r.status, first.status);
    EXPECT_EQ(r.tets, first.tets);
    EXPECT_EQ(r.nodes, first.nodes);
    EXPECT_EQ(r.min_quality, first.min_quality);
  };
  CavityOptions other = o;
  other.measure = QualityMeasure::radius_ratio;
  other.threshold = 0.01;
  fill(large, other);
  expect_same(fill(small, o));
  Cavity open = small;
  open.shell.pop_back();  // refused mid-way through the input checks
  EXPECT_THROW(fill(open, o), Error);
  expect_same(fill(small, o));
  CavityResult on_thread;
  std::thread([&] { on_thread = fill(small, o); }).join();
  expect_same(on_thread);
}

TEST(CavitySearch, FeaturesDoNotChangeTheOptimum) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 8; ++trial) {
    const Cavity c = cavity_test::random_convex_cavity(6 + trial % 4, trial % 2, rng);
    const CavityResult ref = fill(c);
    ASSERT_EQ(ref.status, CavityStatus::optimal);
    for (int variant = 0; variant < 15; ++variant) {  // 15 = all on = ref
      CavityOptions o;
      o.fail_first = variant & 1;
      o.transposition_table = variant & 2;
      o.backjumping = variant & 4;
      o.top_probes = variant & 8;
      const CavityResult r = fill(c, o);
      EXPECT_EQ(r.status, CavityStatus::optimal);
      EXPECT_EQ(r.min_quality, ref.min_quality) << "trial " << trial << " variant " << variant;
    }
  }
}

// Searches long enough to go back to the root after improvements (see
// restart_due) and to probe above the incumbent (without the top probes,
// which make these searches short): the optimum is the same as without
// backjumping and the table, as without the probes, whose searches take
// other paths, and as with the top probes, which take fewer nodes in all.
TEST(CavitySearch, LongSearchesAgreeOnTheOptimum) {
  std::mt19937 rng(47);
  int long_searches = 0, probed = 0;
  std::int64_t nodes_bisecting = 0, nodes_from_top = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const Cavity c = cavity_test::random_convex_cavity(20 + trial, 4, rng);
    CavityOptions bisecting;
    bisecting.top_probes = false;
    const CavityResult ref = fill(c, bisecting);
    ASSERT_EQ(ref.status, CavityStatus::optimal);
    expect_valid_fill(c, ref);
    long_searches += ref.nodes > 10 * static_cast<std::int64_t>(ref.tets.size());
    CavityOptions plain = bisecting;
    plain.transposition_table = false;
    plain.backjumping = false;
    const CavityResult r = fill(c, plain);
    EXPECT_EQ(r.status, CavityStatus::optimal);
    EXPECT_EQ(r.min_quality, ref.min_quality) << "trial " << trial;
    CavityOptions no_probes;
    no_probes.probes = false;
    const CavityResult q = fill(c, no_probes);
    EXPECT_EQ(q.status, CavityStatus::optimal);
    EXPECT_EQ(q.min_quality, ref.min_quality) << "trial " << trial;
    probed += q.nodes != ref.nodes;
    const CavityResult top = fill(c);
    EXPECT_EQ(top.status, CavityStatus::optimal);
    EXPECT_EQ(top.min_quality, ref.min_quality) << "trial " << trial;
    expect_valid_fill(c, top);
    nodes_bisecting += ref.nodes;
    nodes_from_top += top.nodes;
  }
  EXPECT_GT(long_searches, 0);  // else the test does not reach the restarts
  EXPECT_GT(probed, 0);         // else it does not reach the probes
  EXPECT_LT(nodes_from_top, nodes_bisecting);
}

// Both node budgets stop a search that has no fill yet; the first-fill budget
// ends only such a search: with room for the first fill, the result is that
// of the search without it.
TEST(CavitySearch, NodeBudgetsStopTheSearch) {
  std::mt19937 rng(3);
  const Cavity c = cavity_test::random_convex_cavity(16, 3, rng);
  for (std::int64_t CavityOptions::*budget :
       {&CavityOptions::node_budget, &CavityOptions::first_fill_node_budget}) {
    CavityOptions o;
    o.*budget = 3;
    const CavityResult r = fill(c, o);
    EXPECT_EQ(r.status, CavityStatus::budget);
    EXPECT_LE(r.nodes, 3);
    EXPECT_TRUE(r.tets.empty());
  }
  const CavityResult full = fill(c, CavityOptions{});
  ASSERT_EQ(full.status, CavityStatus::optimal);
  CavityOptions o;
  o.first_fill_node_budget = full.nodes;  // the first fill comes sooner; optimizing goes on past it
  const CavityResult r = fill(c, o);
  EXPECT_EQ(r.status, CavityStatus::optimal);
  EXPECT_EQ(r.tets, full.tets);
  EXPECT_EQ(r.nodes, full.nodes);
}

TEST(CavitySearch, OtherQualityMeasures) {
  const Cavity c = cavity_test::unit_cube();
  for (QualityMeasure m : {QualityMeasure::radius_ratio, QualityMeasure::mean_ratio,
                           QualityMeasure::min_dihedral}) {
    CavityOptions o;
    o.measure = m;
    const CavityResult r = fill(c, o);
    expect_valid_fill(c, r, m);
  }
}

void expect_invalid(const Cavity& c, ElementKind kind) {
  try {
    fill(c);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_argument) << e.what();
    EXPECT_EQ(e.element_kind(), kind) << e.what();
    EXPECT_FALSE(e.elements().empty());
  }
}

TEST(CavitySearch, RejectsBadShells) {
  Cavity open = cavity_test::unit_cube();
  open.shell.pop_back();
  expect_invalid(open, ElementKind::edge);

  Cavity flipped = cavity_test::unit_cube();
  std::swap(flipped.shell[0][1], flipped.shell[0][2]);
  expect_invalid(flipped, ElementKind::edge);

  Cavity out_of_range = cavity_test::unit_cube();
  out_of_range.shell[3][1] = 42;
  expect_invalid(out_of_range, ElementKind::face);

  Cavity repeated = cavity_test::unit_cube();
  repeated.shell[2][1] = repeated.shell[2][0];
  expect_invalid(repeated, ElementKind::face);

  Cavity duplicate = cavity_test::unit_cube();
  duplicate.constraints = {duplicate.shell[5]};
  expect_invalid(duplicate, ElementKind::face);

  Cavity bad_free = cavity_test::unit_cube();
  bad_free.free_points = {-1};
  expect_invalid(bad_free, ElementKind::vertex);

  Cavity tiny;
  tiny.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  tiny.shell = {{0, 1, 2}, {0, 2, 1}};
  EXPECT_THROW(fill(tiny), Error);
}

}  // namespace
}  // namespace lastresort
