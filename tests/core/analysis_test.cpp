#include "lastresort/analysis.h"

#include <gtest/gtest.h>

#include "meshcore_fixtures.h"

using namespace lastresort;

TEST(Analysis, NothingMissingWhenSurfaceMatches) {
  const auto m = meshcore_fixtures::cube5();
  EXPECT_TRUE(missing_faces(m.tets, m.surface).empty());
  EXPECT_TRUE(missing_edges(m.tets, m.surface).empty());
}

TEST(Analysis, KuhnCubeMissesTheFiveTetDiagonals) {
  // The 5-tet surface's diagonals 1-2 (z=0), 1-4 (y=0), 2-4 (x=0) are not Kuhn edges;
  // the six triangles using them are not Kuhn faces.
  const auto five = meshcore_fixtures::cube5();
  const auto six = meshcore_fixtures::cube6();
  std::vector<Index> expected;
  for (std::size_t f = 0; f < five.surface.size(); ++f) {
    const Tri s = five.surface[f];
    auto has = [&](Index v) { return s[0] == v || s[1] == v || s[2] == v; };
    if ((has(1) && has(2)) || (has(1) && has(4)) || (has(2) && has(4))) expected.push_back(Index(f));
  }
  ASSERT_EQ(expected.size(), 6u);
  EXPECT_EQ(missing_faces(six.tets, five.surface), expected);
  EXPECT_EQ(missing_edges(six.tets, five.surface), (std::vector<Edge>{{1, 2}, {1, 4}, {2, 4}}));
}

TEST(Analysis, OrientationIgnoredAndUnknownVerticesMissing) {
  const auto m = meshcore_fixtures::cube5();
  std::vector<Tri> surface = {{2, 1, 0}, {0, 1, 2}, {0, 1, 99}, {0, 1, 7}};
  EXPECT_EQ(missing_faces(m.tets, surface), (std::vector<Index>{2, 3}));
  EXPECT_EQ(missing_edges(m.tets, surface), (std::vector<Edge>{{0, 7}, {0, 99}, {1, 99}}));
}

TEST(Analysis, HugeVertexIds) {
  const auto five = meshcore_fixtures::cube5();
  const auto six = meshcore_fixtures::cube6();
  const Index shift = 2000000000;
  auto shifted = [&](auto items) {
    for (auto& item : items)
      for (auto& v : item) v += shift;
    return items;
  };
  EXPECT_EQ(missing_faces(shifted(six.tets), shifted(five.surface)), missing_faces(six.tets, five.surface));
  EXPECT_EQ(missing_edges(shifted(six.tets), shifted(five.surface)),
            shifted(missing_edges(six.tets, five.surface)));
  EXPECT_EQ(missing_faces(shifted(six.tets), five.surface).size(), 12u);  // nothing in common
}
