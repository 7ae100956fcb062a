// Determinism of fill_cavity and recover_boundary: the same input twice gives
// the same output (node budgets only, no time budget).
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "lastresort/boundary_recovery.h"
#include "lastresort/cavity_search.h"
#include "lastresort/delaunay.h"
#include "lastresort/improve.h"
#include "lastresort/tet_mesh.h"
#include "meshcore_fixtures.h"
#include "recovery_test_check.h"

namespace {

using namespace lastresort;

// A jittered 4×4×4 lattice and, as Θ, the boundary of a random subset of the
// tets of the same lattice split into Kuhn tets (different diagonals from
// Delaunay's, so faces are missing).
struct Input {
  std::vector<Point> points;
  std::vector<Tet> delaunay_tets;
  std::vector<Tri> surface;
};

// `cells` cubes per side; the surface bounds a 2×2×1 box of cubes (3) or the
// cubes not on the lattice's outer layer (more).
Input jittered_input(unsigned seed, int cells = 3) {
  const meshcore_fixtures::Mesh grid = meshcore_fixtures::kuhn_grid(cells);
  Input in;
  in.points = grid.points;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (Point& p : in.points)
    for (double& c : p) c += jitter(rng);
  // Jitter keeps each Kuhn tet positive (0.02 is far below the lattice's margins).
  std::vector<Tet> box;
  for (const Tet& t : grid.tets) {
    Point c{0, 0, 0};
    for (Index v : t)
      for (int k = 0; k < 3; ++k) c[k] += grid.points[v][k] / 4;
    // The unit cube holding the tet: a 2×2×1 box of whole cubes.
    const int cx = static_cast<int>(c[0]), cy = static_cast<int>(c[1]), cz = static_cast<int>(c[2]);
    const bool inner = cx >= 1 && cy >= 1 && cz >= 1 && cx < cells - 1 && cy < cells - 1 &&
                       cz < cells - 1;
    if (cells == 3 ? cx <= 1 && cy >= 1 && cz == 1 : inner) box.push_back(t);
  }
  for (const BoundaryFace& f : boundary_faces(box)) in.surface.push_back(f.vertices);
  in.delaunay_tets = delaunay(view(in.points)).tets;
  return in;
}

TEST(DeterminismRecovery, RecoverBoundaryTwiceIsIdentical) {
  const Input in = jittered_input(5);
  RecoveryOptions options;
  options.total_node_budget = 200000;
  const RecoveryResult a = recover_boundary(view(in.points), in.delaunay_tets, in.surface, {}, options);
  const RecoveryResult b = recover_boundary(view(in.points), in.delaunay_tets, in.surface, {}, options);
  EXPECT_GT(a.missing_faces_before, 0);
  recovery_check::expect_same_recovery(a, b);
}

// Cavities of far-apart faces are searched on several threads; the output may
// depend on nothing but the input.
TEST(DeterminismRecovery, RecoverBoundaryIsTheSameOnOneTwoAndFourThreads) {
  const Input in = jittered_input(7, 8);
  RecoveryOptions options;
  options.threads = 1;
  const RecoveryResult one = recover_boundary(view(in.points), in.delaunay_tets, in.surface, {}, options);
  ASSERT_GT(one.missing_faces_before, 64);  // more than one batch
  EXPECT_EQ(one.missing_faces_after, 0);
  EXPECT_TRUE(one.valid);
  for (int threads : {2, 4}) {
    options.threads = threads;
    const RecoveryResult r = recover_boundary(view(in.points), in.delaunay_tets, in.surface, {}, options);
    SCOPED_TRACE(std::to_string(threads) + " threads");
    recovery_check::expect_same_recovery(r, one);
  }
}

TEST(DeterminismRecovery, ImproveQualityIsTheSameOnOneTwoAndFourThreads) {
  const Input in = jittered_input(7, 8);
  const RecoveryResult recovered =
      recover_boundary(view(in.points), in.delaunay_tets, in.surface, {}, {});
  ASSERT_TRUE(recovered.valid);
  ImproveOptions options;
  options.threshold = 0.5;
  options.threads = 1;
  const ImproveResult one =
      improve_quality(view(recovered.points), recovered.tets, in.surface, recovered.materials, options);
  EXPECT_GT(one.improved_elements, 64);  // more than one batch of refills
  EXPECT_TRUE(one.valid);
  for (int threads : {2, 4}) {
    options.threads = threads;
    const ImproveResult r = improve_quality(view(recovered.points), recovered.tets, in.surface,
                                            recovered.materials, options);
    EXPECT_EQ(r.tets, one.tets) << threads << " threads";
    EXPECT_EQ(r.materials, one.materials);
    EXPECT_EQ(r.nodes, one.nodes);
    EXPECT_EQ(r.improved_elements, one.improved_elements);
  }
}

TEST(DeterminismRecovery, FillCavityTwiceIsIdentical) {
  // The cube with its centre and the midpoints of two faces as free points.
  std::vector<Point> p = meshcore_fixtures::cube_points();
  p.push_back({0.5, 0.5, 0.5});
  p.push_back({0.5, 0.45, 0.2});
  const std::vector<Tri> shell = meshcore_fixtures::cube5().surface;
  for (bool optimize : {false, true}) {
    CavityOptions options;
    options.optimize = optimize;
    options.node_budget = 50000;
    const CavityResult a = fill_cavity(view(p), shell, {}, {8, 9}, options);
    const CavityResult b = fill_cavity(view(p), shell, {}, {8, 9}, options);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.tets, b.tets);
    EXPECT_EQ(a.nodes, b.nodes);
    EXPECT_EQ(a.min_quality, b.min_quality);
    EXPECT_EQ(a.mean_quality, b.mean_quality);
  }
}

}  // namespace
