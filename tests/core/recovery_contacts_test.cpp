// The id-aware contact tests of boundary recovery must give exactly the
// answers of the general tests of intersections.h: checked on every pair of
// triangles and every (triangle, tet) over a small point set full of
// degeneracies (coplanar, collinear, shared vertices).
#include "internal/recovery_contacts.h"

#include <gtest/gtest.h>

#include <vector>

#include "lastresort/intersections.h"

namespace {

using namespace lastresort;
using internal::WorkMesh;

// Points of a 3x3x2 integer grid, lightly perturbed at two of them (so both
// exactly degenerate and generic configurations occur).
WorkMesh grid_mesh() {
  std::vector<double> xyz;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) {
        xyz.push_back(x);
        xyz.push_back(y);
        xyz.push_back(z);
      }
  xyz[3 * 4 + 2] = 0.25;   // the bottom centre lifted
  xyz[3 * 10 + 0] = 1.125;  // a top edge midpoint shifted
  PointsView view{xyz.data(), static_cast<Index>(xyz.size() / 3)};
  return WorkMesh(view, {}, {}, {});
}

std::vector<Tri> all_triangles(Index n) {
  std::vector<Tri> out;
  for (Index a = 0; a < n; ++a)
    for (Index b = a + 1; b < n; ++b)
      for (Index c = b + 1; c < n; ++c) out.push_back({a, b, c});
  return out;
}

TEST(RecoveryContacts, TriangleContactEqualsTriangleTriangle) {
  const WorkMesh mesh = grid_mesh();
  const std::vector<Tri> tris = all_triangles(12);  // 220 triangles, ~48k pairs
  long long settled = 0;
  for (const Tri& t : tris)
    for (const Tri& s : tris) {
      const Tri flipped{s[0], s[2], s[1]};
      for (const Tri& u : {s, flipped}) {
        const Contact expected =
            triangle_triangle(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]),
                              mesh.point(u[0]), mesh.point(u[1]), mesh.point(u[2]));
        ASSERT_EQ(internal::triangle_contact(mesh, t, u), expected)
            << t[0] << ' ' << t[1] << ' ' << t[2] << " vs " << u[0] << ' ' << u[1] << ' ' << u[2];
        settled += internal::separated_by_plane(mesh, t, u);
      }
    }
  EXPECT_GT(settled, 0);  // the shortcut is actually taken
}

TEST(RecoveryContacts, TriangleMeetsOpenTetEqualsGeneralTest) {
  const WorkMesh mesh = grid_mesh();
  const Index n = 12;
  const std::vector<Tri> tris = all_triangles(n);
  internal::PlaneSides sides;
  long long meets = 0;
  for (Index a = 0; a < n; ++a)
    for (Index b = a + 1; b < n; ++b)
      for (Index c = b + 1; c < n; ++c)
        for (Index d = c + 1; d < n; ++d) {
          // Both orientations of the tet.
          for (const Tet& tet : {Tet{a, b, c, d}, Tet{b, a, c, d}}) {
            for (const Tri& t : tris) {
              const bool expected = triangle_meets_open_tet(
                  mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(tet[0]),
                  mesh.point(tet[1]), mesh.point(tet[2]), mesh.point(tet[3]));
              ASSERT_EQ(internal::triangle_meets_open_tet_ids(mesh, t, tet), expected)
                  << t[0] << ' ' << t[1] << ' ' << t[2] << " in " << tet[0] << ' ' << tet[1]
                  << ' ' << tet[2] << ' ' << tet[3];
              sides.reset(mesh, t);
              if (expected) ASSERT_TRUE(sides.cuts_open_tet(tet));
              meets += expected;
            }
          }
        }
  EXPECT_GT(meets, 0);
}

}  // namespace
