// walled_part: the tets a cavity's seeds reach without crossing a wall (a
// surface triangle inside the cavity), on the three tets around an edge.
#include "internal/cavity_parts.h"

#include <gtest/gtest.h>

#include <utility>

#include "lastresort/predicates.h"
#include "work_mesh_fixture.h"

namespace {

using namespace lastresort;
using internal::CavityBuilder;
using internal::FaceIndex;
using internal::walled_part;

// Tets 0, 1, 2 around the edge ab: (a,b,p,q), (a,b,q,r), (a,b,r,p), so tets
// 0 and 1 share abq, 1 and 2 share abr, 2 and 0 share abp.
constexpr Index a = 0, b = 1, p = 2, q = 3, r = 4;
struct EdgeRing {
  std::vector<Point> points{{0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {-0.5, 0.9, 0}, {-0.5, -0.9, 0}};
  std::vector<Tet> tets;
  EdgeRing() {
    for (Tet t : {Tet{a, b, p, q}, Tet{a, b, q, r}, Tet{a, b, r, p}}) {
      if (orient3d(points[t[0]].data(), points[t[1]].data(), points[t[2]].data(),
                   points[t[3]].data()) < 0)
        std::swap(t[0], t[1]);
      tets.push_back(t);
    }
  }
};

std::vector<Index> part_of(const std::vector<Tri>& walls, std::vector<Index> seeds, bool* split) {
  const EdgeRing ring;
  const internal::WorkMesh mesh = lastresort::testing::work_mesh_of(ring.points, ring.tets);
  CavityBuilder builder(mesh);
  for (Index t = 0; t < 3; ++t) builder.add(t);
  const internal::Cavity cavity = builder.extract();
  std::vector<Index> reached;
  *split = walled_part(mesh, cavity, FaceIndex(walls), seeds.data(), seeds.size(), reached);
  return reached;
}

TEST(CavityParts, NoWallInsideIsTheWholeCavity) {
  bool split = true;
  part_of({}, {0}, &split);
  EXPECT_FALSE(split);
  // A surface triangle on the cavity's shell is no wall either.
  part_of({{a, p, q}}, {0}, &split);
  EXPECT_FALSE(split);
}

TEST(CavityParts, AWallThatDoesNotSeparateIsTheWholeCavity) {
  bool split = true;
  part_of({{a, b, q}}, {0}, &split);  // 0 reaches 1 the other way round the edge
  EXPECT_FALSE(split);
}

TEST(CavityParts, TwoWallsWallOffTheSeedsSide) {
  bool split = false;
  std::vector<Index> reached = part_of({{b, q, a}, {r, a, b}}, {0}, &split);
  ASSERT_TRUE(split);
  EXPECT_EQ(reached, (std::vector<Index>{0, 2}));
  reached = part_of({{a, b, q}, {a, b, r}}, {1}, &split);
  ASSERT_TRUE(split);
  EXPECT_EQ(reached, (std::vector<Index>{1}));
  // Seeds on both sides reach both parts: the whole cavity.
  part_of({{a, b, q}, {a, b, r}}, {1, 0}, &split);
  EXPECT_FALSE(split);
}

TEST(CavityParts, SeedsOutsideTheCavityReachNothing) {
  bool split = true;
  part_of({{a, b, q}, {a, b, r}}, {7}, &split);
  EXPECT_FALSE(split);
}

}  // namespace
