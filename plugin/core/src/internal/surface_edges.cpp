#include "internal/surface_edges.h"

#include <algorithm>

namespace lastresort::internal {

SurfaceEdges surface_edges(const std::vector<Tri>& surface, Index vertex_bound,
                           const std::vector<char>& usable) {
  auto included = [&](std::size_t f) { return usable.empty() || usable[f]; };
  SurfaceEdges edges;
  std::vector<std::size_t>& offsets = edges.offsets;
  offsets.assign(static_cast<std::size_t>(vertex_bound) + 1, 0);
  for (std::size_t f = 0; f < surface.size(); ++f)
    if (included(f))
      for (int k = 0; k < 3; ++k) ++offsets[std::min(surface[f][k], surface[f][(k + 1) % 3]) + 1];
  for (std::size_t v = 1; v < offsets.size(); ++v) offsets[v] += offsets[v - 1];
  edges.uses.resize(offsets.back());
  std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
  for (std::size_t f = 0; f < surface.size(); ++f) {
    if (!included(f)) continue;
    for (int k = 0; k < 3; ++k) {
      const Index from = surface[f][k], to = surface[f][(k + 1) % 3];
      const Index lo = std::min(from, to), hi = std::max(from, to);
      edges.uses[fill[lo]++].key = static_cast<std::uint64_t>(hi) << 32 |
                                   static_cast<std::uint64_t>(f) << 1 | (from > to ? 1u : 0u);
    }
  }
  for (Index a = 0; a < vertex_bound; ++a)
    std::sort(edges.uses.begin() + offsets[a], edges.uses.begin() + offsets[a + 1],
              [](const SurfaceEdgeUse& x, const SurfaceEdgeUse& y) { return x.key < y.key; });
  return edges;
}

}  // namespace lastresort::internal
