// Θ's face table: every triangle found under any vertex order, absent ones
// not (with vertices in many triangles, so runs are long), the first of
// duplicates kept, and lookups against a std::map oracle; vertices past the
// surface's (ghost and Steiner points) or negative are in no triangle.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "internal/face_index.h"

namespace lastresort::internal {
namespace {

Tri sorted(Tri t) {
  std::sort(t.begin(), t.end());
  return t;
}

TEST(FaceIndex, FindsEveryTriangleUnderAnyOrderAndNothingElse) {
  std::mt19937 rng(4);
  std::vector<Tri> surface;
  std::map<Tri, Index> oracle;
  // Few vertices: each is the smallest of many triangles.
  while (surface.size() < 3000) {
    Tri t{static_cast<Index>(rng() % 40), static_cast<Index>(rng() % 40),
          static_cast<Index>(rng() % 40)};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    oracle.emplace(sorted(t), static_cast<Index>(surface.size()));  // the first one stays
    surface.push_back(t);
  }
  const FaceIndex index(surface);
  for (Index a = 0; a < 40; ++a)
    for (Index b = 0; b < 40; ++b)
      for (Index c = 0; c < 40; ++c) {
        if (a == b || b == c || a == c) continue;
        const auto it = oracle.find(sorted({a, b, c}));
        const Index expected = it == oracle.end() ? -1 : it->second;
        ASSERT_EQ(index.find({a, b, c}), expected) << a << " " << b << " " << c;
        ASSERT_EQ(index.contains({c, a, b}), expected >= 0);
      }
}

TEST(FaceIndex, VerticesOutsideTheSurfaceAreInNoTriangle) {
  const FaceIndex index(std::vector<Tri>{{0, 1, 2}, {1, 2, 3}});
  EXPECT_EQ(index.find({3, 2, 1}), 1);
  EXPECT_EQ(index.find({1, 2, 4}), -1);
  EXPECT_EQ(index.find({4, 5, 6}), -1);
  EXPECT_EQ(index.find({-1, 1, 2}), -1);
}

// A triangle with a negative vertex is no triangle to look up; the others
// keep their surface indices.
TEST(FaceIndex, TrianglesWithANegativeVertexAreLeftOut) {
  const FaceIndex index(std::vector<Tri>{{-1, 1, 2}, {0, 1, 2}, {2, -5, 3}, {1, 2, 3}});
  EXPECT_EQ(index.find({0, 1, 2}), 1);
  EXPECT_EQ(index.find({3, 1, 2}), 3);
  EXPECT_EQ(index.find({-1, 1, 2}), -1);
  EXPECT_EQ(index.find({2, -5, 3}), -1);
}

TEST(FaceIndex, EmptySurfaceHasNoFace) {
  EXPECT_EQ(FaceIndex().find({0, 1, 2}), -1);
  EXPECT_FALSE(FaceIndex(std::vector<Tri>{}).contains({0, 1, 2}));
}

}  // namespace
}  // namespace lastresort::internal
