#include "internal/edge_winding.h"

#include <algorithm>
#include <array>

#include "lastresort/predicates.h"

namespace lastresort::internal {

namespace {

struct Wedge {
  Index t, x, y;  // the tet and its two vertices off the edge
  bool used;
};

// orient3d(a, b, x, y) of a positively oriented tet with these vertices: the
// parity of the permutation from the tet's own order, without arithmetic.
int sign_in_order(const Tet& tet, Index a, Index b, Index x, Index y) {
  const Index order[4] = {a, b, x, y};
  int position[4];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (tet[j] == order[i]) position[i] = j;
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) inversions += position[i] > position[j];
  return inversions % 2 == 0 ? 1 : -1;
}

// The tet of `ring` (around edge ab) where the fan turns back or passes again
// through the half-plane it started from, or -1.
Index fold_around(PointsView points, const std::vector<Tet>& tets, Index a, Index b,
                  std::vector<Wedge>& ring, std::vector<Index>& chain,
                  std::vector<Index>& chain_tets) {
  auto p = [&](Index v) { return points[v]; };
  // A boundary fan starts at the smallest apex that only one wedge has (a
  // ring at its first wedge's first apex).
  std::vector<Index>& apices = chain;  // scratch until the walk
  apices.clear();
  for (const Wedge& w : ring) apices.push_back(w.x), apices.push_back(w.y);
  std::sort(apices.begin(), apices.end());
  Index first = ring[0].x;
  for (std::size_t k = 0; k < apices.size();) {
    std::size_t e = k;
    while (e < apices.size() && apices[e] == apices[k]) ++e;
    if (e - k == 1) {
      first = apices[k];
      break;
    }
    k = e;
  }
  std::size_t start = 0;
  while (ring[start].x != first && ring[start].y != first) ++start;
  chain.assign(1, first);
  chain_tets.clear();
  Index at = first;
  for (std::size_t w = start;;) {
    ring[w].used = true;
    at = ring[w].x == at ? ring[w].y : ring[w].x;
    chain.push_back(at);
    chain_tets.push_back(ring[w].t);
    std::size_t next = ring.size();
    for (std::size_t k = 0; k < ring.size(); ++k)
      if (!ring[k].used && (ring[k].x == at || ring[k].y == at)) { next = k; break; }
    if (next == ring.size()) break;
    w = next;
  }
  for (const Wedge& r : ring)
    if (!r.used) return -1;  // not one fan or ring (a non-manifold edge): other checks' business
  const bool closed = chain.back() == chain.front();
  const std::size_t m = chain.size() - 1;  // wedges
  const Index c0 = chain[0];
  // The tets are positive (the others are skipped), so each wedge's turning
  // sense is its vertex order's parity.
  const int sense = sign_in_order(tets[chain_tets[0]], a, b, c0, chain[1]);
  // side[k] = orient(a, b, c0, c_k): where c_k is relative to c0's plane.
  int previous = sense;  // side of c_1
  for (std::size_t k = 1; k < m; ++k) {
    const Index c = chain[k], d = chain[k + 1];
    // Every wedge turns the same way.
    if (sign_in_order(tets[chain_tets[k]], a, b, c, d) != sense) return chain_tets[k];
    if (closed && k + 1 == m) break;  // the last wedge ends at c0
    const int next = orient3d(p(a), p(b), p(c0), p(d));
    // The wedge (c, d) holds c0's half-plane strictly inside: c0 after c and before d.
    if (-previous == sense && next == sense) return chain_tets[k];
    // d lies in c0's half-plane (not the opposite one, told apart by c1's plane).
    if (next == 0 && orient3d(p(a), p(b), p(chain[1]), p(d)) ==
                         orient3d(p(a), p(b), p(chain[1]), p(c0)))
      return chain_tets[k];
    previous = next;
  }
  return -1;
}

}  // namespace

std::vector<Index> tets_folding_around_edges(PointsView points, const std::vector<Tet>& tets,
                                             const std::vector<char>& skip) {
  // Tets by vertex (CSR), so each edge's tets are gathered locally instead of
  // sorting six entries per tet.
  const Index n = points.count;
  std::vector<Index> offsets(static_cast<std::size_t>(n) + 1, 0), incident;
  for (Index t = 0; t < static_cast<Index>(tets.size()); ++t)
    if (!skip[t])
      for (Index v : tets[t]) ++offsets[v + 1];
  for (Index v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
  incident.resize(offsets[n]);
  {
    std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
    for (Index t = 0; t < static_cast<Index>(tets.size()); ++t)
      if (!skip[t])
        for (Index v : tets[t]) incident[fill[v]++] = t;
  }
  std::vector<Index> bad;
  std::vector<std::pair<Index, Index>> around;  // (b, tet) for the edges (a, b), b > a
  std::vector<Wedge> ring;
  std::vector<Index> chain, chain_tets;
  for (Index a = 0; a < n; ++a) {
    around.clear();
    for (Index k = offsets[a]; k < offsets[a + 1]; ++k) {
      const Index t = incident[k];
      for (Index b : tets[t])
        if (b > a) around.push_back({b, t});
    }
    std::sort(around.begin(), around.end());
    for (std::size_t i = 0; i < around.size();) {
      std::size_t j = i;
      while (j < around.size() && around[j].first == around[i].first) ++j;
      const Index b = around[i].first;
      if (j - i >= 2) {
        ring.clear();
        for (std::size_t k = i; k < j; ++k) {
          Index off[2], m = 0;
          for (Index w : tets[around[k].second])
            if (w != a && w != b) off[m++] = w;
          ring.push_back({around[k].second, off[0], off[1], false});
        }
        const Index culprit = fold_around(points, tets, a, b, ring, chain, chain_tets);
        if (culprit >= 0) bad.push_back(culprit);
      }
      i = j;
    }
  }
  std::sort(bad.begin(), bad.end());
  bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
  return bad;
}

}  // namespace lastresort::internal
