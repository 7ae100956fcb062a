// The bad-input catalogue at the C++ API level: for each kind of bad (or
// merely awkward) input and each entry point, the specific ErrorCode and the
// offending elements, or the correct output where the input must work.
// Entries: NaN/inf, huge/tiny coordinates, duplicate points, indices out of
// range, empty inputs, zero-area/duplicate triangles, non-manifold edges, open
// surfaces, inconsistent orientation, self-intersecting/touching surfaces,
// inverted/flat tets, non-conforming meshes, corrupt files, degenerate lattices.
#include <gtest/gtest.h>

#include "expect_error.h"
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <string>

#include "lastresort/analysis.h"
#include "lastresort/cavity_search.h"
#include "lastresort/delaunay.h"
#include "lastresort/errors.h"
#include "lastresort/medit_io.h"
#include "lastresort/predicates.h"
#include "lastresort/quality.h"
#include "lastresort/surface.h"
#include "lastresort/tet_mesh.h"
#include "lastresort/validate.h"
#include "meshcore_fixtures.h"

namespace {

using namespace lastresort;
using Elements = std::vector<std::vector<Index>>;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

using lastresort::testing::expect_error;

// ------------------------------------------------------------------ fixtures

// Unit cube corners, index = x + 2y + 4z.
std::vector<Point> cube_points(double scale = 1.0) {
  std::vector<Point> p;
  for (int i = 0; i < 8; ++i)
    p.push_back({scale * (i & 1), scale * ((i >> 1) & 1), scale * ((i >> 2) & 1)});
  return p;
}

// The cube as 5 positive tets (tet 1 is the only one at corner 0, tet 2 the
// only one at corner 3), and its 12 outward surface triangles.
std::vector<Tet> cube5_tets() { return meshcore_fixtures::cube5().tets; }
std::vector<Tri> cube_surface() { return meshcore_fixtures::cube5().surface; }

// Index of the triangle with these vertices (any order) in s.
std::size_t find_triangle(const std::vector<Tri>& s, Tri t) {
  for (std::size_t f = 0; f < s.size(); ++f)
    if (sorted_face(s[f]) == sorted_face(t)) return f;
  throw std::logic_error("triangle not in surface");
}

// A positive tet and its outward surface.
std::vector<Point> tet_points() { return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}; }
std::vector<Tri> tet_surface(Index a = 0, Index b = 1, Index c = 2, Index d = 3) {
  // Faces of the positive tet (a,b,c,d) by kTetFaces.
  const Tet t{a, b, c, d};
  std::vector<Tri> s;
  for (const auto& f : kTetFaces) s.push_back({t[f[0]], t[f[1]], t[f[2]]});
  return s;
}

std::vector<Point> grid_points(int n, double scale = 1.0) {
  std::vector<Point> p;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) p.push_back({scale * x, scale * y, scale * z});
  return p;
}

std::set<Tet> tet_set(std::vector<Tet> tets) {
  for (Tet& t : tets) std::sort(t.begin(), t.end());
  return {tets.begin(), tets.end()};
}

// Exhaustive check that no point is strictly inside a tet's circumsphere.
void expect_empty_circumspheres(const std::vector<Point>& p, const std::vector<Tet>& tets) {
  for (const Tet& t : tets)
    for (Index i = 0; i < static_cast<Index>(p.size()); ++i) {
      if (std::find(t.begin(), t.end(), i) != t.end()) continue;
      ASSERT_LE(insphere(p[t[0]].data(), p[t[1]].data(), p[t[2]].data(), p[t[3]].data(), p[i].data()), 0)
          << "point " << i << " inside the circumsphere of tet (" << t[0] << "," << t[1] << ","
          << t[2] << "," << t[3] << ")";
    }
}

void expect_valid_delaunay(const std::vector<Point>& p, const DelaunayResult& r) {
  const ValidationReport v = validate(view(p), r.tets, {});
  EXPECT_TRUE(v.valid()) << v.summary();
  std::set<Index> used;
  for (const Tet& t : r.tets) used.insert(t.begin(), t.end());
  EXPECT_EQ(used.size() + r.duplicates.size(), p.size());
  expect_empty_circumspheres(p, r.tets);
  // The tets fill the hull: no point outside any boundary face.
  for (const BoundaryFace& f : boundary_faces(r.tets))
    for (const Point& q : p)
      ASSERT_LE(orient3d(p[f.vertices[0]].data(), p[f.vertices[1]].data(), p[f.vertices[2]].data(),
                         q.data()),
                0);
}

class TempDir {
 public:
  TempDir() {
    std::string templ = ::testing::TempDir() + "lastresort_bad_input.XXXXXX";
    if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = templ;
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  const std::string& path() const { return path_; }
  std::string file(const std::string& name, const std::string& text) const {
    const std::string path = path_ + "/" + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

 private:
  std::string path_;
};

const char* const kMeditTet =
    "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
    "Triangles\n1\n1 2 3 5\nTetrahedra\n1\n1 2 3 4 7\nEnd\n";
const char* const kNodeTet = "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n";
const char* const kEleTet = "1 4 0\n1 1 2 3 4\n";

// ============================================================ NaN / inf

TEST(BadInputNonFinite, DelaunayNamesEveryNonFinitePoint) {
  std::vector<Point> p = cube_points();
  p[2][1] = kNaN;
  p[5][0] = -kInf;
  p[6][2] = kInf;
  const Error e = expect_error([&] { delaunay(view(p)); }, ErrorCode::non_finite);
  EXPECT_EQ(e.element_kind(), ElementKind::vertex);
  EXPECT_EQ(e.elements(), (Elements{{2}, {5}, {6}}));
}

TEST(BadInputNonFinite, ValidateReportsTetsOnNonFinitePoints) {
  std::vector<Point> p = cube_points();
  p[0][0] = kNaN;  // used by tet 1 only
  const ValidationReport r = validate(view(p), cube5_tets(), cube_surface());
  EXPECT_EQ(r.non_positive_tets, (std::vector<Index>{1}));
  EXPECT_FALSE(r.valid());
}

TEST(BadInputNonFinite, CheckSurfaceNamesTheVertices) {
  std::vector<Point> p = cube_points();
  p[7][2] = kInf;
  p[3][0] = kNaN;
  const Error e = expect_error([&] { check_surface(view(p), cube_surface()); }, ErrorCode::non_finite);
  EXPECT_EQ(e.element_kind(), ElementKind::vertex);
  EXPECT_EQ(e.elements(), (Elements{{3}, {7}}));
}

TEST(BadInputNonFinite, QualityIsNaNOnlyForTetsOnNonFinitePoints) {
  std::vector<Point> p = cube_points();
  p[0][1] = kInf;
  const std::vector<double> q = tet_qualities(view(p), cube5_tets());
  ASSERT_EQ(q.size(), 5u);
  for (int t = 0; t < 5; ++t) EXPECT_EQ(std::isnan(q[t]), t == 1) << "tet " << t << ": " << q[t];
  const QualityStats s = quality_stats(view(p), cube5_tets());
  EXPECT_EQ(s.count, 5);
  Index binned = 0;
  for (Index h : s.histogram) binned += h;
  EXPECT_EQ(binned, 5);
}

TEST(BadInputNonFinite, MeditAndTetgenReadersRejectNonFiniteCoordinates) {
  TempDir dir;
  for (const char* bad : {"nan", "inf", "-inf", "1e400"}) {
    std::string text = kMeditTet;
    text.replace(text.find("1 0 0 0\n"), 1, bad);  // vertex 2, line 6
    const Error e = expect_error([&] { read_medit(dir.file("t.mesh", text)); }, ErrorCode::parse_error);
    EXPECT_NE(std::string(e.what()).find("t.mesh:6:"), std::string::npos) << bad << ": " << e.what();

    std::string node = kNodeTet;
    node.replace(node.find("0 1 0\n"), 1, bad);  // point 3, line 4
    dir.file("g.ele", kEleTet);
    const Error g = expect_error([&] { read_tetgen(dir.file("g.node", node)); }, ErrorCode::parse_error);
    EXPECT_NE(std::string(g.what()).find("g.node:4:"), std::string::npos) << bad << ": " << g.what();
  }
}

// ============================================================ huge and tiny coordinates

// Scaling by s changes no exact predicate sign (each is homogeneous in the
// coordinates) as long as k·s is exact and inside the predicates' documented
// range [2^-100, 2^100]: the triangulation must be the same, tet for tet.
TEST(BadInputScale, DelaunayOfScaledLatticeIsTheSameTriangulation) {
  const std::vector<Point> unit = grid_points(3);
  const DelaunayResult reference = delaunay(view(unit));
  for (double s : {5e29, 1e-30, std::ldexp(1.0, 99), std::ldexp(1.0, -100)}) {
    const std::vector<Point> p = grid_points(3, s);
    const DelaunayResult r = delaunay(view(p));
    expect_valid_delaunay(p, r);
    EXPECT_EQ(tet_set(r.tets), tet_set(reference.tets)) << "scale " << s;
  }
}

TEST(BadInputScale, DelaunayOfRandomPointsAtHugeAndTinyScale) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(1.0, 2.0);
  for (double s : {std::ldexp(1.0, 98), std::ldexp(1.0, -99)}) {
    // Power-of-two scale: exact, so the same triangulation as unscaled.
    std::vector<Point> unit(40), p(40);
    for (std::size_t i = 0; i < unit.size(); ++i) {
      for (int k = 0; k < 3; ++k) unit[i][k] = u(rng);
      for (int k = 0; k < 3; ++k) p[i][k] = unit[i][k] * s;
    }
    const DelaunayResult r = delaunay(view(p));
    expect_valid_delaunay(p, r);
    EXPECT_EQ(tet_set(r.tets), tet_set(delaunay(view(unit)).tets)) << "scale " << s;
  }
}

// Outside the predicates' range ([2^-100, 2^100], predicates.h) delaunay()
// scales the input by a power of two (exact: no predicate sign changes) when
// the nonzero magnitudes span at most 2^200, and otherwise refuses it with
// Error(invalid_argument) naming the smallest and the largest point.
TEST(BadInputScale, DelaunayOutsidePredicateRangeIsRightOrRefused) {
  const std::vector<Point> unit = grid_points(2);
  const std::set<Tet> expected = tet_set(delaunay(view(unit)).tets);
  for (int exponent : {700, -700, 101, -101, 1000, -1000}) {
    const std::vector<Point> p = grid_points(2, std::ldexp(1.0, exponent));
    EXPECT_EQ(tet_set(delaunay(view(p)).tets), expected) << "scale 2^" << exponent;
  }
  // Subnormal coordinates.
  std::vector<Point> sub = grid_points(2, std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(tet_set(delaunay(view(sub)).tets), expected);
  // A span of 2^201: refused, naming the points with the smallest and largest magnitude.
  std::vector<Point> wide = grid_points(2);
  wide[3] = {std::ldexp(1.0, 101), 1, 0};
  wide[5] = {1, std::ldexp(1.0, -100), 1};
  const Error e = expect_error([&] { delaunay(view(wide)); }, ErrorCode::invalid_argument);
  EXPECT_EQ(e.element_kind(), ElementKind::vertex);
  EXPECT_EQ(e.elements(), (Elements{{5}, {3}}));
  // Seven points with coordinates from 1e6 to 1.6e200 (span beyond 2^200):
  // before the scaling this gave Error(internal) "point location failed", and
  // another fuzz input an out-of-bounds read (found by tests/fuzz/fuzz_delaunay).
  const std::vector<Point> seven = {{0x1.e848p+20, -0x1.e848p+21, -0x1.0b0791079104bp+665},
                                    {0x1.e848p+19, -0x1.0b079104bb9aep+665, 0x1.e848p+21},
                                    {-0x1.e848p+19, 0x0p+0, -0x1.e848p+20},
                                    {0x1.efe92p+20, -0x1.6e36p+21, 0x0p+0},
                                    {0x1.e848p+21, 0x1.efe92p+20, -0x1.6e36p+21},
                                    {0x0p+0, -0x1.e848p+20, 0x1.e848p+21},
                                    {-0x1.6e36p+21, 0x1.e848p+19, -0x1.e848p+21}};
  expect_error([&] { delaunay(view(seven)); }, ErrorCode::invalid_argument);
}

TEST(BadInputScale, ValidateAndCheckSurfaceAtHugeAndTinyScale) {
  for (double s : {1e30, 1e-30}) {
    const std::vector<Point> p = cube_points(s);
    const ValidationReport v = validate(view(p), cube5_tets(), cube_surface());
    EXPECT_TRUE(v.valid()) << "scale " << s << ": " << v.summary();
    const SurfaceReport r = check_surface(view(p), cube_surface());
    EXPECT_TRUE(r.ok()) << "scale " << s;
  }
  // Crossing tets at both scales: coordinates 0 or in [0.8, 1.26], so that the
  // scaled values stay inside [2^-100, 2^100].
  for (double s : {1e30, 1e-30}) {
    std::vector<Point> p = cube_points(s);
    p.resize(4);
    p[3] = {0, 0, s};  // a corner tet (0,1,2,3) of the cube
    for (const Point& q : std::vector<Point>{{0, 0, 0.9}, {1.2, 0, 1.2}, {0, 1.2, 1.2}, {1.2, 1.2, 0.9}})
      p.push_back({q[0] * s, q[1] * s, q[2] * s});
    std::vector<Tri> surface = tet_surface(0, 1, 2, 3);
    ASSERT_GT(orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data()), 0);
    const bool positive = orient3d(p[4].data(), p[5].data(), p[6].data(), p[7].data()) > 0;
    for (Tri t : positive ? tet_surface(4, 5, 6, 7) : tet_surface(5, 4, 6, 7)) surface.push_back(t);
    const SurfaceReport r = check_surface(view(p), surface);
    EXPECT_TRUE(r.closed() && r.consistently_oriented()) << "scale " << s;
    EXPECT_FALSE(r.intersecting_pairs.empty()) << "scale " << s;
  }
}

// validate, check_surface, orient_tets_positive and tet_quality outside the
// predicates' range [2^-100, 2^100]. Scaling by a power of two changes no exact
// sign, so the right answers are those of the unit cube. Before they rescaled
// their input, check_surface called a clean cube self-intersecting at 2^700,
// validate called every tet flat at 2^-1070 and tet_quality was NaN at 2^±400.
// Expected: right answers, or a specific Error naming the vertices.
TEST(BadInputScale, MeshChecksOutsidePredicateRangeAreRightOrRefused) {
  const std::vector<Tet> tets = cube5_tets();
  std::vector<Tri> crossing = cube_surface();
  crossing.push_back({0, 3, 5});  // through the cube: crosses 6 cube triangles
  const std::vector<double> q1 = tet_qualities(view(cube_points()), tets);
  const std::size_t pairs1 = check_surface(view(cube_points()), crossing).intersecting_pairs.size();
  ASSERT_EQ(pairs1, 6u);
  for (int exponent : {400, 700, -400, -700, -1070}) {
    const std::vector<Point> p = cube_points(std::ldexp(1.0, exponent));
    try {
      EXPECT_TRUE(validate(view(p), tets, cube_surface()).valid()) << "2^" << exponent;
      EXPECT_TRUE(check_surface(view(p), cube_surface()).ok()) << "2^" << exponent;
      EXPECT_EQ(check_surface(view(p), crossing).intersecting_pairs.size(), pairs1) << "2^" << exponent;
      TetMesh m{p, tets, {}};
      std::swap(m.tets[0][0], m.tets[0][1]);
      EXPECT_EQ(orient_tets_positive(m), 1) << "2^" << exponent;
      const std::vector<double> q = tet_qualities(view(p), tets);
      for (std::size_t t = 0; t < q.size(); ++t) EXPECT_NEAR(q[t], q1[t], 1e-9) << "2^" << exponent;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::invalid_argument) << "2^" << exponent << ": " << e.what();
      EXPECT_EQ(e.element_kind(), ElementKind::vertex) << e.what();
    }
  }
  // A file may hold 1e308 (the readers accept every finite double). The tet is
  // positive: det = 5 exactly (subtract row 0 from rows 1, 2). Found by
  // fuzz_medit_io: orient_tets_positive flips it.
  TetMesh m{{{5, 0, 1e308}, {0, 0, 0}, {0, -1, 0}, {0, 0, 1}}, {{0, 1, 2, 3}}, {}};
  try {
    EXPECT_EQ(orient_tets_positive(m), 0);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_argument) << e.what();
  }
}

TEST(BadInputScale, QualityIsScaleInvariant) {
  const std::vector<Point> unit = cube_points();
  const std::vector<double> q1 = tet_qualities(view(unit), cube5_tets());
  for (double s : {1e30, 1e-30}) {
    const std::vector<Point> p = cube_points(s);
    for (QualityMeasure m : {QualityMeasure::volume_ratio, QualityMeasure::radius_ratio,
                             QualityMeasure::mean_ratio, QualityMeasure::min_dihedral}) {
      const std::vector<double> q = tet_qualities(view(p), cube5_tets(), m);
      const std::vector<double> ref = tet_qualities(view(unit), cube5_tets(), m);
      for (int t = 0; t < 5; ++t)
        EXPECT_NEAR(q[t], ref[t], 1e-12) << to_string(m) << " scale " << s << " tet " << t;
    }
  }
  EXPECT_NEAR(q1[0], 1.0, 1e-12);  // the central tet is regular
}

// A needle: three vertices near the origin, the apex at ~9.5e29 (all inside
// the predicates' range; exactly positive). Found by tests/fuzz/fuzz_cavity.
// Today tet_quality depends on the vertex order: with the apex first, every
// measure but min_dihedral is 0, min_dihedral is 2.55 (> 1, impossible) and
// dihedral_angle_range is 180..180; other orders give 3.6e-59 (volume ratio)
// and 0.28, 0.47 or 1.80 (min_dihedral). fill_cavity inherits this (an
// "optimal" fill worse than another, "infeasible" for a one-tet shell).
// Expected: the same value (to rounding) for every even permutation, within
// [0, 1]. DISABLED until quality.cpp computes from well-conditioned differences.
TEST(BadInputScale, QualityOfANeedleIsOrderIndependentAndAtMostOne) {
  const double h = 0x1.7e43c8800759cp+99;
  const std::vector<Point> p = {{h, h, h}, {0x1.0000000000001p+0, -4, 0}, {-0x1.f6p+1, 4, -4},
                                {0x1.8p+1, 0x1.0000000000008p+0, -1}};
  ASSERT_GT(orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data()), 0);
  for (QualityMeasure m : {QualityMeasure::volume_ratio, QualityMeasure::radius_ratio,
                           QualityMeasure::mean_ratio, QualityMeasure::min_dihedral}) {
    // The 12 even permutations keep the orientation.
    std::vector<Tet> orders = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 0, 3, 2}, {1, 2, 0, 3},
                               {1, 3, 2, 0}, {2, 0, 1, 3}, {2, 1, 3, 0}, {2, 3, 0, 1}, {3, 0, 2, 1},
                               {3, 1, 0, 2}, {3, 2, 1, 0}};
    const std::vector<double> q = tet_qualities(view(p), orders, m);
    for (std::size_t k = 0; k < q.size(); ++k) {
      EXPECT_GT(q[k], 0) << to_string(m) << " order " << k;
      EXPECT_LE(q[k], 1) << to_string(m) << " order " << k;
      EXPECT_NEAR(q[k], q[0], 1e-6 * std::fabs(q[0]) + 1e-300) << to_string(m) << " order " << k;
    }
  }
}

TEST(BadInputScale, FilesRoundTripHugeAndTinyCoordinatesExactly) {
  TempDir dir;
  TetMeshFile f;
  f.mesh.points = {{1e30, -1e-30, 0}, {std::ldexp(1.0, 100), std::ldexp(1.0, -100), 1.0 / 3},
                   {std::numeric_limits<double>::denorm_min(), 1e300, -0.0}, {0, 0, 1}};
  f.mesh.tets = {{0, 1, 2, 3}};
  const std::string mesh = dir.file("big.mesh", "");
  write_medit(mesh, f);
  EXPECT_EQ(read_medit(mesh).mesh.points, f.mesh.points);
  const std::string node = dir.file("big.node", "");
  write_tetgen(node, f);
  EXPECT_EQ(read_tetgen(node).mesh.points, f.mesh.points);
}

// ============================================================ duplicate points

TEST(BadInputDuplicates, DelaunayListsDuplicatesAndSkipsThem) {
  std::vector<Point> p = cube_points();
  p.push_back(p[3]);  // 8 repeats 3
  p.push_back(p[0]);  // 9 repeats 0
  p.push_back(p[3]);  // 10 repeats 3
  const DelaunayResult r = delaunay(view(p));
  EXPECT_EQ(r.duplicates, (std::vector<std::array<Index, 2>>{{8, 3}, {9, 0}, {10, 3}}));
  for (const Tet& t : r.tets)
    for (Index v : t) EXPECT_LT(v, 8);
  expect_valid_delaunay(p, r);
}

TEST(BadInputDuplicates, DelaunayOfFourDistinctPointsRepeatedIsOneTet) {
  std::vector<Point> p;
  for (int k = 0; k < 5; ++k)
    for (const Point& q : tet_points()) p.push_back(q);
  const DelaunayResult r = delaunay(view(p));
  ASSERT_EQ(r.tets.size(), 1u);
  EXPECT_EQ(tet_set(r.tets), (std::set<Tet>{{0, 1, 2, 3}}));
  EXPECT_EQ(r.duplicates.size(), 16u);
}

TEST(BadInputDuplicates, DelaunayOfThreeDistinctPointsIsDegenerate) {
  const std::vector<Point> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 0}};
  expect_error([&] { delaunay(view(p)); }, ErrorCode::degenerate_input);
}

TEST(BadInputDuplicates, SurfaceWithCoincidentVerticesTouches) {
  // Two tets whose apexes are distinct vertices at the same position: their
  // surfaces touch there, which check_surface must report.
  std::vector<Point> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.25, 0.25, 1},
                          {0, 0, 2}, {1, 0, 2}, {0, 1, 2}, {0.25, 0.25, 1}};
  std::vector<Tri> s = tet_surface(0, 1, 2, 3);
  for (Tri t : tet_surface(4, 6, 5, 7)) s.push_back(t);  // (4,6,5,7) is positive: apex below
  ASSERT_GT(orient3d(p[4].data(), p[6].data(), p[5].data(), p[7].data()), 0);
  const SurfaceReport r = check_surface(view(p), s);
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.consistently_oriented());
  EXPECT_FALSE(r.intersecting_pairs.empty());
  for (const auto& pair : r.intersecting_pairs) {
    EXPECT_LT(pair[0], 4);  // one triangle from each tet
    EXPECT_GE(pair[1], 4);
  }
}

TEST(BadInputDuplicates, ValidateFlagsTetWithCoincidentVertices) {
  std::vector<Point> p = tet_points();
  p.push_back(p[3]);
  const ValidationReport r = validate(view(p), {{0, 1, 2, 3}, {0, 2, 1, 4}}, {});
  EXPECT_EQ(r.non_positive_tets, (std::vector<Index>{1}));
}

// ============================================================ indices out of range

TEST(BadInputIndices, ValidateNamesOutOfRangeTetsAndSurfaceTriangles) {
  const std::vector<Point> p = cube_points();
  std::vector<Tet> tets = cube5_tets();
  tets.push_back({0, 1, 2, 8});
  tets.push_back({-1, 1, 2, 3});
  const ValidationReport r = validate(view(p), tets, {});
  EXPECT_EQ(r.out_of_range_tets, (std::vector<Index>{5, 6}));

  std::vector<Tri> surface = cube_surface();
  surface[4] = {0, 1, 99};
  surface[9] = {-3, 1, 2};
  const Error e = expect_error([&] { validate(view(p), cube5_tets(), surface); },
                               ErrorCode::invalid_argument);
  EXPECT_EQ(e.element_kind(), ElementKind::face);
  EXPECT_EQ(e.elements(), (Elements{{4}, {9}}));
}

TEST(BadInputIndices, ValidateRejectsMaterialsOfTheWrongSize) {
  const std::vector<Point> p = cube_points();
  expect_error([&] { validate(view(p), cube5_tets(), cube_surface(), {1, 2}); },
               ErrorCode::invalid_argument);
}

TEST(BadInputIndices, CheckSurfaceListsOutOfRangeTriangles) {
  const std::vector<Point> p = cube_points();
  std::vector<Tri> s = cube_surface();
  s.push_back({0, 1, 8});
  s.push_back({std::numeric_limits<Index>::min(), 1, 2});
  const SurfaceReport r = check_surface(view(p), s);
  EXPECT_EQ(r.out_of_range_triangles, (std::vector<Index>{12, 13}));
  EXPECT_FALSE(r.ok());
}

TEST(BadInputIndices, MissingFacesAndEdges) {
  // Negative tet indices are refused, naming the tet.
  const Error e = expect_error([] { missing_faces({{0, 1, 2, 3}, {0, 1, -2, 3}}, {}); },
                               ErrorCode::invalid_argument);
  EXPECT_EQ(e.elements(), (Elements{{1}}));
  expect_error([] { missing_edges({{0, 1, 2, -1}}, {}); }, ErrorCode::invalid_argument);
  // Surface triangles over vertices no tet has are simply missing.
  const std::vector<Tri> surface = {{0, 1, 2}, {0, 1, 1000000}, {2, 3, 1}};
  EXPECT_EQ(missing_faces({{0, 1, 2, 3}}, surface), (std::vector<Index>{1}));
  EXPECT_EQ(missing_edges({{0, 1, 2, 3}}, surface), (std::vector<Edge>{{0, 1000000}, {1, 1000000}}));
  // Huge but valid vertex ids far apart (a local patch of a big mesh).
  const Index big = std::numeric_limits<Index>::max() - 1;
  EXPECT_EQ(missing_faces({{0, 5, big, 7}}, {{0, 5, big}, {0, 5, 6}}), (std::vector<Index>{1}));
}

TEST(BadInputIndices, MissingFacesWithNegativeSurfaceIndexIsMissing) {
  EXPECT_EQ(missing_faces({{0, 1, 2, 3}}, {{0, 1, 2}, {-1, 1, 2}, {0, -5, 3}}),
            (std::vector<Index>{1, 2}));
  EXPECT_EQ(missing_edges({{0, 1, 2, 3}}, {{-1, 1, 2}}), (std::vector<Edge>{{-1, 1}, {-1, 2}}));
}

TEST(BadInputIndices, QualityNamesTheTet) {
  const std::vector<Point> p = cube_points();
  std::vector<Tet> tets = cube5_tets();
  tets[3][2] = 8;
  Error e = expect_error([&] { tet_qualities(view(p), tets); }, ErrorCode::invalid_argument);
  EXPECT_EQ(e.element_kind(), ElementKind::tet);
  EXPECT_EQ(e.elements(), (Elements{{3}}));
  e = expect_error([&] { quality_stats(view(p), tets); }, ErrorCode::invalid_argument);
  EXPECT_EQ(e.elements(), (Elements{{3}}));
  expect_error([&] { quality_stats(view(p), cube5_tets(), QualityMeasure::volume_ratio, 0.0, 0); },
               ErrorCode::invalid_argument);
}

TEST(BadInputIndices, TopologyFunctionsNameTheTet) {
  std::vector<Tet> tets = cube5_tets();
  tets[2][0] = -7;
  for (const auto& f : std::vector<std::function<void()>>{
           [&] { face_adjacency(tets); }, [&] { boundary_faces(tets); }, [&] { all_faces(tets); },
           [&] { all_edges(tets); }, [&] { vertex_tets(tets, 8); }}) {
    const Error e = expect_error(f, ErrorCode::invalid_argument);
    EXPECT_EQ(e.elements(), (Elements{{2}}));
  }
  tets[2][0] = 8;
  const Error e = expect_error([&] { vertex_tets(tets, 8); }, ErrorCode::invalid_argument);
  EXPECT_EQ(e.elements(), (Elements{{2}}));
  const ConformityReport c = check_conformity(tets, 8);
  EXPECT_EQ(c.out_of_range_tets, (std::vector<Index>{2}));
  expect_error([&] { vertex_tets(cube5_tets(), -1); }, ErrorCode::invalid_argument);
}

TEST(BadInputIndices, OrientTetsPositiveNamesOutOfRangeTets) {
  TetMesh m{cube_points(), cube5_tets(), {}};
  m.tets[4][1] = 9;
  const auto before = m.tets;
  const Error e = expect_error([&] { orient_tets_positive(m); }, ErrorCode::invalid_mesh);
  EXPECT_EQ(e.elements(), (Elements{{4}}));
  EXPECT_EQ(m.tets, before);
}

TEST(BadInputIndices, FileReadersNameTheLine) {
  TempDir dir;
  struct Case {
    const char* from;
    const char* to;
    const char* line;
  };
  // Medit is 1-based: 0 and 5 are out of range for 4 vertices.
  for (const Case& c : {Case{"1 2 3 4 7", "0 2 3 4 7", "t.mesh:14:"}, Case{"1 2 3 4 7", "1 2 3 5 7", "t.mesh:14:"},
                        Case{"1 2 3 5", "1 2 9 5", "t.mesh:11:"},
                        Case{"1 2 3 4 7", "1 2 3 99999999999 7", "t.mesh:14:"},
                        // LLONG_MIN: once a signed overflow (UB) in medit_io.cpp, found by fuzz_medit_io.
                        Case{"1 2 3 4 7", "1 2 3 -9223372036854775808 7", "t.mesh:14:"}}) {
    std::string text = kMeditTet;
    text.replace(text.find(c.from), std::strlen(c.from), c.to);
    const Error e = expect_error([&] { read_medit(dir.file("t.mesh", text)); }, ErrorCode::parse_error);
    EXPECT_NE(std::string(e.what()).find(c.line), std::string::npos) << c.to << ": " << e.what();
  }
  // TetGen numbered from 1: vertex 5 and 0 are out of range.
  dir.file("g.node", kNodeTet);
  for (const char* ele : {"1 4 0\n1 1 2 3 5\n", "1 4 0\n1 0 2 3 4\n", "1 4 0\n1 1 2 3 -9223372036854775808\n"}) {
    const Error e = expect_error([&] { read_tetgen(dir.file("g.ele", ele)); }, ErrorCode::parse_error);
    EXPECT_NE(std::string(e.what()).find("g.ele:2:"), std::string::npos) << e.what();
  }
}

// ============================================================ empty inputs

TEST(BadInputEmpty, DelaunayNeedsFourPoints) {
  for (std::size_t n : {0u, 1u, 3u}) {
    const std::vector<Point> all = tet_points();
    const std::vector<Point> p(all.begin(), all.begin() + n);
    expect_error([&] { delaunay(view(p)); }, ErrorCode::invalid_argument);
  }
  expect_error([] { delaunay(PointsView{nullptr, 4}); }, ErrorCode::invalid_argument);
  expect_error([] { delaunay(PointsView{nullptr, -3}); }, ErrorCode::invalid_argument);
}

TEST(BadInputEmpty, EmptyMeshesAndSurfaces) {
  const std::vector<Point> p = cube_points();
  EXPECT_TRUE(validate(view(p), {}, {}).valid());
  EXPECT_TRUE(validate(PointsView{}, {}, {}).valid());
  const ValidationReport r = validate(view(p), {}, cube_surface());
  EXPECT_EQ(r.missing_surface_faces.size(), 12u);
  EXPECT_EQ(r.missing_vertices, (std::vector<Index>{0, 1, 2, 3, 4, 5, 6, 7}));
  expect_error([] { validate(PointsView{nullptr, 5}, {}, {}); }, ErrorCode::invalid_argument);

  EXPECT_TRUE(check_surface(view(p), {}).ok());
  EXPECT_TRUE(check_surface(PointsView{}, {}).ok());
  EXPECT_TRUE(missing_faces({}, {}).empty());
  EXPECT_EQ(missing_faces({}, {{0, 1, 2}}), (std::vector<Index>{0}));
  EXPECT_TRUE(missing_edges({}, {}).empty());
  EXPECT_TRUE(tet_qualities(view(p), {}).empty());
  const QualityStats s = quality_stats(PointsView{}, {});
  EXPECT_EQ(s.count, 0);
  EXPECT_TRUE(face_adjacency({}).empty());
  EXPECT_TRUE(boundary_faces({}).empty());
  EXPECT_TRUE(check_conformity({}, 0).ok());
  TetMesh m;
  EXPECT_EQ(orient_tets_positive(m), 0);
}

TEST(BadInputEmpty, EmptyAndNearlyEmptyFiles) {
  TempDir dir;
  for (const char* text : {"", "   \n# only a comment\n", "MeshVersionFormatted", "MeshVersionFormatted 2\n",
                           "MeshVersionFormatted 2\nDimension 3\nEnd\n"}) {
    const std::string path = dir.file("e.mesh", text);
    const Error e = expect_error([&] { read_medit(path); }, ErrorCode::parse_error);
    EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
  }
  // No tets is a valid (empty) mesh.
  const TetMeshFile f = read_medit(dir.file("v.mesh", "MeshVersionFormatted 2\nVertices\n0\nEnd\n"));
  EXPECT_TRUE(f.mesh.points.empty());
  EXPECT_TRUE(f.mesh.tets.empty());
  dir.file("z.node", "0 3 0 0\n");
  const TetMeshFile g = read_tetgen(dir.file("z.ele", "0 4 0\n"));
  EXPECT_TRUE(g.mesh.points.empty() && g.mesh.tets.empty());
  dir.file("y.node", "");
  expect_error([&] { read_tetgen(dir.file("y.ele", "0 4 0\n")); }, ErrorCode::parse_error);
  expect_error([&] { read_tetgen(dir.path() + "/nonexistent_base"); }, ErrorCode::io_error);
}

// ============================================================ zero-area and duplicate triangles

TEST(BadInputTriangles, ZeroAreaAndRepeatedVertexTriangles) {
  std::vector<Point> p = cube_points();
  p.push_back({0.5, 0, 0});  // 8: on edge 0-1
  std::vector<Tri> s = cube_surface();
  s.push_back({0, 8, 1});  // collinear
  s.push_back({0, 1, 0});  // repeated vertex
  s.push_back({3, 3, 3});
  const SurfaceReport r = check_surface(view(p), s);
  EXPECT_EQ(r.degenerate_triangles, (std::vector<Index>{12, 13, 14}));
  EXPECT_FALSE(r.ok());
}

TEST(BadInputTriangles, DuplicateTrianglesInEitherOrientation) {
  const std::vector<Point> p = cube_points();
  std::vector<Tri> s = cube_surface();
  s.push_back(s[3]);                         // 12: same triple, same order
  s.push_back({s[5][1], s[5][0], s[5][2]});  // 13: same triple, flipped
  s.push_back({s[5][2], s[5][1], s[5][0]});  // 14: flipped another way
  const SurfaceReport r = check_surface(view(p), s);
  EXPECT_EQ(r.duplicate_triangles, (std::vector<Index>{12, 13, 14}));
  // The duplicates take no part in edge topology: the cube stays closed.
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.edge_manifold());
  EXPECT_TRUE(r.intersecting_pairs.empty());
}

// ============================================================ non-manifold edges

TEST(BadInputNonManifold, TwoTetSurfacesSharingAnEdge) {
  // Tets (0,1,2,3) and (0,1,4,5) meet only in the edge 0-1: it is in four triangles.
  const std::vector<Point> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.4, 1},
                                {0.2, -1, 0}, {0.4, -0.3, -1}};
  ASSERT_GT(orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data()), 0);
  const Tet second = orient3d(p[0].data(), p[1].data(), p[4].data(), p[5].data()) > 0 ? Tet{0, 1, 4, 5}
                                                                                       : Tet{1, 0, 4, 5};
  std::vector<Tri> s = tet_surface(0, 1, 2, 3);
  for (Tri t : tet_surface(second[0], second[1], second[2], second[3])) s.push_back(t);
  const SurfaceReport r = check_surface(view(p), s);
  EXPECT_EQ(r.non_manifold_edges, (std::vector<Edge>{{0, 1}}));
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.intersecting_pairs.empty()) << r.intersecting_pairs.size();
  SurfaceCheckOptions interfaces;
  interfaces.allow_interfaces = true;
  EXPECT_TRUE(check_surface(view(p), s, interfaces).non_manifold_edges.empty());
}

TEST(BadInputNonManifold, FinEdgeInThreeTriangles) {
  const std::vector<Point> p = cube_points();
  std::vector<Tri> s = cube_surface();
  s.push_back({0, 3, 1});  // a fin in the bottom plane: edges 0-1 and 1-3 now in three triangles
  const SurfaceReport r = check_surface(view(p), s);
  EXPECT_EQ(r.non_manifold_edges, (std::vector<Edge>{{0, 1}, {1, 3}}));
  EXPECT_EQ(r.border_edges, (std::vector<Edge>{{0, 3}}));
}

// ============================================================ open surfaces

TEST(BadInputOpen, MissingTrianglesLeaveBorderEdges) {
  const std::vector<Point> p = cube_points();
  std::vector<Tri> s = cube_surface();
  s.erase(s.begin() + find_triangle(s, {1, 2, 3}));
  const SurfaceReport r = check_surface(view(p), s);
  EXPECT_EQ(r.border_edges, (std::vector<Edge>{{1, 2}, {1, 3}, {2, 3}}));
  EXPECT_FALSE(r.closed());
  // validate against an open surface: the triangle's tet faces are extra boundary.
  const ValidationReport v = validate(view(p), cube5_tets(), s);
  EXPECT_EQ(v.extra_boundary_faces.size(), 1u);
  EXPECT_EQ(sorted_face(v.extra_boundary_faces.at(0)), (Tri{1, 2, 3}));
}

TEST(BadInputOpen, SingleTriangle) {
  const std::vector<Point> p = tet_points();
  const SurfaceReport r = check_surface(view(p), {{0, 1, 2}});
  EXPECT_EQ(r.border_edges, (std::vector<Edge>{{0, 1}, {0, 2}, {1, 2}}));
}

// ============================================================ inconsistent orientation

TEST(BadInputOrientation, OneFlippedTriangle) {
  const std::vector<Point> p = cube_points();
  std::vector<Tri> s = cube_surface();
  const std::size_t f = find_triangle(s, {2, 6, 7});
  std::swap(s[f][0], s[f][1]);
  const SurfaceReport r = check_surface(view(p), s);
  EXPECT_EQ(r.misoriented_edges, (std::vector<Edge>{{2, 6}, {2, 7}, {6, 7}}));
  EXPECT_TRUE(r.closed());
  const ValidationReport v = validate(view(p), cube5_tets(), s);
  EXPECT_EQ(v.flipped_boundary_faces.size(), 1u);
  EXPECT_TRUE(v.missing_surface_faces.empty());
}

TEST(BadInputOrientation, WhollyInvertedSurfaceIsConsistentButFlippedInValidate) {
  const std::vector<Point> p = cube_points();
  std::vector<Tri> s = cube_surface();
  for (Tri& t : s) std::swap(t[0], t[1]);
  EXPECT_TRUE(check_surface(view(p), s).ok());  // consistent, just inward
  EXPECT_EQ(validate(view(p), cube5_tets(), s).flipped_boundary_faces.size(), 12u);
}

// ============================================================ self-intersecting and touching surfaces

TEST(BadInputIntersection, CrossingTetSurfaces) {
  std::vector<Point> p = tet_points();
  for (const Point& q : tet_points()) p.push_back({q[0] + 0.2, q[1] + 0.2, q[2] + 0.2});
  std::vector<Tri> s = tet_surface(0, 1, 2, 3);
  for (Tri t : tet_surface(4, 5, 6, 7)) s.push_back(t);
  const SurfaceReport r = check_surface(view(p), s);
  EXPECT_TRUE(r.closed() && r.edge_manifold() && r.consistently_oriented());
  ASSERT_FALSE(r.intersecting_pairs.empty());
  for (const auto& pair : r.intersecting_pairs) {
    EXPECT_LT(pair[0], 4);
    EXPECT_GE(pair[1], 4);
  }
}

TEST(BadInputIntersection, VertexTouchingAFace) {
  // The second tet's lowest vertex lies exactly on the first tet's slanted face.
  std::vector<Point> p = tet_points();
  const double third = 1.0 / 4;  // (1/4,1/4,1/2): x+y+z = 1, on face (1,2,3)
  p.push_back({third, third, 0.5});
  p.push_back({2, 1, 1});
  p.push_back({1, 2, 1});
  p.push_back({1, 1, 2});
  const Tet second = orient3d(p[4].data(), p[5].data(), p[6].data(), p[7].data()) > 0 ? Tet{4, 5, 6, 7}
                                                                                       : Tet{5, 4, 6, 7};
  std::vector<Tri> s = tet_surface(0, 1, 2, 3);
  for (Tri t : tet_surface(second[0], second[1], second[2], second[3])) s.push_back(t);
  const SurfaceReport r = check_surface(view(p), s);
  ASSERT_FALSE(r.intersecting_pairs.empty());
  // The first tet's face (1,2,3) is kTetFaces[0] → triangle 0.
  EXPECT_EQ(r.intersecting_pairs.front()[0], 0);
  SurfaceCheckOptions topology_only;
  topology_only.self_intersections = false;
  EXPECT_TRUE(check_surface(view(p), s, topology_only).ok());
}

TEST(BadInputIntersection, FoldedNeighboursOverlap) {
  // Two triangles sharing edge 0-1 folded flat onto each other.
  const std::vector<Point> p = {{0, 0, 0}, {1, 0, 0}, {0.3, 1, 0}, {0.6, 0.5, 0}};
  const SurfaceReport r = check_surface(view(p), {{0, 1, 2}, {1, 0, 3}});
  EXPECT_EQ(r.intersecting_pairs, (std::vector<std::array<Index, 2>>{{0, 1}}));
}

// ============================================================ inverted and zero-volume tets

TEST(BadInputTets, InvertedAndFlatTets) {
  std::vector<Point> p = cube_points();
  p.push_back({0.5, 0.5, 0});  // 8: on the bottom face
  std::vector<Tet> tets = cube5_tets();
  std::swap(tets[2][0], tets[2][1]);  // inverted
  tets.push_back({0, 1, 2, 8});       // flat (coplanar)
  tets.push_back({0, 1, 1, 2});       // repeated vertex
  const ValidationReport r = validate(view(p), tets, {});
  EXPECT_EQ(r.non_positive_tets, (std::vector<Index>{2, 5, 6}));

  const std::vector<double> q = tet_qualities(view(p), tets);
  EXPECT_LT(q[2], 0);
  EXPECT_EQ(q[5], 0);
  EXPECT_EQ(q[6], 0);
  EXPECT_EQ(quality_stats(view(p), tets, QualityMeasure::volume_ratio, 0.0).below_threshold, 3);

  // orient_tets_positive fixes the inverted tet, refuses the flat ones (naming them).
  TetMesh fixable{p, {tets.begin(), tets.begin() + 5}, {}};
  EXPECT_EQ(orient_tets_positive(fixable), 1);
  EXPECT_TRUE(validate(view(p), fixable.tets, {}).valid());
  TetMesh flat{p, tets, {}};
  const Error e = expect_error([&] { orient_tets_positive(flat); }, ErrorCode::invalid_mesh);
  EXPECT_EQ(e.element_kind(), ElementKind::tet);
  EXPECT_EQ(e.elements(), (Elements{{5}, {6}}));
  EXPECT_EQ(flat.tets, tets);

  // Topology functions refuse repeated vertices, naming the tet.
  const Error t = expect_error([&] { face_adjacency(tets); }, ErrorCode::invalid_mesh);
  EXPECT_EQ(t.elements(), (Elements{{6}}));
  EXPECT_EQ(check_conformity(tets, 9).repeated_vertex_tets, (std::vector<Index>{6}));
}

TEST(BadInputTets, NearlyFlatTetIsStillPositive) {
  // A sliver whose volume is far below double rounding of its coordinates'
  // products: exact predicates still see it as positive.
  std::vector<Point> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0.5, std::ldexp(1.0, -90)}};
  const ValidationReport r = validate(view(p), {{0, 1, 2, 3}}, {});
  EXPECT_TRUE(r.valid()) << r.summary();
  EXPECT_GT(tet_quality(p[0].data(), p[1].data(), p[2].data(), p[3].data()), 0);
  p[3][2] = -p[3][2];
  EXPECT_EQ(validate(view(p), {{0, 1, 2, 3}}, {}).non_positive_tets, (std::vector<Index>{0}));
}

// ============================================================ non-conforming tet meshes

TEST(BadInputConformity, FaceInThreeTets) {
  std::vector<Point> p = tet_points();
  p.push_back({0.2, 0.2, -1});   // 4: below face (0,1,2)
  p.push_back({0.1, 0.1, 2});    // 5: above, overlapping tet 0
  const std::vector<Tet> tets = {{0, 1, 2, 3}, {0, 2, 1, 4}, {0, 1, 2, 5}};
  const ValidationReport r = validate(view(p), tets, {});
  EXPECT_EQ(r.overshared_faces, (std::vector<Tri>{{0, 1, 2}}));
  const ConformityReport c = check_conformity(tets, 6);
  EXPECT_EQ(c.overshared_faces, (std::vector<Tri>{{0, 1, 2}}));
  const Error e = expect_error([&] { face_adjacency(tets); }, ErrorCode::invalid_mesh);
  EXPECT_EQ(e.element_kind(), ElementKind::tet);
  EXPECT_EQ(e.elements(), (Elements{{0}, {1}, {2}}));
}

TEST(BadInputConformity, FaceSharedWithTheSameOrientation) {
  std::vector<Point> p = tet_points();
  p.push_back({0.2, 0.2, 2});  // 4: same side of (0,1,2) as 3: tets overlap
  const std::vector<Tet> tets = {{0, 1, 2, 3}, {0, 1, 2, 4}};
  const ValidationReport r = validate(view(p), tets, {});
  EXPECT_EQ(r.misoriented_faces, (std::vector<Tri>{{0, 1, 2}}));
  EXPECT_EQ(check_conformity(tets, 5).misoriented_faces, (std::vector<Tri>{{0, 1, 2}}));
  const Error e = expect_error([&] { face_adjacency(tets); }, ErrorCode::invalid_mesh);
  EXPECT_EQ(e.elements(), (Elements{{0}, {1}}));
}

// ============================================================ truncated and corrupt files

// Every prefix of a valid file either reads (a prefix that is itself a valid
// file) or throws parse_error naming the file; never anything else.
TEST(BadInputFiles, EveryTruncationOfAMeditFile) {
  TempDir dir;
  const std::string full = kMeditTet;
  int read_ok = 0;
  for (std::size_t n = 0; n < full.size(); ++n) {
    const std::string path = dir.file("cut.mesh", full.substr(0, n));
    try {
      const TetMeshFile f = read_medit(path);
      ++read_ok;
      for (const Tet& t : f.mesh.tets)
        for (Index v : t) EXPECT_LT(v, static_cast<Index>(f.mesh.points.size()));
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::parse_error) << n << ": " << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
    }
  }
  // Only cuts inside or after the final "End" (no End is allowed) and the cut
  // right after the last tet's reference can read.
  EXPECT_GE(read_ok, 1);
  EXPECT_LE(read_ok, 8);
}

TEST(BadInputFiles, EveryTruncationOfTetgenFiles) {
  TempDir dir;
  for (int which = 0; which < 2; ++which) {
    const std::string full = which == 0 ? kNodeTet : kEleTet;
    for (std::size_t n = 0; n < full.size(); ++n) {
      dir.file("cut.node", which == 0 ? full.substr(0, n) : std::string(kNodeTet));
      dir.file("cut.ele", which == 1 ? full.substr(0, n) : std::string(kEleTet));
      try {
        const TetMeshFile f = read_tetgen(dir.path() + "/cut");
        for (const Tet& t : f.mesh.tets)
          for (Index v : t) EXPECT_LT(v, static_cast<Index>(f.mesh.points.size()));
      } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::parse_error) << which << " cut at " << n << ": " << e.what();
      }
    }
  }
}

TEST(BadInputFiles, CorruptTokensNameFileAndLine) {
  TempDir dir;
  struct Case {
    const char* from;
    const char* to;
    const char* where;
  };
  for (const Case& c : {Case{"Vertices\n4", "Vertices\n-4", "t.mesh:4:"},
                        Case{"Vertices\n4", "Vertices\n5", "t.mesh:"},   // a vertex short
                        Case{"Vertices\n4", "Vertices\nfour", "t.mesh:4:"},
                        Case{"0 1 0 0", "0 1 0x1 0", "t.mesh:7:"},
                        Case{"0 1 0 0", "0 1 0 0.5", "t.mesh:7:"},  // reference not an integer
                        Case{"Tetrahedra\n1", "Tetrahedra\n2147483648", "t.mesh:13:"},
                        Case{"Tetrahedra\n1", "Tetrahedra\n1000000000", "t.mesh:"},  // huge count, short file
                        Case{"Dimension 3", "Dimension 2", "t.mesh:2:"},
                        Case{"MeshVersionFormatted 2", "MeshVersionFormatted 9", "t.mesh:1:"},
                        Case{"Triangles", "Trianglez", "t.mesh:9:"},
                        Case{"\nEnd", "\nVertices\n0\nEnd", "t.mesh:15:"}}) {
    std::string text = kMeditTet;
    const std::size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, std::strlen(c.from), c.to);
    const Error e = expect_error([&] { read_medit(dir.file("t.mesh", text)); }, ErrorCode::parse_error);
    EXPECT_NE(std::string(e.what()).find(c.where), std::string::npos) << c.to << ": " << e.what();
  }
  for (const Case& c : {Case{"4 3 0 0", "4 2 0 0", "g.node:1:"}, Case{"4 3 0 0", "4 3 0 2", "g.node:1:"},
                        Case{"3 0 1 0", "5 0 1 0", "g.node:4:"}, Case{"4 0 0 1\n", "4 0 0 1\n5 0 0 0\n", "g.node:6:"},
                        Case{"1 0 0 0", "2 0 0 0", "g.node:2:"}}) {
    std::string node = kNodeTet;
    node.replace(node.find(c.from), std::strlen(c.from), c.to);
    dir.file("g.ele", kEleTet);
    const Error e = expect_error([&] { read_tetgen(dir.file("g.node", node)); }, ErrorCode::parse_error);
    EXPECT_NE(std::string(e.what()).find(c.where), std::string::npos) << c.to << ": " << e.what();
  }
  for (const Case& c : {Case{"1 4 0", "1 5 0", "g.ele:1:"}, Case{"1 4 0", "1 4 1", "g.ele:"},
                        Case{"1 1 2 3 4", "2 1 2 3 4", "g.ele:2:"}, Case{"1 1 2 3 4", "1 1 2 3 4 x", "g.ele:2:"}}) {
    std::string ele = kEleTet;
    ele.replace(ele.find(c.from), std::strlen(c.from), c.to);
    dir.file("g.node", kNodeTet);
    const Error e = expect_error([&] { read_tetgen(dir.file("g.ele", ele)); }, ErrorCode::parse_error);
    EXPECT_NE(std::string(e.what()).find(c.where), std::string::npos) << c.to << ": " << e.what();
  }
  // A non-integer region attribute.
  dir.file("g.node", kNodeTet);
  expect_error([&] { read_tetgen(dir.file("g.ele", "1 4 1\n1 1 2 3 4 2.5\n")); }, ErrorCode::parse_error);
  // Binary garbage.
  std::string garbage;
  for (int i = 0; i < 256; ++i) garbage += static_cast<char>(i);
  expect_error([&] { read_medit(dir.file("bin.mesh", garbage)); }, ErrorCode::parse_error);
  expect_error([&] { read_tet_mesh_file(dir.file("t.obj", kMeditTet)); }, ErrorCode::invalid_argument);
}

// ============================================================ degenerate lattices that must work

TEST(BadInputLattices, CoplanarAndCosphericalLatticesTriangulate) {
  // 4×4×4 grid: every cube is cospherical, every face plane holds many points.
  const std::vector<Point> grid = grid_points(4);
  expect_valid_delaunay(grid, delaunay(view(grid)));
  // All integer points on the sphere of radius 5 plus its centre: heavily cospherical.
  std::vector<Point> sphere = {{0, 0, 0}};
  for (int x = -5; x <= 5; ++x)
    for (int y = -5; y <= 5; ++y)
      for (int z = -5; z <= 5; ++z)
        if (x * x + y * y + z * z == 25) sphere.push_back({double(x), double(y), double(z)});
  ASSERT_GT(sphere.size(), 30u);
  expect_valid_delaunay(sphere, delaunay(view(sphere)));
  // A flat square lattice plus one apex: all tets share the apex.
  std::vector<Point> pyramid;
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y) pyramid.push_back({double(x), double(y), 0});
  pyramid.push_back({1.5, 1.5, 1});
  const DelaunayResult r = delaunay(view(pyramid));
  expect_valid_delaunay(pyramid, r);
  for (const Tet& t : r.tets) EXPECT_NE(std::find(t.begin(), t.end(), 16), t.end());
  EXPECT_EQ(r.tets.size(), 18u);  // the 3×3 squares, two triangles each
}

TEST(BadInputLattices, CoplanarOrCollinearPointSetsAreDegenerate) {
  std::vector<Point> plane;
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y) plane.push_back({double(x), double(y), double(x + y)});
  Error e = expect_error([&] { delaunay(view(plane)); }, ErrorCode::degenerate_input);
  std::vector<Point> line;
  for (int i = 0; i < 6; ++i) line.push_back({double(i), 2.0 * i, -1.0 * i});
  e = expect_error([&] { delaunay(view(line)); }, ErrorCode::degenerate_input);
}

TEST(BadInputLattices, LatticeSurfacesAndMeshesCheckClean) {
  // The grid's Delaunay boundary: a closed surface with many coplanar triangles.
  const std::vector<Point> grid = grid_points(3);
  const DelaunayResult r = delaunay(view(grid));
  std::vector<Tri> hull;
  for (const BoundaryFace& f : boundary_faces(r.tets)) hull.push_back(f.vertices);
  EXPECT_EQ(hull.size(), 6u * 8u);
  const SurfaceReport s = check_surface(view(grid), hull);
  EXPECT_TRUE(s.ok()) << s.intersecting_pairs.size() << " intersecting pairs";
  EXPECT_TRUE(validate(view(grid), r.tets, hull).valid());
  EXPECT_TRUE(missing_faces(r.tets, hull).empty());
}

}  // namespace

// fill_cavity looks only at the cavity's own points: a far point elsewhere in
// the array (recovery passes the whole mesh) neither refuses nor slows it; a
// cavity whose own points span more than 2^200 is refused, naming the caller's
// indices of its smallest and largest point.
TEST(BadInputScale, FillCavityRangeIsTheCavitysOwn) {
  std::vector<Point> p = {{std::ldexp(1.0, 150), 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  p.push_back({std::ldexp(1.0, -60), std::ldexp(1.0, -60), std::ldexp(1.0, -60)});  // 5
  const std::vector<Tri> shell = {{1, 3, 2}, {1, 2, 4}, {1, 4, 3}, {2, 3, 4}};
  const CavityResult r = fill_cavity(view(p), shell, {}, {});
  ASSERT_EQ(r.status, CavityStatus::optimal);
  EXPECT_EQ(r.tets.size(), 1u);
  // The same tet at 2^-120 with a vertex at 2^90: its own span is 2^210.
  std::vector<Point> q = p;
  for (Index v : {1, 2, 3}) for (double& x : q[v]) x = std::ldexp(x, -120);
  q[4] = {0, 0, std::ldexp(1.0, 90)};
  const Error e = expect_error([&] { fill_cavity(view(q), shell, {}, {}); },
                               ErrorCode::invalid_argument);
  EXPECT_EQ(e.element_kind(), ElementKind::vertex);
  EXPECT_EQ(e.elements(), (Elements{{2}, {4}}));
}
