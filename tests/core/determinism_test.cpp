// Determinism: the same input gives the same output, bit for bit, and a
// permuted input gives the same triangulation up to the relabelling (for input
// in general position, where the Delaunay triangulation is unique without
// symbolic perturbation).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>
#include <vector>

#include "lastresort/delaunay.h"
#include "lastresort/validate.h"

namespace {

using namespace lastresort;

std::vector<Point> random_points(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Point> p(n);
  for (Point& q : p) q = {u(rng), u(rng), u(rng)};
  return p;
}

// Tets as sorted vertex sets (every tet is positive, so orientation is implied).
std::set<Tet> tet_set(const std::vector<Tet>& tets) {
  std::set<Tet> s;
  for (Tet t : tets) {
    std::sort(t.begin(), t.end());
    s.insert(t);
  }
  return s;
}

TEST(Determinism, DelaunaySameInputTwiceIsIdentical) {
  const std::vector<Point> p = random_points(3000, 1);
  for (unsigned seed : {0u, 7u}) {
    DelaunayOptions options;
    options.seed = seed;
    const DelaunayResult a = delaunay(view(p), options);
    const DelaunayResult b = delaunay(view(p), options);
    EXPECT_EQ(a.tets, b.tets) << "seed " << seed;  // same tets in the same order and rotation
    EXPECT_EQ(a.duplicates, b.duplicates);
  }
}

TEST(Determinism, DelaunayOfADegenerateLatticeTwiceIsIdentical) {
  // Cospherical and coplanar everywhere, with duplicates: the symbolic
  // perturbation and duplicate removal must not depend on anything but input.
  std::vector<Point> p;
  for (int z = 0; z < 5; ++z)
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 5; ++x) p.push_back({double(x), double(y), double(z)});
  for (int k = 0; k < 20; ++k) p.push_back(p[(k * 37) % 125]);
  const DelaunayResult a = delaunay(view(p));
  const DelaunayResult b = delaunay(view(p));
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.duplicates, b.duplicates);
  EXPECT_EQ(a.duplicates.size(), 20u);
  EXPECT_TRUE(validate(view(p), a.tets, {}).valid());
}

TEST(Determinism, DelaunayIndependentOfInputOrderForGeneralPosition) {
  const std::vector<Point> p = random_points(2000, 2);
  const DelaunayResult reference = delaunay(view(p));
  std::mt19937 rng(3);
  for (int round = 0; round < 3; ++round) {
    std::vector<Index> perm(p.size());  // new position i holds old point perm[i]
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    std::vector<Point> q(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) q[i] = p[perm[i]];
    DelaunayOptions options;
    options.seed = static_cast<unsigned>(round);
    std::vector<Tet> back = delaunay(view(q), options).tets;
    for (Tet& t : back)
      for (Index& v : t) v = perm[v];  // relabel to the original indices
    EXPECT_EQ(tet_set(back), tet_set(reference.tets)) << "round " << round;
  }
}

TEST(Determinism, DelaunayIndependentOfSeedForGeneralPosition) {
  const std::vector<Point> p = random_points(1500, 4);
  const std::set<Tet> reference = tet_set(delaunay(view(p)).tets);
  for (unsigned seed : {1u, 2u, 12345u}) {
    DelaunayOptions options;
    options.seed = seed;
    EXPECT_EQ(tet_set(delaunay(view(p), options).tets), reference) << "seed " << seed;
  }
}

}  // namespace
