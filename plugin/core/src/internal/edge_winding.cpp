#include "internal/edge_winding.h"

#include <algorithm>
#include <array>

#include "lastresort/predicates.h"

namespace lastresort::internal {

std::vector<Index> tets_folding_around_edges(PointsView points, const std::vector<Tet>& tets,
                                             const std::vector<char>& skip) {
  // (edge, tet) for the six edges of every tet, grouped by edge.
  struct Use {
    Index a, b, t;
    bool operator<(const Use& o) const {
      return a != o.a ? a < o.a : b != o.b ? b < o.b : t < o.t;
    }
  };
  std::vector<Use> uses;
  uses.reserve(6 * tets.size());
  for (Index t = 0; t < static_cast<Index>(tets.size()); ++t) {
    if (skip[t]) continue;
    const Tet& v = tets[t];
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) uses.push_back({std::min(v[i], v[j]), std::max(v[i], v[j]), t});
  }
  std::sort(uses.begin(), uses.end());
  auto p = [&](Index v) { return points[v]; };

  std::vector<Index> bad;
  struct Wedge {
    Index t, x, y;  // the tet and its two vertices off the edge
    bool used;
  };
  std::vector<Wedge> ring;
  std::vector<Index> chain;  // apex sequence c_0, c_1, ...
  std::vector<Index> chain_tets;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b) ++j;
    const Index a = uses[i].a, b = uses[i].b;
    ring.clear();
    for (std::size_t k = i; k < j; ++k) {
      const Tet& v = tets[uses[k].t];
      Index off[2], n = 0;
      for (Index w : v)
        if (w != a && w != b) off[n++] = w;
      ring.push_back({uses[k].t, off[0], off[1], false});
    }
    i = j;
    if (ring.size() < 2) continue;
    // Start a boundary fan at a wedge with an apex no other wedge has.
    auto count = [&](Index x) {
      int c = 0;
      for (const Wedge& w : ring) c += (w.x == x) + (w.y == x);
      return c;
    };
    std::size_t start = 0;
    Index first = ring[0].x;
    for (std::size_t k = 0; k < ring.size(); ++k) {
      if (count(ring[k].x) == 1) { start = k, first = ring[k].x; break; }
      if (count(ring[k].y) == 1) { start = k, first = ring[k].y; break; }
    }
    chain.assign(1, first);
    chain_tets.clear();
    Index at = first;
    std::size_t w = start;
    bool broken = false;
    while (true) {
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
    for (const Wedge& r : ring) broken = broken || !r.used;
    if (broken) continue;  // not one fan or ring (a non-manifold edge): other checks' business
    const bool closed = chain.back() == chain.front();
    // One turning sense along the chain.
    const Index c0 = chain[0];
    const int sense = orient3d(p(a), p(b), p(chain[0]), p(chain[1]));
    if (sense == 0) continue;  // a flat tet: reported as not positive
    Index culprit = -1;
    for (std::size_t k = 0; k + 1 < chain.size() && culprit < 0; ++k)
      if (orient3d(p(a), p(b), p(chain[k]), p(chain[k + 1])) != sense) culprit = chain_tets[k];
    // Passing again through the half-plane of (a, b) toward c0: an apex in it,
    // or a later wedge containing it strictly. The plane through (a, b, c1)
    // tells c0's half-plane from the opposite one.
    const int c0_side = orient3d(p(a), p(b), p(chain[1]), p(c0));
    const std::size_t last = closed ? chain.size() - 2 : chain.size() - 1;  // last wedge ends at c0 when closed
    for (std::size_t k = 1; k < chain.size() && culprit < 0; ++k) {
      const Index c = chain[k];
      if (closed && k == chain.size() - 1) break;  // back at c0
      if (orient3d(p(a), p(b), p(c0), p(c)) == 0 && k > 1 &&
          orient3d(p(a), p(b), p(chain[1]), p(c)) == c0_side)
        culprit = chain_tets[k - 1];
      if (k <= last && k + 1 < chain.size() && !(closed && k + 1 == chain.size() - 1) &&
          orient3d(p(a), p(b), p(c), p(c0)) == sense &&
          orient3d(p(a), p(b), p(c0), p(chain[k + 1])) == sense)
        culprit = chain_tets[k];
    }
    if (culprit >= 0) bad.push_back(culprit);
  }
  std::sort(bad.begin(), bad.end());
  bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
  return bad;
}

}  // namespace lastresort::internal
