// The bad-input catalogue for fill_cavity (cavity_search.h) and
// recover_boundary (boundary_recovery.h): the specific ErrorCode and the
// offending elements, or the correct output where the input must work.
#include <gtest/gtest.h>

#include "internal/input_mesh.h"

#include "expect_error.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>

#include "lastresort/boundary_recovery.h"
#include "lastresort/cavity_search.h"
#include "lastresort/delaunay.h"
#include "lastresort/errors.h"
#include "lastresort/improve.h"
#include "lastresort/predicates.h"
#include "lastresort/tet_mesh.h"
#include "lastresort/surface.h"
#include "lastresort/validate.h"
#include "meshcore_fixtures.h"

namespace {

using namespace lastresort;
using Elements = std::vector<std::vector<Index>>;

using lastresort::testing::expect_error;

std::vector<Point> cube_points(double scale = 1.0) {
  std::vector<Point> p = meshcore_fixtures::cube_points();
  for (Point& q : p)
    for (double& c : q) c *= scale;
  return p;
}
std::vector<Tri> cube_surface() { return meshcore_fixtures::cube5().surface; }

std::vector<Tri> tet_shell(Index a, Index b, Index c, Index d) {
  const Tet t{a, b, c, d};
  std::vector<Tri> s;
  for (const auto& f : kTetFaces) s.push_back({t[f[0]], t[f[1]], t[f[2]]});
  return s;
}

std::size_t find_triangle(const std::vector<Tri>& s, Tri t) {
  for (std::size_t f = 0; f < s.size(); ++f)
    if (sorted_face(s[f]) == sorted_face(t)) return f;
  throw std::logic_error("triangle not in surface");
}

bool filled(const CavityResult& r) {
  return r.status == CavityStatus::optimal || r.status == CavityStatus::feasible;
}

// A fill of the shell (and constraints) that the exact validator accepts.
void expect_valid_fill(const std::vector<Point>& p, const std::vector<Tri>& shell, const CavityResult& r,
                       const std::vector<Tri>& constraints = {}) {
  ASSERT_TRUE(filled(r)) << to_string(r.status);
  std::vector<Tri> theta = shell;
  theta.insert(theta.end(), constraints.begin(), constraints.end());
  const ValidationReport v = validate(view(p), r.tets, theta);
  EXPECT_TRUE(v.valid()) << v.summary();
}

// ============================================================ fill_cavity

TEST(BadInputCavity, NonFiniteShellVertexIsNamed) {
  std::vector<Point> p = cube_points();
  p[6][1] = std::numeric_limits<double>::quiet_NaN();
  const Error e = expect_error([&] { fill_cavity(view(p), cube_surface(), {}, {}); }, ErrorCode::non_finite);
  EXPECT_EQ(e.element_kind(), ElementKind::vertex);
  EXPECT_EQ(e.elements(), (Elements{{6}}));
}

TEST(BadInputCavity, IndicesOutOfRange) {
  const std::vector<Point> p = cube_points();
  std::vector<Tri> shell = cube_surface();
  shell[3][1] = 8;
  Error e = expect_error([&] { fill_cavity(view(p), shell, {}, {}); }, ErrorCode::invalid_argument);
  EXPECT_EQ(e.element_kind(), ElementKind::face);
  EXPECT_EQ(e.elements(), (Elements{{3}}));
  e = expect_error([&] { fill_cavity(view(p), cube_surface(), {{0, 1, -1}}, {}); },
                   ErrorCode::invalid_argument);
  EXPECT_EQ(e.elements(), (Elements{{0}}));
  e = expect_error([&] { fill_cavity(view(p), cube_surface(), {}, {8}); }, ErrorCode::invalid_argument);
  EXPECT_EQ(e.element_kind(), ElementKind::vertex);
  EXPECT_EQ(e.elements(), (Elements{{8}}));
}

TEST(BadInputCavity, EmptyAndTooSmallShells) {
  const std::vector<Point> p = cube_points();
  expect_error([&] { fill_cavity(view(p), {}, {}, {}); }, ErrorCode::invalid_argument);
  expect_error([&] { fill_cavity(view(p), {{0, 1, 2}, {0, 2, 1}}, {}, {}); }, ErrorCode::invalid_argument);
  expect_error([&] { fill_cavity(PointsView{nullptr, 8}, cube_surface(), {}, {}); }, ErrorCode::invalid_argument);
}

TEST(BadInputCavity, OpenShellNamesBorderEdges) {
  const std::vector<Point> p = cube_points();
  std::vector<Tri> shell = cube_surface();
  shell.erase(shell.begin() + find_triangle(shell, {1, 2, 3}));
  const Error e = expect_error([&] { fill_cavity(view(p), shell, {}, {}); }, ErrorCode::invalid_argument);
  EXPECT_EQ(e.element_kind(), ElementKind::edge);
  ASSERT_EQ(e.elements().size(), 3u);
  for (const auto& edge : e.elements()) {
    ASSERT_EQ(edge.size(), 2u);
    const std::set<Index> ends(edge.begin(), edge.end());
    EXPECT_TRUE(std::includes(std::set<Index>{1, 2, 3}.begin(), std::set<Index>{1, 2, 3}.end(), ends.begin(),
                              ends.end()));
  }
}

TEST(BadInputCavity, NonManifoldAndMisorientedShells) {
  // Two tets sharing only the edge 0-1: directed edges used twice.
  const std::vector<Point> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.4, 1}, {0.2, -1, 0}, {0.4, -0.3, -1}};
  std::vector<Tri> shell = tet_shell(0, 1, 2, 3);
  const bool positive = orient3d(p[0].data(), p[1].data(), p[4].data(), p[5].data()) > 0;
  for (Tri t : positive ? tet_shell(0, 1, 4, 5) : tet_shell(1, 0, 4, 5)) shell.push_back(t);
  Error e = expect_error([&] { fill_cavity(view(p), shell, {}, {}); }, ErrorCode::invalid_argument);
  EXPECT_EQ(e.element_kind(), ElementKind::edge);
  // One flipped triangle of a cube.
  std::vector<Tri> flipped = cube_surface();
  std::swap(flipped[5][0], flipped[5][1]);
  e = expect_error([&] { fill_cavity(view(cube_points()), flipped, {}, {}); }, ErrorCode::invalid_argument);
  EXPECT_EQ(e.element_kind(), ElementKind::edge);
}

TEST(BadInputCavity, DegenerateAndDuplicateTriangles) {
  const std::vector<Point> p = cube_points();
  std::vector<Tri> shell = cube_surface();
  shell.push_back({0, 0, 1});
  Error e = expect_error([&] { fill_cavity(view(p), shell, {}, {}); }, ErrorCode::invalid_argument);
  EXPECT_EQ(e.elements(), (Elements{{12}}));
  shell = cube_surface();
  shell.push_back({shell[4][1], shell[4][0], shell[4][2]});
  e = expect_error([&] { fill_cavity(view(p), shell, {}, {}); }, ErrorCode::invalid_argument);
  EXPECT_EQ(e.element_kind(), ElementKind::face);
  EXPECT_EQ(e.elements(), (Elements{{4, 12}}));
}

TEST(BadInputCavity, FlatTetShellIsInfeasible) {
  // Four coplanar points as a "tet" shell: no positive tet exists.
  const std::vector<Point> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  const CavityResult r = fill_cavity(view(p), tet_shell(0, 1, 2, 3), {}, {});
  EXPECT_EQ(r.status, CavityStatus::infeasible);
  EXPECT_TRUE(r.tets.empty());
}

TEST(BadInputCavity, InvertedShellIsInfeasible) {
  // The cube's surface oriented inward encloses no volume to fill.
  std::vector<Tri> inward = cube_surface();
  for (Tri& t : inward) std::swap(t[0], t[1]);
  const CavityResult r = fill_cavity(view(cube_points()), inward, {}, {});
  EXPECT_EQ(r.status, CavityStatus::infeasible);
}

TEST(BadInputCavity, HugeAndTinyCoordinatesFillTheCube) {
  for (double s : {1.0, 1e30, 1e-30}) {
    const std::vector<Point> p = cube_points(s);
    const CavityResult r = fill_cavity(view(p), cube_surface(), {}, {});
    expect_valid_fill(p, cube_surface(), r);
    EXPECT_EQ(r.status, CavityStatus::optimal) << s;
    EXPECT_NEAR(r.min_quality, fill_cavity(view(cube_points()), cube_surface(), {}, {}).min_quality, 1e-9);
  }
}

TEST(BadInputCavity, CosphericalCubeWithCentreAndConstraint) {
  // Cube corners are cospherical; the centre as a free point; a constraint
  // triangle through the centre must become an interior face.
  std::vector<Point> p = cube_points();
  p.push_back({0.5, 0.5, 0.5});  // 8
  const CavityResult r = fill_cavity(view(p), cube_surface(), {}, {8});
  expect_valid_fill(p, cube_surface(), r);
  bool uses_centre = false;
  for (const Tet& t : r.tets) uses_centre |= std::find(t.begin(), t.end(), 8) != t.end();
  EXPECT_TRUE(uses_centre);
  const std::vector<Tri> constraint = {{1, 2, 8}};  // on the shell's bottom diagonal 1-2
  const CavityResult c = fill_cavity(view(p), cube_surface(), constraint, {8});
  expect_valid_fill(p, cube_surface(), c, constraint);
}

TEST(BadInputCavity, FreePointCoincidingWithAShellVertexIsNeverUsedAsADuplicate) {
  // A free point at a shell vertex's position cannot be a vertex of a positive
  // tet next to that vertex: the search proves it infeasible (or refuses it).
  std::vector<Point> p = cube_points();
  p.push_back(p[0]);  // 8 duplicates 0
  try {
    const CavityResult r = fill_cavity(view(p), cube_surface(), {}, {8});
    EXPECT_NE(r.status, CavityStatus::optimal);
    EXPECT_NE(r.status, CavityStatus::feasible);
  } catch (const Error& e) {
    EXPECT_NE(e.code(), ErrorCode::internal) << e.what();
  }
}

TEST(BadInputCavity, BudgetEndsTheSearch) {
  CavityOptions options;
  options.node_budget = 1;
  std::vector<Point> p = cube_points();
  p.push_back({0.5, 0.5, 0.5});
  const CavityResult r = fill_cavity(view(p), cube_surface(), {}, {8}, options);
  EXPECT_TRUE(r.status == CavityStatus::budget || r.status == CavityStatus::feasible) << to_string(r.status);
  EXPECT_LE(r.nodes, 2);
}

// Found by tests/fuzz/fuzz_cavity: a triangular bipyramid (apexes 2, 9 over
// 0, 1, 8) with four free points and the interior triangle (0,2,9) as a
// constraint. The 17 tets below fill it (exactly valid, every free point used),
// yet fill_cavity answered `infeasible` after 0 nodes (also with free points
// {5, 11, 12}): choose_face pruned a state when an unused free point was a
// candidate apex of no active face. At the root no front face has free point 5
// as a valid apex (every such tet holds point 4, 1.7e-6 away), yet 5 becomes
// reachable through faces created later: the rule was unsound and is gone.
TEST(BadInputCavity, NoInfeasibleClaimWhenAFillExists) {
  const std::vector<Point> p = {{0x1.560822ad08eeap+20, 0x1.8p+1, 0x1.0000000000008p+0},
                                {-0x1.ffffffffffffcp+1, -0x1.8p+1, 0x1p+0},
                                {-0x1p+0, -0x1.8p+1, 0x1p+1},
                                {-0x1.ffffffffffffcp+1, -0x1.8p+1, 0x1p+0},
                                {-0x1.c077c6ac52597p-20, 0, 0},
                                {0, 0, 0},
                                {0, 0, 0},
                                {0, 0, 0},
                                {0x1.0000000000008p+1, 0x1.0000000000008p+1, 0x1.0000000000008p+1},
                                {-0x1.fffffffffffep-1, 0x1.0000000000008p+1, -0x1p+2},
                                {-0x1.c077c6ac52597p-20, 0, 0},
                                {0x1p+0, 0, -0x1p-8},
                                {0x1.5ep-1, 0x1.5ep-1, 0x1.5ep-1}};
  const std::vector<Tet> fill = {{1, 2, 9, 4},  {2, 11, 8, 0}, {5, 9, 4, 12},  {1, 4, 9, 12}, {11, 9, 8, 0},
                                 {11, 9, 12, 8}, {2, 9, 4, 5},  {5, 9, 12, 11}, {2, 5, 4, 12}, {1, 12, 9, 8},
                                 {1, 2, 4, 12}, {2, 5, 12, 11}, {2, 9, 5, 11}, {2, 11, 12, 8}, {1, 2, 12, 8},
                                 {2, 9, 11, 0}, {1, 9, 2, 0}};
  std::vector<Tri> shell;
  for (const BoundaryFace& f : boundary_faces(fill)) shell.push_back(f.vertices);
  ASSERT_EQ(shell.size(), 6u);
  const std::vector<Tri> constraint = {{0, 2, 9}};
  std::vector<Tri> theta = shell;
  theta.push_back(constraint[0]);
  ASSERT_TRUE(validate(view(p), fill, theta).valid());
  const CavityResult r = fill_cavity(view(p), shell, constraint, {4, 5, 11, 12});
  ASSERT_TRUE(r.status == CavityStatus::optimal || r.status == CavityStatus::feasible)
      << to_string(r.status) << " after " << r.nodes << " nodes";
  EXPECT_TRUE(validate(view(p), r.tets, theta).valid());
}

// ============================================================ recover_boundary

struct Case {
  std::vector<Point> points;
  std::vector<Tet> tets;
};
Case cube_delaunay(double scale = 1.0) {
  Case c{cube_points(scale), {}};
  c.tets = delaunay(view(c.points)).tets;
  return c;
}

TEST(BadInputRecovery, NonFiniteCoordinatesAreNamed) {
  Case c = cube_delaunay();
  c.points[5][2] = std::numeric_limits<double>::infinity();
  const Error e = expect_error([&] { recover_boundary(view(c.points), c.tets, cube_surface()); },
                               ErrorCode::non_finite);
  EXPECT_EQ(e.elements(), (Elements{{5}}));
}

// The surface and the mesh are checked at once (on two threads); when both
// are bad, the surface's error is the one reported, every time.
TEST(BadInputRecovery, SurfaceErrorComesBeforeMeshError) {
  Case c = cube_delaunay();
  std::swap(c.tets[0][0], c.tets[0][1]);  // an inverted tet
  std::vector<Tri> open = cube_surface();
  open.pop_back();
  for (int run = 0; run < 5; ++run)
    expect_error([&] { recover_boundary(view(c.points), c.tets, open); }, ErrorCode::open_surface);
  const Error e = expect_error([&] { recover_boundary(view(c.points), c.tets, cube_surface()); },
                               ErrorCode::invalid_mesh);
  EXPECT_EQ(e.elements(), (Elements{{0}}));
}

TEST(BadInputRecovery, IndicesOutOfRangeAndEmptyInputs) {
  Case c = cube_delaunay();
  std::vector<Tet> tets = c.tets;
  tets[1][2] = 8;
  Error e = expect_error([&] { recover_boundary(view(c.points), tets, cube_surface()); }, ErrorCode::invalid_argument);
  EXPECT_EQ(e.element_kind(), ElementKind::tet);
  EXPECT_EQ(e.elements(), (Elements{{1}}));
  std::vector<Tri> surface = cube_surface();
  surface[7][0] = -1;
  e = expect_error([&] { recover_boundary(view(c.points), c.tets, surface); }, ErrorCode::invalid_argument);
  EXPECT_EQ(e.element_kind(), ElementKind::face);
  EXPECT_EQ(e.elements(), (Elements{{7}}));
  expect_error([&] { recover_boundary(view(c.points), c.tets, {}); }, ErrorCode::invalid_argument);
  expect_error([&] { recover_boundary(PointsView{}, {}, cube_surface()); }, ErrorCode::invalid_argument);
  expect_error([&] { recover_boundary(view(c.points), c.tets, cube_surface(), {1, 2}); },
               ErrorCode::invalid_argument);
  // No tets: every Θ vertex is unmatched.
  e = expect_error([&] { recover_boundary(view(c.points), {}, cube_surface()); }, ErrorCode::unmatched_vertex);
  EXPECT_EQ(e.elements().size(), 8u);
}

TEST(BadInputRecovery, SurfaceDefectsHaveTheirCodes) {
  const Case c = cube_delaunay();
  std::vector<Tri> s = cube_surface();
  s.push_back({2, 2, 5});
  Error e = expect_error([&] { recover_boundary(view(c.points), c.tets, s); }, ErrorCode::degenerate_triangle);
  EXPECT_EQ(e.elements(), (Elements{{12}}));
  s = cube_surface();
  s.push_back(s[2]);
  e = expect_error([&] { recover_boundary(view(c.points), c.tets, s); }, ErrorCode::duplicate_triangle);
  EXPECT_EQ(e.elements(), (Elements{{12}}));
  s = cube_surface();
  s.erase(s.begin() + find_triangle(s, {1, 2, 3}));
  e = expect_error([&] { recover_boundary(view(c.points), c.tets, s); }, ErrorCode::open_surface);
  EXPECT_EQ(e.element_kind(), ElementKind::edge);
  EXPECT_EQ(e.elements(), (Elements{{1, 2}, {1, 3}, {2, 3}}));
  s = cube_surface();
  const std::size_t f = find_triangle(s, {2, 6, 7});
  std::swap(s[f][0], s[f][1]);
  e = expect_error([&] { recover_boundary(view(c.points), c.tets, s); }, ErrorCode::inconsistent_orientation);
  EXPECT_EQ(e.elements(), (Elements{{2, 6}, {2, 7}, {6, 7}}));
}

TEST(BadInputRecovery, UnmatchedVertexIsNamed) {
  Case c = cube_delaunay();
  c.points.push_back({0.5, 0.5, 2});  // 8: used by Θ, not by any tet
  std::vector<Tri> s = cube_surface();
  s.erase(s.begin() + find_triangle(s, {4, 5, 7}));
  s.erase(s.begin() + find_triangle(s, {4, 6, 7}));
  for (Tri t : {Tri{4, 5, 8}, Tri{5, 7, 8}, Tri{7, 6, 8}, Tri{6, 4, 8}}) s.push_back(t);
  const Error e = expect_error([&] { recover_boundary(view(c.points), c.tets, s); }, ErrorCode::unmatched_vertex);
  EXPECT_EQ(e.elements(), (Elements{{8}}));
}

TEST(BadInputRecovery, HugeAndTinyCoordinates) {
  // Θ = the boundary of the 5-tet cube; the Delaunay mesh of the cube uses 6
  // tets or other diagonals, so some faces must be recovered.
  for (double s : {1.0, 1e30, 1e-30}) {
    const Case c = cube_delaunay(s);
    const RecoveryResult r = recover_boundary(view(c.points), c.tets, cube_surface());
    EXPECT_TRUE(r.valid) << "scale " << s;
    EXPECT_EQ(r.missing_faces_after, 0) << "scale " << s;
    EXPECT_EQ(r.points, c.points);
    EXPECT_TRUE(validate(view(r.points), r.tets, cube_surface()).valid()) << "scale " << s;
  }
}

TEST(BadInputRecovery, SelfIntersectingSurfaceIsReportedNotRecovered) {
  // Two crossing tets' surfaces; the mesh: Delaunay of their 8 points.
  std::vector<Point> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int i = 0; i < 4; ++i) p.push_back({p[i][0] + 0.2, p[i][1] + 0.2, p[i][2] + 0.2});
  std::vector<Tri> s = tet_shell(0, 1, 2, 3);
  for (Tri t : tet_shell(4, 5, 6, 7)) s.push_back(t);
  const std::vector<Tet> tets = delaunay(view(p)).tets;
  const RecoveryResult r = recover_boundary(view(p), tets, s);
  EXPECT_FALSE(r.valid);
  for (const UnrecoveredFace& u : r.unrecovered)
    if (u.reason == UnrecoveredReason::intersecting_input) EXPECT_FALSE(u.intersecting_faces.empty());
  EXPECT_EQ(r.points, p);
}

TEST(BadInputRecovery, DegenerateLatticeBoxInsideAGrid) {
  // 4×4×4 lattice (cospherical and coplanar everywhere); Θ = the boundary of
  // the inner box [1,2]^3 split with the "other" diagonals (Kuhn around 2-...):
  // recovery must succeed without new vertices.
  std::vector<Point> p;
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) p.push_back({double(x), double(y), double(z)});
  auto id = [](int x, int y, int z) { return static_cast<Index>(x + 4 * y + 16 * z); };
  // Inner cube corners, local index = x + 2y + 4z, split into 5 tets like cube5.
  std::vector<Index> corner(8);
  for (int i = 0; i < 8; ++i) corner[i] = id(1 + (i & 1), 1 + ((i >> 1) & 1), 1 + ((i >> 2) & 1));
  std::vector<Tri> s;
  for (const Tri& t : cube_surface()) s.push_back({corner[t[0]], corner[t[1]], corner[t[2]]});
  const std::vector<Tet> tets = delaunay(view(p)).tets;
  const RecoveryResult r = recover_boundary(view(p), tets, s);
  EXPECT_TRUE(r.valid) << r.missing_faces_after << " missing";
  EXPECT_EQ(r.missing_faces_after, 0);
  EXPECT_EQ(r.steiner_points, 0);
}

TEST(BadInputRecovery, InvertedOrNonConformingInputMeshIsRefusedOrRepaired) {
  // Input tets that are inverted or share a face three times are not a mesh:
  // refused with invalid_mesh naming tets (the inverted one and the neighbours
  // whose shared faces it misorients), or, if accepted, the output must still
  // be validated honestly.
  Case c = cube_delaunay();
  std::vector<Tet> tets = c.tets;
  std::swap(tets[0][0], tets[0][1]);
  try {
    const RecoveryResult r = recover_boundary(view(c.points), tets, cube_surface());
    EXPECT_EQ(r.valid, validate(view(r.points), r.tets, cube_surface(), r.materials).valid());
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_mesh) << e.what();
    EXPECT_EQ(e.element_kind(), ElementKind::tet);
    ASSERT_FALSE(e.elements().empty());
    EXPECT_EQ(e.elements().front(), std::vector<Index>{0});
  }
  // A lone inverted tet misorients no shared face.
  const std::vector<Point> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  try {
    recover_boundary(view(p), {{0, 2, 1, 3}}, tet_shell(0, 1, 2, 3));
    ADD_FAILURE() << "a lone inverted tet was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_mesh) << e.what();
    EXPECT_EQ(e.elements(), (Elements{{0}}));
  }
  tets = c.tets;
  tets.push_back(tets[0]);  // the same tet twice: every face of it overshared
  try {
    const RecoveryResult r = recover_boundary(view(c.points), tets, cube_surface());
    EXPECT_EQ(r.valid, validate(view(r.points), r.tets, cube_surface(), r.materials).valid());
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_mesh) << e.what();
  }
}

// A tet lying over others without sharing a face with them: the validator
// finds the boundary winding twice around it, and every entry point taking a
// tet mesh refuses it naming it; the same tet twice shares its faces
// three ways (overshared). Found at the Python level (test_bad_input.py).
TEST(BadInputRecovery, OverlappingTetsAreFoundAndRefused) {
  const meshcore_fixtures::Mesh cube = meshcore_fixtures::cube5();
  std::vector<Point> p = cube.points;
  p.push_back({0.5, 0.5, 0.5});
  std::vector<Tet> tets = cube.tets;
  const Index extra = static_cast<Index>(tets.size());
  Tet over{0, 3, 5, 8};  // no face of it is a face of cube5 (whose diagonals avoid 0-3, 0-5, 3-5)
  if (orient3d(p[0].data(), p[3].data(), p[5].data(), p[8].data()) < 0) std::swap(over[0], over[1]);
  tets.push_back(over);
  EXPECT_TRUE(validate(view(p), cube.tets, cube.surface).valid());
  const ValidationReport v = validate(view(p), tets, {});
  ASSERT_FALSE(v.overlapping_tets.empty()) << v.summary();
  EXPECT_TRUE(std::count(v.overlapping_tets.begin(), v.overlapping_tets.end(), extra));
  for (const auto& call : std::vector<std::function<void()>>{
           [&] { recover_boundary(view(p), tets, cube.surface); },
           [&] { improve_quality(view(p), tets, cube.surface); },
           [&] { carve_by_centroid(view(p), tets, cube.surface); }}) {
    const Error e = expect_error(call, ErrorCode::invalid_mesh);
    EXPECT_EQ(e.element_kind(), ElementKind::tet);
    EXPECT_TRUE(std::count(e.elements().begin(), e.elements().end(), std::vector<Index>{extra}))
        << e.what();
  }
  // A flat tet: improve_quality refuses it too, naming it.
  std::vector<Point> q = cube.points;
  q.push_back({0.5, 0, 0});  // on the edge 0-1
  std::vector<Tet> flat = cube.tets;
  flat.push_back({0, 1, 8, 4});
  const Error e = expect_error([&] { improve_quality(view(q), flat, {}); }, ErrorCode::invalid_mesh);
  EXPECT_EQ(e.elements(), (Elements{{extra}}));
}

// carve_by_centroid scales its input into the predicates' range like every
// other entry point: the cube at 2^-600 keeps all its tets.
TEST(BadInputRecovery, CarveAtTinyScale) {
  const meshcore_fixtures::Mesh cube = meshcore_fixtures::cube5();
  std::vector<Point> p = cube.points;
  for (Point& x : p)
    for (double& c : x) c = std::ldexp(c, -600);
  EXPECT_EQ(carve_by_centroid(view(p), cube.tets, cube.surface).size(), cube.tets.size());
}

// Tets around the edge (0, 1), each sharing a face with the next: on a circle
// of 8 they close into a proper ring; turning 1.375 times on a widening circle
// they overlap themselves while every face matches (found at the Python level).
TEST(BadInputRecovery, TetsFoldingAroundAnEdgeAreOverlapping) {
  auto fan = [](int count, int steps, double widen) {
    std::vector<Point> p = {{0, 0, -1}, {0, 0, 1}};
    for (int i = 0; i < count + 1; ++i) {
      const double r = 1 + widen * i, angle = 2 * M_PI * i / steps;
      p.push_back({r * std::cos(angle), r * std::sin(angle), 0});
    }
    std::vector<Tet> tets;
    for (int i = 0; i < count; ++i) {
      const Index c = 2 + i, d = i + 1 == steps ? 2 : 3 + i;
      tets.push_back(orient3d(p[0].data(), p[1].data(), p[c].data(), p[d].data()) > 0
                         ? Tet{0, 1, c, d}
                         : Tet{1, 0, c, d});
    }
    return std::make_pair(p, tets);
  };
  const auto [ring_points, ring] = fan(8, 8, 0.0);  // closes: tet 7 ends at point 2
  EXPECT_TRUE(validate(view(ring_points), ring, {}).overlapping_tets.empty())
      << validate(view(ring_points), ring, {}).summary();
  const auto [points, folded] = fan(11, 8, 0.01);
  const ValidationReport v = validate(view(points), folded, {});
  EXPECT_FALSE(v.valid());
  EXPECT_FALSE(v.overlapping_tets.empty()) << v.summary();
  EXPECT_TRUE(v.overshared_faces.empty() && v.misoriented_faces.empty());
  expect_error([&] { improve_quality(view(points), folded, {}); }, ErrorCode::invalid_mesh);

  // With its own boundary as the surface, the crossings the validator finds
  // are those of the surface: given them, it reports the same tets.
  std::vector<Tri> boundary;
  for (const auto& f : boundary_faces(folded)) boundary.push_back(f.vertices);
  SurfaceCheckOptions so;
  so.self_intersections = true;
  so.allow_interfaces = true;
  const auto crossings = check_surface(view(points), boundary, so).intersecting_pairs;
  ASSERT_FALSE(crossings.empty());
  const ValidationReport searched = validate(view(points), folded, boundary);
  const internal::KnownCrossings theta{boundary, crossings};
  const ValidationReport given =
      internal::validate_with_adjacency(view(points), folded, boundary, {}, nullptr, &theta);
  EXPECT_FALSE(searched.overlapping_tets.empty());
  EXPECT_EQ(given.overlapping_tets, searched.overlapping_tets);
  EXPECT_EQ(given.summary(), searched.summary());

  // Without a surface: the boundary and crossings one validation finds serve
  // another of the same boundary, listed in another order and rotation.
  internal::KnownCrossings found;
  const ValidationReport first =
      internal::validate_with_adjacency(view(points), folded, {}, {}, nullptr, nullptr, &found);
  ASSERT_EQ(found.triangles.size(), boundary.size());
  EXPECT_EQ(found.pairs.size(), crossings.size());
  internal::KnownCrossings shuffled;
  const Index n = static_cast<Index>(found.triangles.size());
  for (Index i = n - 1; i >= 0; --i) {
    const Tri& f = found.triangles[i];
    shuffled.triangles.push_back({f[1], f[2], f[0]});
  }
  for (const auto& pair : found.pairs) shuffled.pairs.push_back({n - 1 - pair[0], n - 1 - pair[1]});
  const ValidationReport reused =
      internal::validate_with_adjacency(view(points), folded, {}, {}, nullptr, &shuffled);
  EXPECT_EQ(reused.overlapping_tets, first.overlapping_tets);
  EXPECT_EQ(reused.summary(), first.summary());
  // The reused crossings decide: told there are none, the validator finds less...
  internal::KnownCrossings none = shuffled;
  none.pairs.clear();
  EXPECT_NE(internal::validate_with_adjacency(view(points), folded, {}, {}, nullptr, &none)
                .overlapping_tets,
            first.overlapping_tets);
  // ...but known crossings that omit a boundary face are not used: the search runs.
  internal::KnownCrossings partial = shuffled;
  partial.triangles.pop_back();
  partial.pairs.clear();
  const ValidationReport fallback =
      internal::validate_with_adjacency(view(points), folded, {}, {}, nullptr, &partial);
  EXPECT_EQ(fallback.overlapping_tets, first.overlapping_tets);
}

}  // namespace
