#include "lastresort/validate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lastresort/errors.h"
#include "lastresort/tet_mesh.h"
#include "meshcore_fixtures.h"

using namespace lastresort;
using meshcore_fixtures::cube5;
using meshcore_fixtures::Mesh;

namespace {

ValidationReport run(const Mesh& m, const std::vector<Index>& materials = {}) {
  return validate(view(m.points), m.tets, m.surface, materials);
}

// True when `a` lists the same oriented triangle as `b` (up to cyclic rotation).
bool same_oriented(const Tri& a, const Tri& b) {
  for (int r = 0; r < 3; ++r)
    if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return true;
  return false;
}

Tri reversed(const Tri& t) { return {t[0], t[2], t[1]}; }

// The index of the cube5 surface triangle with these vertices (any order).
Index surface_index(const Mesh& m, Tri t) {
  t = sorted_face(t);
  for (std::size_t f = 0; f < m.surface.size(); ++f)
    if (sorted_face(m.surface[f]) == t) return static_cast<Index>(f);
  return -1;
}

}  // namespace

TEST(Validate, CubeOfFiveTetsIsValid) {
  const auto m = cube5();
  const auto r = run(m);
  EXPECT_TRUE(r.valid()) << r.summary();
  EXPECT_EQ(r.summary(), "valid");
  EXPECT_TRUE(validate(view(m.points), m.tets, {}).valid());  // checks 1-2 only
}

TEST(Validate, InvertedTet) {
  auto m = cube5();
  std::swap(m.tets[2][0], m.tets[2][1]);  // the corner tet at vertex 3
  const auto r = run(m);
  EXPECT_FALSE(r.valid());
  EXPECT_EQ(r.non_positive_tets, (std::vector<Index>{2}));
  EXPECT_EQ(r.misoriented_faces, (std::vector<Tri>{{1, 2, 7}}));  // shared with the central tet
  // Its three cube faces now point inward.
  ASSERT_EQ(r.flipped_boundary_faces.size(), 3u);
  for (const Tri& f : r.flipped_boundary_faces)
    EXPECT_TRUE(same_oriented(reversed(f), m.surface[surface_index(m, f)]));
  EXPECT_TRUE(r.extra_boundary_faces.empty());
  EXPECT_TRUE(r.missing_surface_faces.empty());
  EXPECT_TRUE(r.out_of_range_tets.empty());
  EXPECT_NE(r.summary().find("1 tets not positively oriented (inverted or flat): 2"), std::string::npos)
      << r.summary();
}

TEST(Validate, FlatTet) {
  auto m = cube5();
  // Vertex 0 moved onto the plane x+y+z=1 of vertices 1, 2, 4 (exactly): the corner
  // tet (0,1,2,4) becomes flat while the topology stays the same.
  m.points[0] = {0.25, 0.25, 0.5};
  const auto r = run(m);
  EXPECT_EQ(r.non_positive_tets, (std::vector<Index>{1}));
  EXPECT_TRUE(r.misoriented_faces.empty());
  EXPECT_TRUE(r.flipped_boundary_faces.empty());
  EXPECT_TRUE(r.extra_boundary_faces.empty());
  EXPECT_TRUE(r.missing_surface_faces.empty());
  // A tet with a repeated vertex is flat too, and a tiny but positive one is fine.
  std::vector<Point> p = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, std::ldexp(1.0, -190)}}};
  EXPECT_TRUE(validate(view(p), {{0, 1, 2, 3}}, {}).valid());
  // Magnitudes spanning more than 2^200 cannot all be in the predicates' exact
  // range at once: refused, naming the extreme points, rather than guessed.
  std::vector<Point> wide = p;
  wide[3][2] = 1e-300;
  try {
    validate(view(wide), {{0, 1, 2, 3}}, {});
    ADD_FAILURE() << "a 2^1000 span was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_argument);
    EXPECT_EQ(e.elements(), (std::vector<std::vector<Index>>{{3}, {1}}));
  }
  EXPECT_EQ(validate(view(p), {{0, 1, 2, 3}, {0, 1, 1, 2}}, {}).non_positive_tets, (std::vector<Index>{1}));
}

TEST(Validate, FaceInThreeTets) {
  auto m = cube5();
  m.points.push_back({-1, -1, -1});
  m.tets.push_back(meshcore_fixtures::positive(m.points, {1, 2, 4, 8}));
  const auto r = run(m);
  EXPECT_EQ(r.overshared_faces, (std::vector<Tri>{{1, 2, 4}}));
  EXPECT_TRUE(r.non_positive_tets.empty());
  EXPECT_TRUE(r.misoriented_faces.empty());
  EXPECT_EQ(r.extra_boundary_faces.size(), 3u);  // the new tet's faces at vertex 8
  for (const Tri& f : r.extra_boundary_faces) EXPECT_EQ(sorted_face(f)[2], 8);
  EXPECT_TRUE(r.missing_surface_faces.empty());
}

TEST(Validate, SharedFaceWithSameOrientation) {
  std::vector<Point> p = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}, {{0.25, 0.25, 1}}};
  const auto r = validate(view(p), {{0, 1, 2, 3}, {0, 1, 2, 4}}, {});
  EXPECT_TRUE(r.non_positive_tets.empty());  // both positive, on the same side of (0,1,2)
  EXPECT_EQ(r.misoriented_faces, (std::vector<Tri>{{0, 1, 2}}));
  EXPECT_FALSE(r.valid());
}

TEST(Validate, BoundaryFaceNotOnSurface) {
  auto m = cube5();
  m.tets.erase(m.tets.begin() + 1);  // drop the corner tet (0,1,2,4)
  const auto r = run(m);
  ASSERT_EQ(r.extra_boundary_faces.size(), 1u);
  EXPECT_EQ(sorted_face(r.extra_boundary_faces[0]), (Tri{1, 2, 4}));
  // Outward from the central tet: the normal points toward vertex 0's corner.
  const Tri& f = r.extra_boundary_faces[0];
  EXPECT_LT(meshcore_fixtures::det3(m.points[f[0]], m.points[f[1]], m.points[f[2]], {1, 1, 1}), 0);
  EXPECT_GT(meshcore_fixtures::det3(m.points[f[0]], m.points[f[1]], m.points[f[2]], {0, 0, 0}), 0);
  std::vector<Index> expected = {surface_index(m, {0, 1, 2}), surface_index(m, {0, 1, 4}),
                                 surface_index(m, {0, 2, 4})};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(r.missing_surface_faces, expected);
  EXPECT_EQ(r.missing_vertices, (std::vector<Index>{0}));
  EXPECT_TRUE(r.non_positive_tets.empty());
}

TEST(Validate, FlippedSurfaceTriangle) {
  auto m = cube5();
  m.surface[5] = reversed(m.surface[5]);
  const auto r = run(m);
  ASSERT_EQ(r.flipped_boundary_faces.size(), 1u);
  EXPECT_TRUE(same_oriented(r.flipped_boundary_faces[0], reversed(m.surface[5])));
  EXPECT_TRUE(r.extra_boundary_faces.empty());
  EXPECT_TRUE(r.missing_surface_faces.empty());
  EXPECT_TRUE(r.non_positive_tets.empty());
  // The whole surface flipped: every boundary face is flipped.
  for (Tri& t : m.surface) t = reversed(t);
  m.surface[5] = reversed(m.surface[5]);
  EXPECT_EQ(run(m).flipped_boundary_faces.size(), 12u);
}

TEST(Validate, SurfaceDiagonalDisagrees) {
  // The Kuhn cube against the 5-tet cube's surface: the diagonals of the faces
  // z=0, y=0, x=0 disagree, so those 6 triangles are missing and the Kuhn
  // mesh's own 6 triangles there are extra boundary faces.
  const auto five = cube5();
  Mesh m = meshcore_fixtures::cube6();
  m.surface = five.surface;
  const auto r = run(m);
  std::vector<Index> expected;
  for (Tri t : {Tri{0, 1, 2}, Tri{1, 2, 3}, Tri{0, 1, 4}, Tri{1, 4, 5}, Tri{0, 2, 4}, Tri{2, 4, 6}})
    expected.push_back(surface_index(five, t));
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(r.missing_surface_faces, expected);
  ASSERT_EQ(r.extra_boundary_faces.size(), 6u);
  for (const Tri& f : r.extra_boundary_faces) EXPECT_EQ(sorted_face(f)[0], 0);  // Kuhn diagonals at 0
  EXPECT_TRUE(r.non_positive_tets.empty());
  EXPECT_TRUE(r.flipped_boundary_faces.empty());
  EXPECT_TRUE(r.missing_vertices.empty());
}

TEST(Validate, SurfaceVertexUnused) {
  // The face y=0 of the surface split at its center (vertex 8), which no tet uses.
  auto m = cube5();
  m.points.push_back({0.5, 0, 0.5});
  const Index removed[2] = {surface_index(m, {0, 1, 4}), surface_index(m, {1, 4, 5})};
  std::vector<Tri> surface;
  for (std::size_t f = 0; f < m.surface.size(); ++f)
    if (Index(f) != removed[0] && Index(f) != removed[1]) surface.push_back(m.surface[f]);
  for (Tri t : {Tri{0, 1, 8}, Tri{1, 5, 8}, Tri{5, 4, 8}, Tri{4, 0, 8}})
    surface.push_back(meshcore_fixtures::outward(m.points, t, {0.5, 0.5, 0.5}));
  m.surface = surface;
  const auto r = run(m);
  EXPECT_EQ(r.missing_vertices, (std::vector<Index>{8}));
  EXPECT_EQ(r.missing_surface_faces, (std::vector<Index>{10, 11, 12, 13}));
  ASSERT_EQ(r.extra_boundary_faces.size(), 2u);
  EXPECT_EQ(sorted_face(r.extra_boundary_faces[0]), (Tri{0, 1, 4}));
  EXPECT_EQ(sorted_face(r.extra_boundary_faces[1]), (Tri{1, 4, 5}));
}

TEST(Validate, InterfaceTrianglesAndMaterials) {
  const auto m = meshcore_fixtures::two_cubes();
  ASSERT_EQ(m.surface.size(), 22u);
  std::vector<Index> materials(10, 2);
  std::fill(materials.begin(), materials.begin() + 5, 1);
  EXPECT_TRUE(run(m, materials).valid()) << run(m, materials).summary();
  EXPECT_TRUE(run(m).valid());  // without materials the interface is just an interior Θ face
  const auto r = run(m, std::vector<Index>(10, 1));
  EXPECT_EQ(r.material_mismatch_faces, (std::vector<Index>{20, 21}));
  EXPECT_FALSE(r.valid());
  EXPECT_THROW(run(m, {1, 2, 3}), Error);
}

TEST(Validate, OutOfRangeIndices) {
  auto m = cube5();
  m.tets.push_back({0, 1, 2, 99});
  m.tets.push_back({-1, 1, 2, 3});
  const auto r = run(m);
  EXPECT_EQ(r.out_of_range_tets, (std::vector<Index>{5, 6}));
  EXPECT_TRUE(r.non_positive_tets.empty());
  EXPECT_TRUE(r.overshared_faces.empty());
  EXPECT_TRUE(r.extra_boundary_faces.empty());
  auto s = cube5();
  s.surface.push_back({0, 1, 8});
  try {
    run(s);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_argument);
    EXPECT_EQ(e.element_kind(), ElementKind::face);
    EXPECT_EQ(e.elements(), (std::vector<std::vector<Index>>{{12}}));
  }
}

TEST(Validate, NonFiniteCoordinatesAreNotPositive) {
  auto m = cube5();
  m.points[0][2] = std::nan("");
  EXPECT_EQ(run(m).non_positive_tets, (std::vector<Index>{1}));
}

TEST(Validate, GridWithItsBoundaryIsValid) {
  auto m = meshcore_fixtures::kuhn_grid(24);  // 82944 tets
  for (const auto& f : boundary_faces(m.tets)) m.surface.push_back(f.vertices);
  const auto r = run(m);
  EXPECT_TRUE(r.valid()) << r.summary();
  // Drop one tet: each of its four faces either becomes an extra boundary face
  // (it was interior) or leaves a surface triangle missing (it was on the boundary).
  m.tets.erase(m.tets.begin() + 1000);
  const auto broken = run(m);
  EXPECT_FALSE(broken.valid());
  EXPECT_EQ(broken.extra_boundary_faces.size() + broken.missing_surface_faces.size(), 4u);
}

TEST(Validate, NoTetsAtAll) {
  const auto m = cube5();
  const auto r = validate(view(m.points), {}, m.surface);
  EXPECT_EQ(r.missing_surface_faces.size(), 12u);
  EXPECT_EQ(r.missing_vertices, (std::vector<Index>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_TRUE(validate(view(m.points), {}, {}).valid());
}

TEST(Validate, SummaryNamesAFewElementsPerProblem) {
  auto m = cube5();
  for (int k = 0; k < 7; ++k) m.tets.push_back({0, 1, 2, 100 + k});
  const std::string s = run(m).summary();
  EXPECT_EQ(s, "7 tets with a vertex index out of range: 5 6 7 8 9 ...");
}
