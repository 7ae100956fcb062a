#include "lastresort/tet_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <tuple>

#include "internal/mesh_faces.h"
#include "internal/winding.h"
#include "lastresort/errors.h"
#include "meshcore_fixtures.h"

using namespace lastresort;
using meshcore_fixtures::cube5;
using meshcore_fixtures::cube6;
using meshcore_fixtures::kuhn_grid;

namespace {

std::vector<Tri> sorted_faces(std::vector<Tri> faces) {
  for (Tri& f : faces) f = sorted_face(f);
  std::sort(faces.begin(), faces.end());
  return faces;
}

// A cyclic rotation puts the smallest vertex first, keeping the orientation.
Tri canonical_rotation(Tri f) {
  while (f[0] > f[1] || f[0] > f[2]) f = {f[1], f[2], f[0]};
  return f;
}

}  // namespace

TEST(TetMesh, SortedFaceAndEdge) {
  EXPECT_EQ(sorted_face({5, 2, 9}), (Tri{2, 5, 9}));
  EXPECT_EQ(sorted_face({9, 5, 2}), (Tri{2, 5, 9}));
  EXPECT_EQ(sorted_edge(7, 3), (Edge{3, 7}));
  EXPECT_EQ(sorted_edge(3, 7), (Edge{3, 7}));
}

TEST(TetMesh, FaceAdjacencyOfFiveTetCube) {
  const auto m = cube5();
  const auto adj = face_adjacency(m.tets);
  ASSERT_EQ(adj.size(), 5u);
  // The central tet 0 touches every corner tet; each corner only the central one.
  std::vector<Index> central(adj[0].begin(), adj[0].end());
  std::sort(central.begin(), central.end());
  EXPECT_EQ(central, (std::vector<Index>{1, 2, 3, 4}));
  for (int t = 1; t < 5; ++t) {
    EXPECT_EQ(std::count(adj[t].begin(), adj[t].end(), -1), 3) << t;
    EXPECT_EQ(std::count(adj[t].begin(), adj[t].end(), 0), 1) << t;
    // The shared face is opposite the corner vertex (local index 0 before orienting).
    for (int i = 0; i < 4; ++i)
      if (adj[t][i] == 0) EXPECT_EQ(std::count(m.tets[0].begin(), m.tets[0].end(), m.tets[t][i]), 0);
  }
}

TEST(TetMesh, FaceAdjacencyIsSymmetricOnGrid) {
  const auto m = kuhn_grid(4);
  const auto adj = face_adjacency(m.tets);
  std::size_t boundary = 0;
  for (std::size_t t = 0; t < adj.size(); ++t)
    for (int i = 0; i < 4; ++i) {
      const Index n = adj[t][i];
      if (n < 0) { ++boundary; continue; }
      EXPECT_EQ(std::count(adj[n].begin(), adj[n].end(), Index(t)), 1);
    }
  EXPECT_EQ(boundary, 6u * 4 * 4 * 2);  // two triangles per boundary square
}

TEST(TetMesh, FaceAdjacencyThrowsForOversharedFace) {
  auto m = cube5();
  // A fourth point on the far side of face (1,2,4) of the corner tet 0: face (1,2,4)
  // is then in the central tet, the corner tet and this one.
  m.points.push_back({-1, -1, -1});
  m.tets.push_back(meshcore_fixtures::positive(m.points, {1, 2, 4, 8}));
  try {
    face_adjacency(m.tets);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_mesh);
    EXPECT_EQ(e.element_kind(), ElementKind::tet);
    EXPECT_EQ(e.elements(), (std::vector<std::vector<Index>>{{0}, {1}, {5}}));
  }
}

TEST(TetMesh, FaceAdjacencyThrowsForMisorientedFace) {
  auto m = cube5();
  std::swap(m.tets[3][0], m.tets[3][1]);  // tet 3 inverted: its face with tet 0 agrees in orientation
  try {
    face_adjacency(m.tets);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_mesh);
    EXPECT_EQ(e.elements(), (std::vector<std::vector<Index>>{{0}, {3}}));
  }
}

TEST(TetMesh, RepeatedVertexAndNegativeIndexThrow) {
  EXPECT_THROW(face_adjacency({{0, 1, 2, 3}, {0, 1, 1, 4}}), Error);
  try {
    all_faces({{0, 1, 2, 3}, {0, -1, 2, 4}});
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_argument);
    EXPECT_EQ(e.elements(), (std::vector<std::vector<Index>>{{1}}));
  }
}

TEST(TetMesh, BoundaryFacesAreTheOutwardCubeSurface) {
  const auto m = cube5();
  const auto faces = boundary_faces(m.tets);
  ASSERT_EQ(faces.size(), 12u);
  std::vector<Tri> oriented;
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const auto& f = faces[k];
    if (k > 0) EXPECT_LT(faces[k - 1].tet * 4 + faces[k - 1].local_face, f.tet * 4 + f.local_face);
    const auto& local = kTetFaces[f.local_face];
    const Tet& t = m.tets[f.tet];
    EXPECT_EQ(f.vertices, (Tri{t[local[0]], t[local[1]], t[local[2]]}));
    oriented.push_back(canonical_rotation(f.vertices));
  }
  std::vector<Tri> expected;
  for (const Tri& s : m.surface) expected.push_back(canonical_rotation(s));
  std::sort(oriented.begin(), oriented.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(oriented, expected);  // same triangles with the same (outward) orientation
}

TEST(TetMesh, InterfaceFacesOrientedFromSmallerMaterial) {
  const auto m = meshcore_fixtures::two_cubes();
  std::vector<Index> materials(10, 5);
  for (int t = 0; t < 5; ++t) materials[t] = 7;  // cube A has the larger id
  const auto faces = interface_faces(m.tets, materials);
  ASSERT_EQ(faces.size(), 2u);
  for (const auto& f : faces) {
    EXPECT_GE(f.tet, 5);  // from cube B (material 5)
    // Outward from B (x > 1) means the normal points to -x.
    const auto& p = m.points;
    const Tri& v = f.vertices;
    const double ny = (p[v[1]][1] - p[v[0]][1]) * (p[v[2]][2] - p[v[0]][2]) -
                      (p[v[1]][2] - p[v[0]][2]) * (p[v[2]][1] - p[v[0]][1]);
    EXPECT_LT(ny, 0);
  }
  EXPECT_TRUE(interface_faces(m.tets, std::vector<Index>(10, 1)).empty());
  EXPECT_TRUE(interface_faces(m.tets, {}).empty());
  EXPECT_THROW(interface_faces(m.tets, {1, 2}), Error);
}

TEST(TetMesh, AllFacesAndEdges) {
  const auto m = cube5();
  const auto faces = all_faces(m.tets);
  EXPECT_EQ(faces.size(), 16u);  // 12 boundary + 4 interior
  EXPECT_TRUE(std::is_sorted(faces.begin(), faces.end()));
  EXPECT_EQ(std::adjacent_find(faces.begin(), faces.end()), faces.end());
  for (const Tri& f : sorted_faces(m.surface)) EXPECT_TRUE(std::binary_search(faces.begin(), faces.end(), f));
  const auto edges = all_edges(m.tets);
  EXPECT_EQ(edges.size(), 18u);  // 12 cube edges + 6 face diagonals
  EXPECT_TRUE(std::is_sorted(edges.begin(), edges.end()));
  EXPECT_TRUE(std::binary_search(edges.begin(), edges.end(), Edge{1, 2}));
  EXPECT_FALSE(std::binary_search(edges.begin(), edges.end(), Edge{0, 7}));
  const auto kuhn = all_edges(cube6().tets);
  EXPECT_EQ(kuhn.size(), 19u);  // 12 + 6 diagonals + the long diagonal
  EXPECT_TRUE(std::binary_search(kuhn.begin(), kuhn.end(), Edge{0, 7}));
}

TEST(TetMesh, VertexTetsCsr) {
  const auto m = cube5();
  const auto vt = vertex_tets(m.tets, 9);  // one unused extra point
  ASSERT_EQ(vt.offsets.size(), 10u);
  EXPECT_EQ(vt.offsets.back(), 20);
  auto tets_of = [&](Index v) {
    return std::vector<Index>(vt.tet_ids.begin() + vt.offsets[v], vt.tet_ids.begin() + vt.offsets[v + 1]);
  };
  EXPECT_EQ(tets_of(0), (std::vector<Index>{1}));
  EXPECT_EQ(tets_of(1), (std::vector<Index>{0, 1, 2, 3}));
  EXPECT_EQ(tets_of(7), (std::vector<Index>{0, 2, 3, 4}));
  EXPECT_TRUE(tets_of(8).empty());
  EXPECT_THROW(vertex_tets(m.tets, 7), Error);
}

TEST(TetMesh, CheckConformityNamesProblems) {
  auto m = cube5();
  EXPECT_TRUE(check_conformity(m.tets, 8).ok());
  m.points.push_back({-1, -1, -1});
  auto bad = m.tets;
  bad.push_back(meshcore_fixtures::positive(m.points, {1, 2, 4, 8}));  // (1,2,4) in three tets
  std::swap(bad[3][0], bad[3][1]);                                      // tet 3 misoriented vs 0
  bad.push_back({0, 1, 2, 9});                                          // out of range
  bad.push_back({0, 1, 1, 2});                                          // repeated vertex
  const auto r = check_conformity(bad, 9);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.out_of_range_tets, (std::vector<Index>{6}));
  EXPECT_EQ(r.repeated_vertex_tets, (std::vector<Index>{7}));
  EXPECT_EQ(r.overshared_faces, (std::vector<Tri>{{1, 2, 4}}));
  EXPECT_EQ(r.misoriented_faces, (std::vector<Tri>{{1, 4, 7}}));
}

TEST(TetMesh, GridTopologyCounts) {
  // 20³ cubes · 6 = 48000 tets; checks Euler-style counts of the Kuhn grid.
  const int n = 20;
  const auto m = kuhn_grid(n);
  const auto adj = face_adjacency(m.tets);
  const auto faces = all_faces(m.tets);
  const auto edges = all_edges(m.tets);
  const long long T = 6LL * n * n * n;
  const long long boundary = 12LL * n * n;
  EXPECT_EQ(static_cast<long long>(faces.size()), (4 * T + boundary) / 2);
  // Euler: V − E + F − T = 1 for a ball.
  const long long V = static_cast<long long>(m.points.size());
  EXPECT_EQ(V - static_cast<long long>(edges.size()) + static_cast<long long>(faces.size()) - T, 1);
  EXPECT_TRUE(check_conformity(m.tets, static_cast<Index>(V)).ok());
}

TEST(TetMesh, FewTetsWithHugeVertexIdsUseCompactTables) {
  // A local patch with global ids from a huge range: same topology, shifted ids
  // (and no allocation proportional to the largest id).
  const auto m = cube5();
  const Index shift = 1500000000;
  std::vector<Tet> far = m.tets;
  for (Tet& t : far)
    for (Index& v : t) v += shift;
  EXPECT_EQ(face_adjacency(far), face_adjacency(m.tets));
  auto faces = all_faces(m.tets);
  for (Tri& f : faces)
    for (Index& v : f) v += shift;
  EXPECT_EQ(all_faces(far), faces);
  auto edges = all_edges(m.tets);
  for (Edge& e : edges)
    for (Index& v : e) v += shift;
  EXPECT_EQ(all_edges(far), edges);
  const auto boundary = boundary_faces(far);
  ASSERT_EQ(boundary.size(), 12u);
  EXPECT_GE(boundary[0].vertices[0], shift);
  auto bad = far;
  std::swap(bad[3][0], bad[3][1]);
  const auto r = check_conformity(bad, std::numeric_limits<Index>::max());
  EXPECT_EQ(r.misoriented_faces, (std::vector<Tri>{{1 + shift, 4 + shift, 7 + shift}}));
}

TEST(TetMesh, FaceTableIsTheSameOnAnyNumberOfThreads) {
  // 162,000 tets: enough for the table to be counted, filled and sorted by
  // several workers. Tets are shuffled so that buckets fill out of order.
  auto m = meshcore_fixtures::kuhn_grid(30);
  std::mt19937 rng(7);
  std::shuffle(m.tets.begin(), m.tets.end(), rng);
  const Index V = static_cast<Index>(m.points.size());
  const internal::FaceTable one = internal::build_face_table(m.tets, V, {}, 1);
  for (int threads : {2, 3, 8}) {
    const internal::FaceTable many = internal::build_face_table(m.tets, V, {}, threads);
    ASSERT_EQ(many.offsets, one.offsets) << threads;
    ASSERT_EQ(many.uses.size(), one.uses.size());
    for (std::size_t k = 0; k < one.uses.size(); ++k) {
      ASSERT_EQ(many.uses[k].b, one.uses[k].b);
      ASSERT_EQ(many.uses[k].c, one.uses[k].c);
      ASSERT_EQ(many.uses[k].code, one.uses[k].code);
    }
  }
  // Sorted by (b, c, tet, local) within each bucket; the packed fields round-trip.
  for (std::size_t a = 0; a + 1 < one.offsets.size(); ++a)
    for (std::size_t k = one.offsets[a] + 1; k < one.offsets[a + 1]; ++k) {
      const auto& x = one.uses[k - 1];
      const auto& y = one.uses[k];
      const auto kx = std::make_tuple(x.b, x.c, x.tet(), x.local());
      const auto ky = std::make_tuple(y.b, y.c, y.tet(), y.local());
      ASSERT_LT(kx, ky);
      const Tet& t = m.tets[y.tet()];
      Index f0 = t[kTetFaces[y.local()][0]], f1 = t[kTetFaces[y.local()][1]],
            f2 = t[kTetFaces[y.local()][2]];
      const bool odd = internal::sort_triple(f0, f1, f2);
      ASSERT_EQ(f0, static_cast<Index>(a));
      ASSERT_EQ(static_cast<std::uint32_t>(f1), y.b);
      ASSERT_EQ(static_cast<std::uint32_t>(f2), y.c);
      ASSERT_EQ(odd, y.odd());
    }
}

TEST(TetMesh, WindingNumbersAreTheSameWithAndWithoutTheGrid) {
  // Two nested cube surfaces over a 4³ Kuhn grid: the grid's own boundary and
  // that of its central 2³ block. Tets of the block wind twice, the others once.
  // Many tets at once use the (y, z) grid; one at a time, a scan per ray.
  const auto m = meshcore_fixtures::kuhn_grid(4);
  std::vector<Tet> inner;
  for (const Tet& t : m.tets)
    if (std::all_of(t.begin(), t.end(), [&](Index v) {
          for (int k = 0; k < 3; ++k)
            if (m.points[v][k] < 1 || m.points[v][k] > 3) return false;
          return true;
        }))
      inner.push_back(t);
  ASSERT_EQ(inner.size(), 48u);
  std::vector<Tri> shells;
  for (const auto& f : boundary_faces(m.tets)) shells.push_back(f.vertices);
  for (const auto& f : boundary_faces(inner)) shells.push_back(f.vertices);
  const std::vector<int> together = internal::tet_windings(view(m.points), m.tets, shells);
  ASSERT_EQ(together.size(), m.tets.size());
  int twice = 0;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const std::vector<int> alone = internal::tet_windings(view(m.points), {m.tets[t]}, shells);
    ASSERT_EQ(alone.size(), 1u);
    EXPECT_EQ(alone[0], together[t]) << "tet " << t;
    EXPECT_TRUE(together[t] == 1 || together[t] == 2) << together[t];
    twice += together[t] == 2;
  }
  EXPECT_EQ(twice, 48);
}
