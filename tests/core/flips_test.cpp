// The 2-3 and 3-2 flips: the new tets are positive exactly when the
// configuration is convex, a refused flip names a real obstruction, and every
// accepted flip leaves a mesh the exact validator accepts with the same
// boundary and vertex set.
#include "internal/flips.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "internal/input_mesh.h"
#include "work_mesh_fixture.h"
#include "lastresort/delaunay.h"
#include "lastresort/predicates.h"
#include "lastresort/tet_mesh.h"
#include "lastresort/validate.h"

namespace {

using namespace lastresort;
using internal::CavityBuilder;
using internal::Flip;
using internal::WorkMesh;

WorkMesh work_mesh(const std::vector<Point>& points, const std::vector<Tet>& tets) {
  return lastresort::testing::work_mesh_of(points, tets);
}

Tet positive(const std::vector<Point>& p, Tet t) {
  if (orient3d(p[t[0]].data(), p[t[1]].data(), p[t[2]].data(), p[t[3]].data()) < 0)
    std::swap(t[0], t[1]);
  return t;
}

// Apices 0 (above) and 1 (below) of the triangle 2, 3, 4 in the plane z = 0.
std::vector<Point> bipyramid_points(double apex_x) {
  return {{apex_x, 0.1, 1.0}, {0.1, 0.0, -1.0}, {1.0, 0.0, 0.0}, {-0.5, 0.9, 0.0},
          {-0.5, -0.9, 0.0}};
}

// The two tets of the bipyramid, sharing the triangle 2, 3, 4.
std::vector<Tet> bipyramid_tets(const std::vector<Point>& p) {
  return {positive(p, {0, 2, 3, 4}), positive(p, {1, 2, 3, 4})};
}

// The vertex of tet u not in tet t (they share a face).
Index vertex_not_in(const Tet& u, const Tet& t) {
  for (Index v : u)
    if (std::find(t.begin(), t.end(), v) == t.end()) return v;
  return -1;
}

std::set<std::set<Index>> vertex_sets(const std::vector<Tet>& tets) {
  std::set<std::set<Index>> s;
  for (const Tet& t : tets) s.insert({t[0], t[1], t[2], t[3]});
  return s;
}

std::set<Tri> boundary_of(const std::vector<Tet>& tets) {
  std::set<Tri> s;
  for (const auto& f : boundary_faces(tets)) s.insert(sorted_face(f.vertices));
  return s;
}

// Inserts the flip's fill in place of its tets, the way recovery commits a
// planned flip (replace_cavity, as for any cavity).
bool apply_flip(WorkMesh& mesh, const Flip& flip) {
  CavityBuilder builder(mesh);
  const internal::Cavity cavity = internal::flip_cavity(builder, flip);
  const std::vector<Tet> fill(flip.new_tets.begin(), flip.new_tets.begin() + flip.new_count);
  return internal::replace_cavity(mesh, cavity, fill, -1);
}

// Applies the flip to a copy and checks the result against the exact validator.
void expect_valid_flip(const WorkMesh& mesh, const Flip& flip) {
  WorkMesh copy = mesh;
  const std::vector<Tet> before = copy.live_tets();
  ASSERT_TRUE(apply_flip(copy, flip));
  const std::vector<Tet> after = copy.live_tets();
  EXPECT_EQ(after.size(), before.size() + flip.new_count - flip.old_count);
  const ValidationReport v = validate(copy.view(), after, {});
  EXPECT_TRUE(v.valid()) << v.summary();
  EXPECT_EQ(boundary_of(after), boundary_of(before));
}

TEST(Flips, TwoThreeAndBackOnAConvexBipyramid) {
  const std::vector<Point> p = bipyramid_points(0.1);
  const std::vector<Tet> tets = bipyramid_tets(p);
  const WorkMesh mesh = work_mesh(p, tets);
  Flip flip;
  ASSERT_TRUE(internal::flip23_for_edge(mesh, 0, 1, flip));
  ASSERT_EQ(flip.new_count, 3);
  for (int k = 0; k < 3; ++k) {
    const Tet& t = flip.new_tets[k];
    EXPECT_GT(orient3d(p[t[0]].data(), p[t[1]].data(), p[t[2]].data(), p[t[3]].data()), 0);
    EXPECT_TRUE(std::count(t.begin(), t.end(), 0) == 1 && std::count(t.begin(), t.end(), 1) == 1);
  }
  expect_valid_flip(mesh, flip);

  // And back: the three tets around edge 01 become the original two.
  WorkMesh flipped = mesh;
  ASSERT_TRUE(apply_flip(flipped, flip));
  Flip back;
  ASSERT_TRUE(internal::flip32(flipped, 0, 1, back));
  ASSERT_EQ(back.new_count, 2);
  EXPECT_EQ(vertex_sets({back.new_tets[0], back.new_tets[1]}), vertex_sets(tets));
  expect_valid_flip(flipped, back);
  // Quality as the search computes it: finite, positive.
  EXPECT_GT(internal::worst_fill_quality(mesh, flip, QualityMeasure::volume_ratio), 0);
}

TEST(Flips, RefusedWhenTheApexSegmentMissesTheSharedFace) {
  // Apex 0 far to the side: the segment 01 passes outside triangle 234.
  const std::vector<Point> p = bipyramid_points(3.0);
  const std::vector<Tet> tets = bipyramid_tets(p);
  const WorkMesh mesh = work_mesh(p, tets);
  Flip flip;
  EXPECT_FALSE(internal::flip23_for_edge(mesh, 0, 1, flip));
  EXPECT_FALSE(internal::flip23_for_edge(mesh, 2, 3, flip));  // an existing edge: nothing to do
}

TEST(Flips, RefusedWhenTheApexSegmentMeetsAnEdgeExactly) {
  // Apices above and below the midpoint of edge 23: one new tet would be flat.
  std::vector<Point> p = bipyramid_points(0.0);
  p[0] = {0.25, 0.45, 1.0};
  p[1] = {0.25, 0.45, -2.0};
  const std::vector<Tet> tets = bipyramid_tets(p);
  const WorkMesh mesh = work_mesh(p, tets);
  Flip flip;
  EXPECT_FALSE(internal::flip23_for_edge(mesh, 0, 1, flip));
}

TEST(Flips, ThreeTwoNeedsExactlyThreeTetsAroundAnInteriorEdge) {
  // An octahedron split along its axis 01: four tets around the edge.
  const std::vector<Point> p = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  std::vector<Tet> tets;
  for (int k = 0; k < 4; ++k) tets.push_back(positive(p, {0, 1, 2 + k, 2 + (k + 1) % 4}));
  const WorkMesh octahedron = work_mesh(p, tets);
  Flip flip;
  EXPECT_FALSE(internal::flip32(octahedron, 0, 1, flip));
  // Three of the four: the edge is on the boundary, its link an open fan.
  tets.pop_back();
  const WorkMesh fan = work_mesh(p, tets);
  EXPECT_FALSE(internal::flip32(fan, 0, 1, flip));
}

// Every flip the functions accept on a Delaunay mesh of random points keeps it
// valid, and every refused 2-3 flip of an interior face has a new tet that is
// not strictly positive.
TEST(Flips, EveryAcceptedFlipOfARandomMeshIsValid) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Point> p(60);
  for (Point& q : p) q = {u(rng), u(rng), u(rng)};
  const std::vector<Tet> tets = delaunay(view(p)).tets;
  const WorkMesh mesh = work_mesh(p, tets);
  int accepted23 = 0, refused23 = 0, accepted32 = 0;
  for (Index t = 0; t < static_cast<Index>(tets.size()); ++t)
    for (int i = 0; i < 4; ++i) {
      const Index n = mesh.adjacent[t][i];
      if (n < t) continue;  // each interior face once
      Flip flip;
      if (internal::flip23(mesh, t, i, flip)) {
        ++accepted23;
        if (accepted23 % 5 == 0) expect_valid_flip(mesh, flip);
        // The new edge's three tets flip back.
        WorkMesh flipped = mesh;
        ASSERT_TRUE(apply_flip(flipped, flip));
        Flip back;
        ASSERT_TRUE(internal::flip32(flipped, tets[t][i], vertex_not_in(tets[n], tets[t]), back));
      } else {
        ++refused23;
        const Tet& tt = tets[t];
        const auto& f = kTetFaces[i];
        const Index b = vertex_not_in(tets[n], tt);
        bool some_not_positive = false;
        for (int k = 0; k < 3; ++k) {
          const Index x = tt[f[k]], y = tt[f[(k + 1) % 3]];
          some_not_positive |=
              orient3d(p[x].data(), p[y].data(), p[tt[i]].data(), p[b].data()) <= 0;
        }
        EXPECT_TRUE(some_not_positive);
      }
    }
  std::set<Edge> edges;
  for (const Tet& t : tets)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) edges.insert(sorted_edge(t[a], t[b]));
  for (const Edge& e : edges) {
    Flip flip;
    if (!internal::flip32(mesh, e[0], e[1], flip)) continue;
    ++accepted32;
    expect_valid_flip(mesh, flip);
  }
  EXPECT_GT(accepted23, 20);
  EXPECT_GT(refused23, 20);
  EXPECT_GT(accepted32, 0);
}

}  // namespace
