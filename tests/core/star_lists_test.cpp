// The work mesh's vertex stars (one pool, runs that move when they outgrow
// their room) against one std::vector per vertex, under random additions and
// removals, growth far past the initial room, copies and appended vertices.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "internal/star_lists.h"

namespace lastresort::internal {
namespace {

void expect_same(const StarLists& stars, const std::vector<std::vector<Index>>& oracle) {
  ASSERT_EQ(stars.size(), oracle.size());
  for (std::size_t v = 0; v < oracle.size(); ++v) {
    const auto span = stars[static_cast<Index>(v)];
    ASSERT_EQ(std::vector<Index>(span.begin(), span.end()), oracle[v]) << "vertex " << v;
  }
}

TEST(StarLists, AgreesWithOneVectorPerVertex) {
  std::mt19937 rng(3);
  const Index vertices = 50;
  std::vector<Tet> tets;
  for (Index t = 0; t < 200; ++t) {
    std::vector<Index> v(static_cast<std::size_t>(vertices));
    for (Index i = 0; i < vertices; ++i) v[i] = i;
    std::shuffle(v.begin(), v.end(), rng);
    tets.push_back({v[0], v[1], v[2], v[3]});
  }
  StarLists stars(tets, static_cast<std::size_t>(vertices));
  std::vector<std::vector<Index>> oracle(static_cast<std::size_t>(vertices));
  for (Index t = 0; t < static_cast<Index>(tets.size()); ++t)
    for (Index v : tets[t]) oracle[v].push_back(t);
  expect_same(stars, oracle);

  Index next_tet = static_cast<Index>(tets.size());
  for (int step = 0; step < 20000; ++step) {
    const Index v = static_cast<Index>(rng() % stars.size());
    auto& star = oracle[v];
    // Vertex 0 mostly grows: its star outgrows its room many times over.
    if (star.empty() || rng() % 3 != 0 || v == 0) {
      stars.add(v, next_tet);
      star.push_back(next_tet++);
    } else {
      const std::size_t k = rng() % star.size();
      stars.remove(v, star[k]);
      star[k] = star.back();
      star.pop_back();
    }
    if (step % 5000 == 0) {
      stars.add_vertex();
      oracle.emplace_back();
    }
  }
  expect_same(stars, oracle);
  oracle.back().clear();
  const Index last = static_cast<Index>(stars.size() - 1);
  while (!stars[last].empty()) stars.remove(last, *stars[last].begin());
  stars.remove_last_vertex();
  oracle.pop_back();
  expect_same(stars, oracle);

  StarLists copy = stars;  // packed, then changed on its own
  expect_same(copy, oracle);
  copy.add(1, next_tet);
  expect_same(stars, oracle);
  oracle[1].push_back(next_tet);
  expect_same(copy, oracle);
}

}  // namespace
}  // namespace lastresort::internal
