// fill_mesh_cavity skips the shell checks for cavities cut from a valid mesh:
// on such cavities its answer is fill_cavity's, and extract marks a shell
// with a non-manifold edge as not closed_manifold.
#include "internal/mesh_cavity.h"

#include <gtest/gtest.h>

#include <random>

#include "internal/carving.h"
#include "lastresort/delaunay.h"
#include "work_mesh_fixture.h"

namespace {

using namespace lastresort;
using internal::CavityBuilder;
using internal::WorkMesh;

TEST(MeshCavity, SameFillsAsTheCheckedSearchOnVertexStars) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> points(400);
  for (Point& p : points) p = {u(rng), u(rng), u(rng)};
  WorkMesh mesh = lastresort::testing::work_mesh_of(points, delaunay(view(points)).tets);
  CavityBuilder builder(mesh);
  int compared = 0;
  for (Index v = 0; v < static_cast<Index>(points.size()); v += 11) {
    builder.clear();
    builder.add_vertex_star(v);
    builder.grow_layer();
    const internal::Cavity cavity = builder.extract_manifold();
    if (!cavity.closed_manifold) continue;
    for (bool optimize : {false, true}) {
      CavityOptions options;
      options.optimize = optimize;
      options.node_budget = 3000;
      const CavityResult checked =
          fill_cavity(view(points), cavity.shell, {}, cavity.free_points, options);
      const CavityResult trusted =
          internal::fill_mesh_cavity(view(points), cavity.shell, {}, cavity.free_points, options);
      EXPECT_EQ(trusted.status, checked.status);
      EXPECT_EQ(trusted.tets, checked.tets);
      EXPECT_EQ(trusted.nodes, checked.nodes);
      ++compared;
    }
  }
  EXPECT_GT(compared, 40);
}

// Two tets sharing only an edge: that edge is in four shell faces.
TEST(MeshCavity, ShellWithANonManifoldEdgeIsNotClosedManifold) {
  const std::vector<Point> points = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, 0.5, 1},
                                     {0.5, -1, 0}, {0.5, -0.5, -1}};
  const std::vector<Tet> tets = delaunay(view(points)).tets;
  WorkMesh mesh = lastresort::testing::work_mesh_of(points, tets);
  // Two tets of the edge (0, 1) that share no face.
  std::vector<Index> ring;
  for (Index t = 0; t < static_cast<Index>(tets.size()); ++t) {
    int has = 0;
    for (Index v : tets[t]) has += v == 0 || v == 1;
    if (has == 2) ring.push_back(t);
  }
  for (std::size_t i = 0; i < ring.size(); ++i)
    for (std::size_t j = i + 1; j < ring.size(); ++j) {
      bool adjacent = false;
      for (Index n : mesh.adjacent[ring[i]]) adjacent = adjacent || n == ring[j];
      if (adjacent) continue;
      CavityBuilder builder(mesh);
      builder.add(ring[i]);
      builder.add(ring[j]);
      const internal::Cavity cavity = builder.extract();
      EXPECT_FALSE(cavity.nonmanifold_edges.empty());
      EXPECT_FALSE(cavity.closed_manifold);
      return;
    }
  FAIL() << "the points must give two tets of the edge without a shared face";
}

}  // namespace
