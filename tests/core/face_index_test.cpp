// Θ's face table: every triangle found under any vertex order, absent ones
// not (with a table dense enough for long probe runs), the first of
// duplicates kept, and lookups against a std::map oracle.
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
  // Few vertices: many triangles share vertices, so keys collide in hash bits.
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

TEST(FaceIndex, EmptySurfaceHasNoFace) {
  EXPECT_EQ(FaceIndex().find({0, 1, 2}), -1);
  EXPECT_FALSE(FaceIndex(std::vector<Tri>{}).contains({0, 1, 2}));
}

}  // namespace
}  // namespace lastresort::internal
