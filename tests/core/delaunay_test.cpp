// Delaunay tetrahedralization: validity (orientation, conformity, convex-hull
// boundary, every point used), the empty-sphere property checked exactly on
// every interior face, against brute force on small inputs, on degenerate
// inputs (lattices, cospherical, coplanar hull points, collinear subsets),
// duplicates, errors, determinism; plus the spatial sort and inline filters.
#include "lastresort/delaunay.h"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "internal/delaunay_mesh.h"
#include "internal/delaunay_predicates.h"
#include "internal/input_mesh.h"
#include "internal/delaunay_triangulation.h"
#include "internal/spatial_sort.h"
#include "lastresort/errors.h"
#include "lastresort/predicates.h"

namespace lastresort {
namespace {

using Face = std::array<Index, 3>;

Face sorted3(Index a, Index b, Index c) {
  Face f = {a, b, c};
  std::sort(f.begin(), f.end());
  return f;
}

// Every check of a Delaunay result, exact (insphere_sos with the input indices).
void expect_valid_delaunay(const std::vector<Point>& pts, const DelaunayResult& result) {
  const Index n = static_cast<Index>(pts.size());
  ASSERT_FALSE(result.tets.empty());
  // Positive orientation and index range.
  for (const Tet& t : result.tets) {
    for (Index v : t) ASSERT_TRUE(v >= 0 && v < n);
    ASSERT_EQ(orient3d(pts[t[0]].data(), pts[t[1]].data(), pts[t[2]].data(), pts[t[3]].data()), 1)
        << t[0] << " " << t[1] << " " << t[2] << " " << t[3];
  }
  // Conformity: each face in one tet (boundary) or two tets with opposite orientations.
  struct Use {
    std::size_t tet;
    int face;
  };
  std::map<Face, std::vector<Use>> faces;
  for (std::size_t t = 0; t < result.tets.size(); ++t)
    for (int i = 0; i < 4; ++i) {
      const Tet& tv = result.tets[t];
      faces[sorted3(tv[kTetFaces[i][0]], tv[kTetFaces[i][1]], tv[kTetFaces[i][2]])].push_back(
          {t, i});
    }
  std::vector<std::array<Index, 3>> boundary;
  for (const auto& [key, uses] : faces) {
    ASSERT_LE(uses.size(), 2u);
    if (uses.size() == 1) {
      const Tet& t = result.tets[uses[0].tet];
      const auto& f = kTetFaces[uses[0].face];
      boundary.push_back({t[f[0]], t[f[1]], t[f[2]]});
      continue;
    }
    // Interior face: the opposite vertices lie on opposite sides (follows from
    // both tets positive when they do not overlap) and the empty-sphere test.
    const Tet& t1 = result.tets[uses[0].tet];
    const Tet& t2 = result.tets[uses[1].tet];
    const Index e2 = t2[uses[1].face];
    const Index e1 = t1[uses[0].face];
    const auto& f1 = kTetFaces[uses[0].face];
    ASSERT_EQ(orient3d(pts[t1[f1[0]]].data(), pts[t1[f1[1]]].data(), pts[t1[f1[2]]].data(),
                       pts[e2].data()),
              1);
    ASSERT_EQ(insphere_sos(pts[t1[0]].data(), pts[t1[1]].data(), pts[t1[2]].data(),
                           pts[t1[3]].data(), pts[e2].data(), t1[0], t1[1], t1[2], t1[3], e2),
              -1)
        << "vertex " << e2 << " inside the sphere of a neighbour";
    ASSERT_EQ(insphere_sos(pts[t2[0]].data(), pts[t2[1]].data(), pts[t2[2]].data(),
                           pts[t2[3]].data(), pts[e1].data(), t2[0], t2[1], t2[2], t2[3], e1),
              -1);
  }
  // Boundary = convex hull: a closed surface (each edge in two boundary faces)
  // whose faces have every point on their inner side or plane.
  std::map<std::array<Index, 2>, int> edge_count;
  for (const auto& f : boundary) {
    for (int k = 0; k < 3; ++k) {
      Index a = f[k], b = f[(k + 1) % 3];
      ++edge_count[{std::min(a, b), std::max(a, b)}];
    }
    for (Index q = 0; q < n; ++q)
      ASSERT_LE(orient3d(pts[f[0]].data(), pts[f[1]].data(), pts[f[2]].data(), pts[q].data()), 0)
          << "point " << q << " outside boundary face";
  }
  for (const auto& [e, c] : edge_count) ASSERT_EQ(c, 2);
  // Every distinct point is a vertex; duplicates are not.
  std::vector<char> used(n, 0);
  for (const Tet& t : result.tets)
    for (Index v : t) used[v] = 1;
  std::vector<char> duplicate(n, 0);
  for (const auto& d : result.duplicates) {
    ASSERT_LT(d[1], d[0]);
    ASSERT_EQ(pts[d[0]], pts[d[1]]);
    duplicate[d[0]] = 1;
  }
  for (Index v = 0; v < n; ++v) EXPECT_EQ(used[v], duplicate[v] ? 0 : 1) << "point " << v;
}

// The tet set, independent of vertex order inside tets and of tet order.
std::vector<Tet> canonical(std::vector<Tet> tets) {
  for (Tet& t : tets) std::sort(t.begin(), t.end());
  std::sort(tets.begin(), tets.end());
  return tets;
}

// Sum of 6 * volume, exactly.
mpq_class six_volume(const std::vector<Point>& pts, const std::vector<Tet>& tets) {
  mpq_class total = 0;
  for (const Tet& t : tets) {
    mpq_class m[3][3];
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) m[r][k] = mpq_class(pts[t[r + 1]][k]) - mpq_class(pts[t[0]][k]);
    total += m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
             m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
             m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }
  return total;
}

std::vector<Point> random_points(int n, unsigned seed, double lo = 0, double hi = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<Point> pts(n);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  return pts;
}

std::vector<Point> grid(int k, double scale = 1, double offset = 0) {
  std::vector<Point> pts;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)
      for (int l = 0; l < k; ++l) pts.push_back({offset + scale * i, offset + scale * j, offset + scale * l});
  return pts;
}

TEST(Delaunay, RandomPointsAreValidDelaunay) {
  const auto pts = random_points(1500, 1);
  const DelaunayResult r = delaunay(view(pts));
  EXPECT_TRUE(r.duplicates.empty());
  expect_valid_delaunay(pts, r);
}

// The triangulation's own adjacency is the one the validator's face table
// finds, on points in general position and on a lattice (cospherical sets).
TEST(Delaunay, AdjacencyIsTheFaceTables) {
  std::vector<Point> lattice;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) lattice.push_back({double(i), double(j), double(k)});
  for (const auto& pts : {random_points(3000, 7), lattice}) {
    std::vector<std::array<Index, 4>> from_triangulation, from_table;
    const DelaunayResult d =
        internal::delaunay_with_adjacency(view(pts), DelaunayOptions{}, &from_triangulation);
    EXPECT_EQ(d.tets, delaunay(view(pts)).tets);
    internal::require_conforming_mesh(view(pts), d.tets, "test", &from_table);
    EXPECT_EQ(from_triangulation, from_table);
  }
}

TEST(Delaunay, MatchesBruteForceOnSmallGenericInput) {
  for (unsigned seed = 0; seed < 5; ++seed) {
    const auto pts = random_points(22, 100 + seed, -1, 1);
    const Index n = static_cast<Index>(pts.size());
    std::vector<Tet> brute;
    for (Index a = 0; a < n; ++a)
      for (Index b = a + 1; b < n; ++b)
        for (Index c = b + 1; c < n; ++c)
          for (Index d = c + 1; d < n; ++d) {
            Tet t = {a, b, c, d};
            const int o = orient3d(pts[a].data(), pts[b].data(), pts[c].data(), pts[d].data());
            ASSERT_NE(o, 0);
            if (o < 0) std::swap(t[0], t[1]);
            bool empty = true;
            for (Index e = 0; e < n && empty; ++e) {
              if (e == a || e == b || e == c || e == d) continue;
              empty = insphere(pts[t[0]].data(), pts[t[1]].data(), pts[t[2]].data(),
                               pts[t[3]].data(), pts[e].data()) < 0;
            }
            if (empty) brute.push_back(t);
          }
    const DelaunayResult r = delaunay(view(pts), {seed});
    EXPECT_EQ(canonical(r.tets), canonical(brute));
  }
}

TEST(Delaunay, LargerRandomInputAndSeedIndependence) {
  const auto pts = random_points(20000, 2, -3, 5);
  const DelaunayResult a = delaunay(view(pts), {0});
  const DelaunayResult b = delaunay(view(pts), {12345});
  // The Delaunay triangulation of points in general position is unique.
  EXPECT_EQ(canonical(a.tets), canonical(b.tets));
  // Euler-type sanity: about 6.5 tets per point for uniform points.
  EXPECT_GT(a.tets.size(), 6u * pts.size());
  EXPECT_LT(a.tets.size(), 7u * pts.size());
}

TEST(Delaunay, DeterministicForSameSeed) {
  const auto pts = random_points(3000, 3);
  const DelaunayResult a = delaunay(view(pts), {7});
  const DelaunayResult b = delaunay(view(pts), {7});
  EXPECT_EQ(a.tets, b.tets);
}

TEST(Delaunay, IntegerGridLattice) {
  const auto pts = grid(6);
  const DelaunayResult r = delaunay(view(pts));
  expect_valid_delaunay(pts, r);
  EXPECT_EQ(six_volume(pts, r.tets), mpq_class(6 * 125));
  // The perturbation depends on point indices only: any seed, same result.
  EXPECT_EQ(canonical(r.tets), canonical(delaunay(view(pts), {99}).tets));
}

TEST(Delaunay, ScaledShiftedGridLattice) {
  const auto pts = grid(5, 0.3, 1e3);
  const DelaunayResult r = delaunay(view(pts), {5});
  expect_valid_delaunay(pts, r);
  EXPECT_EQ(canonical(r.tets), canonical(delaunay(view(pts), {6}).tets));
}

TEST(Delaunay, CosphericalIntegerPoints) {
  // All integer points with x^2 + y^2 + z^2 = 425, centred at (3, -2, 1), plus the centre.
  std::vector<Point> pts;
  for (int x = -21; x <= 21; ++x)
    for (int y = -21; y <= 21; ++y)
      for (int z = -21; z <= 21; ++z)
        if (x * x + y * y + z * z == 425) pts.push_back({3.0 + x, -2.0 + y, 1.0 + z});
  ASSERT_GE(pts.size(), 100u);
  {
    const DelaunayResult r = delaunay(view(pts));
    expect_valid_delaunay(pts, r);
    EXPECT_EQ(canonical(r.tets), canonical(delaunay(view(pts), {3}).tets));
  }
  pts.push_back({3, -2, 1});
  expect_valid_delaunay(pts, delaunay(view(pts)));
}

TEST(Delaunay, NearlyCosphericalSphereSampling) {
  // Normalized random directions: cospherical up to rounding, so the filters
  // often cannot decide and the exact predicates do; all points on the hull.
  std::mt19937_64 rng(15);
  std::normal_distribution<double> g(0, 1);
  std::vector<Point> pts;
  for (int i = 0; i < 600; ++i) {
    const double x = g(rng), y = g(rng), z = g(rng), r = std::sqrt(x * x + y * y + z * z);
    pts.push_back({x / r, y / r, z / r});
  }
  const DelaunayResult r = delaunay(view(pts));
  expect_valid_delaunay(pts, r);
  EXPECT_EQ(canonical(r.tets), canonical(delaunay(view(pts), {21}).tets));
}

TEST(Delaunay, PointsOnHullFacesAndEdges) {
  // Cube corners, dyadic points on its faces and edges, random inside.
  std::vector<Point> pts = grid(2, 4.0);
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> u(1, 31);
  for (int i = 0; i < 60; ++i) {
    const int axis = i % 3;
    Point p = {u(rng) / 8.0, u(rng) / 8.0, u(rng) / 8.0};
    p[axis] = (i % 2) ? 4.0 : 0.0;
    pts.push_back(p);
    Point e = {u(rng) / 8.0, 0.0, 4.0};  // on an edge of the cube
    std::rotate(e.begin(), e.begin() + axis, e.end());
    pts.push_back(e);
  }
  const auto inner = random_points(50, 5, 0.5, 3.5);
  pts.insert(pts.end(), inner.begin(), inner.end());
  const DelaunayResult r = delaunay(view(pts));
  expect_valid_delaunay(pts, r);
  EXPECT_EQ(six_volume(pts, r.tets), mpq_class(6 * 64));
}

TEST(Delaunay, CoplanarHullFacetWithManyPoints) {
  // A square pyramid whose base holds a 5x5 grid: a coplanar hull facet.
  std::vector<Point> pts;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) pts.push_back({double(i), double(j), 0.0});
  pts.push_back({2.0, 2.0, 3.0});
  const DelaunayResult r = delaunay(view(pts));
  expect_valid_delaunay(pts, r);
  EXPECT_EQ(six_volume(pts, r.tets), mpq_class(16 * 3 * 2));  // 6 * (16 * 3 / 3)
}

TEST(Delaunay, CollinearSubsets) {
  std::vector<Point> pts = random_points(80, 6, -1, 1);
  for (int i = -10; i <= 10; ++i) pts.push_back({i / 16.0, i / 32.0, -i / 64.0});   // a line
  for (int i = 0; i <= 12; ++i) pts.push_back({-2.0 + i / 4.0, 2.0, 2.0});           // a hull edge line
  pts.push_back({-2.0, -2.0, -2.0});
  pts.push_back({2.0, -2.0, 2.0});
  const DelaunayResult r = delaunay(view(pts));
  expect_valid_delaunay(pts, r);
}

TEST(Delaunay, DuplicatesReportedAndSkipped) {
  std::vector<Point> pts = random_points(100, 7);
  const std::vector<Point> distinct = pts;
  pts.push_back(pts[10]);
  pts.push_back(pts[3]);
  pts.push_back(pts[10]);
  pts.insert(pts.begin(), pts[50]);  // index 0 duplicates what is now index 51
  const DelaunayResult r = delaunay(view(pts));
  using D = std::array<Index, 2>;
  EXPECT_EQ(r.duplicates, (std::vector<D>{{51, 0}, {101, 11}, {102, 4}, {103, 11}}));
  expect_valid_delaunay(pts, r);
  // Same triangulation as without duplicates, up to the index shift.
  std::vector<Tet> shifted = delaunay(view(distinct)).tets;
  for (Tet& t : shifted)
    for (Index& v : t) v = (v == 50) ? 0 : v + 1;
  EXPECT_EQ(canonical(r.tets), canonical(shifted));
}

TEST(Delaunay, NegativeZeroIsADuplicateOfZero) {
  std::vector<Point> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-0.0, 0.0, -0.0}};
  const DelaunayResult r = delaunay(view(pts));
  EXPECT_EQ(r.duplicates, (std::vector<std::array<Index, 2>>{{4, 0}}));
  EXPECT_EQ(r.tets.size(), 1u);
}

template <class F>
ErrorCode error_code_of(F&& f, std::vector<std::vector<Index>>* elements = nullptr) {
  try {
    f();
  } catch (const Error& e) {
    if (elements) *elements = e.elements();
    return e.code();
  }
  ADD_FAILURE() << "no Error thrown";
  return ErrorCode::internal;
}

TEST(Delaunay, DegenerateAndInvalidInputs) {
  std::vector<Point> plane;
  for (int i = 0; i < 30; ++i) plane.push_back({i * 0.25, (i * 7 % 11) * 0.5, 1.5});
  EXPECT_EQ(error_code_of([&] { delaunay(view(plane)); }), ErrorCode::degenerate_input);
  std::vector<Point> tilted;  // coplanar on x + 2y - z = 3, exactly
  for (int i = 0; i < 20; ++i) {
    const double x = i % 5, y = i / 5;
    tilted.push_back({x, y, x + 2 * y - 3});
  }
  EXPECT_EQ(error_code_of([&] { delaunay(view(tilted)); }), ErrorCode::degenerate_input);
  std::vector<Point> line;
  for (int i = 0; i < 10; ++i) line.push_back({1.0 * i, 2.0 * i, 3.0 * i});
  EXPECT_EQ(error_code_of([&] { delaunay(view(line)); }), ErrorCode::degenerate_input);
  std::vector<Point> repeated = {{0, 0, 0}, {1, 1, 1}, {0, 0, 0}, {1, 1, 1}, {1, 1, 1}};
  EXPECT_EQ(error_code_of([&] { delaunay(view(repeated)); }), ErrorCode::degenerate_input);
  std::vector<Point> three = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_EQ(error_code_of([&] { delaunay(view(three)); }), ErrorCode::invalid_argument);
  EXPECT_EQ(error_code_of([&] { delaunay(PointsView{}); }), ErrorCode::invalid_argument);
}

TEST(Delaunay, NonFiniteCoordinatesAreNamed) {
  std::vector<Point> pts = random_points(20, 8);
  pts[7][1] = std::numeric_limits<double>::quiet_NaN();
  pts[13][2] = -std::numeric_limits<double>::infinity();
  std::vector<std::vector<Index>> elements;
  EXPECT_EQ(error_code_of([&] { delaunay(view(pts)); }, &elements), ErrorCode::non_finite);
  EXPECT_EQ(elements, (std::vector<std::vector<Index>>{{7}, {13}}));
}

TEST(Delaunay, TinyAndHugeCoordinatesAreScaledExactly) {
  const auto ref = random_points(300, 11);
  const auto expected = canonical(delaunay(view(ref)).tets);
  for (int shift : {-160, -101, 101, 300}) {
    auto pts = ref;
    for (auto& p : pts)
      for (double& c : p) c = std::ldexp(c, shift);
    EXPECT_EQ(canonical(delaunay(view(pts)).tets), expected) << "shift " << shift;
  }
  // Degenerate input far out of range: a scaled lattice keeps its SoS triangulation.
  auto lattice = grid(4);
  const auto lattice_expected = canonical(delaunay(view(lattice)).tets);
  for (auto& p : lattice)
    for (double& c : p) c = std::ldexp(c, -200);
  EXPECT_EQ(canonical(delaunay(view(lattice)).tets), lattice_expected);
  // A span beyond 2^200 cannot be brought into the exact range.
  auto wide = random_points(10, 12, 1, 2);
  wide[3][1] = 1e-70;
  std::vector<std::vector<Index>> elements;
  EXPECT_EQ(error_code_of([&] { delaunay(view(wide)); }, &elements), ErrorCode::invalid_argument);
  ASSERT_EQ(elements.size(), 2u);
  EXPECT_EQ(elements[0], std::vector<Index>{3});
}

// True when the distinct points span no tet (checked exactly, brute force).
bool all_coplanar(const std::vector<Point>& pts) {
  const Index n = static_cast<Index>(pts.size());
  for (Index a = 0; a < n; ++a)
    for (Index b = a + 1; b < n; ++b)
      for (Index c = b + 1; c < n; ++c)
        for (Index d = c + 1; d < n; ++d)
          if (orient3d(pts[a].data(), pts[b].data(), pts[c].data(), pts[d].data()) != 0)
            return false;
  return true;
}

TEST(Delaunay, RandomDegenerateConfigurationsStress) {
  // Small integer boxes: many duplicates, coplanar and cospherical subsets,
  // points on hull faces and edges; every result is checked exactly.
  std::mt19937 rng(13);
  int built = 0, rejected = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int side = 2 + trial % 4;
    std::uniform_int_distribution<int> coord(0, side - 1);
    std::uniform_int_distribution<int> count(4, 40);
    std::vector<Point> pts(count(rng));
    for (auto& p : pts) p = {double(coord(rng)), double(coord(rng)), double(coord(rng))};
    if (trial % 3 == 1)  // a sheared copy: no axis-aligned structure
      for (auto& p : pts) p = {p[0] + 0.5 * p[1], p[1] - 0.25 * p[2], p[2] + 0.125 * p[0]};
    if (trial % 10 == 0)  // all on the plane z = x - 2y + 1
      for (auto& p : pts) p[2] = p[0] - 2 * p[1] + 1;
    try {
      const DelaunayResult r = delaunay(view(pts), {static_cast<unsigned>(trial)});
      expect_valid_delaunay(pts, r);
      ++built;
    } catch (const Error& e) {
      ASSERT_EQ(e.code(), ErrorCode::degenerate_input) << e.what();
      EXPECT_TRUE(all_coplanar(pts)) << "trial " << trial;
      ++rejected;
    }
    if (HasFatalFailure() || HasFailure()) FAIL() << "trial " << trial;
  }
  EXPECT_GT(built, 100);
  EXPECT_GT(rejected, 0);
}

TEST(Delaunay, HugeCavityLinksThroughTheHashTable) {
  // 400 points near a sphere, then its centre: the centre conflicts with
  // almost every tet, so the cavity boundary has far more vertices than the
  // edge matrix handles and the hash table links the new tets.
  std::mt19937_64 rng(14);
  std::normal_distribution<double> g(0, 1);
  std::vector<Point> pts;
  for (int i = 0; i < 400; ++i) {
    const double x = g(rng), y = g(rng), z = g(rng), r = std::sqrt(x * x + y * y + z * z);
    pts.push_back({x / r, y / r, z / r});
  }
  pts.push_back({0, 0, 0});
  std::vector<Index> order(pts.size());
  for (Index i = 0; i < static_cast<Index>(order.size()); ++i) order[i] = i;
  internal::DelaunayTriangulation t(view(pts), order, true);
  t.build();
  DelaunayResult r;
  r.tets = t.finite_tets();
  expect_valid_delaunay(pts, r);
  EXPECT_EQ(canonical(r.tets), canonical(delaunay(view(pts)).tets));
}

TEST(Delaunay, ExactPathWithoutFiltersGivesTheSameTriangulation) {
  // Used when coordinates are outside the filters' safe range.
  EXPECT_FALSE(internal::filters_are_safe(std::array<double, 3>{1, std::ldexp(1.0, -120), 0}.data(), 3));
  EXPECT_TRUE(internal::filters_are_safe(std::array<double, 3>{1, -1e-20, 0}.data(), 3));
  auto run = [](const std::vector<Point>& pts, const std::vector<Index>& order, bool filters) {
    internal::DelaunayTriangulation t(view(pts), order, filters);
    t.build();
    return canonical(t.finite_tets());
  };
  const auto pts = random_points(300, 9);
  std::vector<Index> order(pts.size());
  for (Index i = 0; i < static_cast<Index>(order.size()); ++i) order[i] = i;
  EXPECT_EQ(run(pts, order, false), run(pts, order, true));
  EXPECT_EQ(run(pts, order, false), canonical(delaunay(view(pts)).tets));
  const auto lattice = grid(4);  // indices 0, 1, 4, 16 span a tet
  std::vector<Index> lattice_order = {0, 1, 4, 16};
  for (Index i = 0; i < 64; ++i)
    if (i != 0 && i != 1 && i != 4 && i != 16) lattice_order.push_back(i);
  EXPECT_EQ(run(lattice, lattice_order, false), canonical(delaunay(view(lattice)).tets));
}

// ---- spatial sort ---------------------------------------------------------

TEST(SpatialSort, HilbertCurveVisitsEveryCellThroughFaceNeighbours) {
  for (int bits = 1; bits <= 4; ++bits) {
    const std::uint32_t side = 1u << bits;
    std::vector<std::array<std::uint32_t, 3>> cell_at(side * side * side, {~0u, ~0u, ~0u});
    for (std::uint32_t x = 0; x < side; ++x)
      for (std::uint32_t y = 0; y < side; ++y)
        for (std::uint32_t z = 0; z < side; ++z) {
          const std::uint64_t h = internal::hilbert_index(x, y, z, bits);
          ASSERT_LT(h, cell_at.size());
          ASSERT_EQ(cell_at[h][0], ~0u) << "index used twice";
          cell_at[h] = {x, y, z};
        }
    for (std::size_t i = 1; i < cell_at.size(); ++i) {
      int dist = 0;
      for (int k = 0; k < 3; ++k)
        dist += std::abs(static_cast<int>(cell_at[i][k]) - static_cast<int>(cell_at[i - 1][k]));
      ASSERT_EQ(dist, 1) << "bits " << bits << " step " << i;
    }
  }
}

TEST(SpatialSort, SortByKeyIsStable) {
  const std::vector<std::uint64_t> keys = {5, 1, 5, 0, 1ULL << 40, 1, 0};
  EXPECT_EQ(internal::sort_by_key(keys), (std::vector<Index>{3, 6, 1, 5, 0, 2, 4}));
}

TEST(SpatialSort, BrioIsAPermutationWithGrowingRounds) {
  std::vector<Index> ordered(5000);
  for (Index i = 0; i < 5000; ++i) ordered[i] = 4999 - i;
  const auto a = internal::brio_order(ordered, 1);
  const auto b = internal::brio_order(ordered, 1);
  const auto c = internal::brio_order(ordered, 2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  auto sorted = a;
  std::sort(sorted.begin(), sorted.end());
  for (Index i = 0; i < 5000; ++i) ASSERT_EQ(sorted[i], i);
  // The last round (about half the points) keeps the given order: the tail of
  // the result is decreasing over a long stretch.
  int decreasing_tail = 0;
  for (std::size_t i = a.size() - 1; i > 0 && a[i - 1] > a[i]; --i) ++decreasing_tail;
  EXPECT_GT(decreasing_tail, 2000);
  EXPECT_LT(decreasing_tail, 3000);
}

// ---- inline filters -------------------------------------------------------

int oracle_insphere(const double* a, const double* b, const double* c, const double* d,
                    const double* e) {
  // Sign of det[(p - e, |p - e|^2)], p = a..d; inside a positive tet when < 0.
  const double* p[4] = {a, b, c, d};
  mpq_class m[4][4];
  for (int r = 0; r < 4; ++r) {
    m[r][3] = 0;
    for (int k = 0; k < 3; ++k) {
      m[r][k] = mpq_class(p[r][k]) - mpq_class(e[k]);
      m[r][3] += m[r][k] * m[r][k];
    }
  }
  auto det3 = [&](int skip_row) {
    int rows[3], n = 0;
    for (int r = 0; r < 4; ++r)
      if (r != skip_row) rows[n++] = r;
    const auto& x = m[rows[0]];
    const auto& y = m[rows[1]];
    const auto& z = m[rows[2]];
    return mpq_class(x[0] * (y[1] * z[2] - y[2] * z[1]) - x[1] * (y[0] * z[2] - y[2] * z[0]) +
                     x[2] * (y[0] * z[1] - y[1] * z[0]));
  };
  mpq_class det = 0;
  for (int r = 0; r < 4; ++r) det += ((r % 2) ? 1 : -1) * m[r][3] * det3(r);
  return -mpq_sgn(det.get_mpq_t());
}

TEST(DelaunayFilters, AgreeWithExactPredicates) {
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked_near = 0, uncertified_generic = 0, uncertified_near = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Point p[5];
    for (auto& q : p) q = {u(rng), u(rng), u(rng)};
    if (trial % 2) {
      // Nearly degenerate: e nearly on the sphere / d nearly on the plane.
      const double t = u(rng), s = u(rng);
      for (int k = 0; k < 3; ++k) p[3][k] = p[0][k] + t * (p[1][k] - p[0][k]) + s * (p[2][k] - p[0][k]);
      p[3][trial % 3] += std::ldexp(u(rng), -50);
      ++checked_near;
    }
    ASSERT_EQ(internal::orient3d_filtered<true>(p[0].data(), p[1].data(), p[2].data(), p[3].data()),
              orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data()));
    if (orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data()) <= 0) std::swap(p[0], p[1]);
    if (orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data()) == 0) continue;
    const int exact = insphere(p[0].data(), p[1].data(), p[2].data(), p[3].data(), p[4].data());
    ASSERT_EQ(exact, oracle_insphere(p[0].data(), p[1].data(), p[2].data(), p[3].data(),
                                     p[4].data()));
    ASSERT_EQ(internal::insphere_sos_filtered<true>(p[0].data(), p[1].data(), p[2].data(),
                                                    p[3].data(), p[4].data(), 0, 1, 2, 3, 4),
              exact);
    // The filter itself: a certified sign is the exact one.
    const int filtered =
        internal::insphere_filter(p[0].data(), p[1].data(), p[2].data(), p[3].data(), p[4].data());
    if (filtered != 0) ASSERT_EQ(filtered, exact);
    if (trial % 2 == 0 && filtered == 0) ++uncertified_generic;
    // Nearly cospherical e: on the circumsphere up to rounding of its construction.
    const double* q[4] = {p[0].data(), p[1].data(), p[2].data(), p[3].data()};
    {
      // A nearly cospherical point: on the circumsphere up to rounding.
      double m[3][3], r[3];
      for (int i = 0; i < 3; ++i) {
        double sq = 0;
        for (int k = 0; k < 3; ++k) {
          m[i][k] = q[i + 1][k] - q[0][k];
          sq += m[i][k] * m[i][k];
        }
        r[i] = sq / 2;
      }
      auto det3 = [](double x[3][3]) {
        return x[0][0] * (x[1][1] * x[2][2] - x[1][2] * x[2][1]) -
               x[0][1] * (x[1][0] * x[2][2] - x[1][2] * x[2][0]) +
               x[0][2] * (x[1][0] * x[2][1] - x[1][1] * x[2][0]);
      };
      const double dm = det3(m);
      double center[3];
      for (int k = 0; k < 3; ++k) {  // Cramer's rule
        double mk[3][3];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) mk[i][j] = j == k ? r[i] : m[i][j];
        center[k] = q[0][k] + det3(mk) / dm;
      }
      const double radius = std::sqrt((center[0] - q[0][0]) * (center[0] - q[0][0]) +
                                      (center[1] - q[0][1]) * (center[1] - q[0][1]) +
                                      (center[2] - q[0][2]) * (center[2] - q[0][2]));
      Point on = {center[0] + radius, center[1], center[2]};
      const int f = internal::insphere_filter(q[0], q[1], q[2], q[3], on.data());
      if (f != 0) ASSERT_EQ(f, insphere(q[0], q[1], q[2], q[3], on.data()));
      else ++uncertified_near;
    }
  }
  EXPECT_GT(checked_near, 0);
  EXPECT_LT(uncertified_generic, 20);  // the filter almost always certifies generic input
  EXPECT_GT(uncertified_near, 1000);   // and defers on nearly degenerate input
  // Exactly cospherical: the filter must defer to the perturbation.
  const double a[3] = {1, 0, 0}, b[3] = {0, 1, 0}, c[3] = {0, 0, 1}, d[3] = {-1, 0, 0},
               e[3] = {0, -1, 0};
  ASSERT_EQ(orient3d(a, b, c, d) == 0, false);
  const double* q[4] = {a, b, c, d};
  if (orient3d(a, b, c, d) < 0) std::swap(q[0], q[1]);
  EXPECT_EQ(internal::insphere_sos_filtered<true>(q[0], q[1], q[2], q[3], e, 0, 1, 2, 3, 4),
            insphere_sos(q[0], q[1], q[2], q[3], e, 0, 1, 2, 3, 4));
}

}  // namespace
}  // namespace lastresort
