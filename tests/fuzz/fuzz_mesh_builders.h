// Meshes and shells built from fuzzer bytes for the cavity and recovery
// targets: a Delaunay tetrahedralization, changed by exact 2-3 flips into
// another valid triangulation, and the outward boundary of a subset of its
// tets (a closed surface, possibly pinched at edges or vertices).
#pragma once

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "fuzz_input.h"
#include "fuzz_oracle.h"
#include "lastresort/delaunay.h"
#include "lastresort/errors.h"
#include "lastresort/tet_mesh.h"

namespace fuzz {

using lastresort::Index;
using lastresort::Point;
using lastresort::Tet;
using lastresort::Tri;

// Delaunay of the points, or nothing when they have no tetrahedralization.
inline std::optional<std::vector<Tet>> triangulate(const std::vector<Point>& p) {
  try {
    return lastresort::delaunay(lastresort::view(p)).tets;
  } catch (const lastresort::Error& e) {
    check_error(e, "delaunay");
    return std::nullopt;
  }
}

inline Tet positive(const std::vector<Point>& p, Tet t) {
  if (exact_orient3d(p[t[0]].data(), p[t[1]].data(), p[t[2]].data(), p[t[3]].data()) < 0)
    std::swap(t[0], t[1]);
  return t;
}

// Up to `flips` exact 2-3 flips at faces picked by the bytes: the two tets at a
// face become three around the segment joining their apexes when that segment
// crosses the face's interior (so the union, and validity, are kept).
inline void random_flips(const std::vector<Point>& p, std::vector<Tet>& tets, Bytes& in, int flips) {
  for (int k = 0; k < flips && !tets.empty(); ++k) {
    const auto adjacency = lastresort::face_adjacency(tets);
    const std::size_t t = (in.byte() * 256u + in.byte()) % tets.size();
    const int i = in.byte() % 4;
    const Index u = adjacency[t][i];
    if (u < 0) continue;
    const Tet a = tets[t], b = tets[u];
    const auto& f = lastresort::kTetFaces[i];
    const Index x = a[f[0]], y = a[f[1]], z = a[f[2]], apex_a = a[i];
    Index apex_b = -1;
    for (Index v : b)
      if (v != x && v != y && v != z) apex_b = v;
    const auto o = [&](Index q, Index r) {
      return exact_orient3d(p[q].data(), p[r].data(), p[apex_a].data(), p[apex_b].data());
    };
    const int s0 = o(x, y), s1 = o(y, z), s2 = o(z, x);
    if (s0 == 0 || s0 != s1 || s1 != s2) continue;
    std::vector<Tet> next;
    for (std::size_t j = 0; j < tets.size(); ++j)
      if (j != t && j != static_cast<std::size_t>(u)) next.push_back(tets[j]);
    for (const auto& [q, r] : {std::pair{x, y}, std::pair{y, z}, std::pair{z, x}})
      next.push_back(positive(p, {q, r, apex_a, apex_b}));
    tets = std::move(next);
  }
}

// A non-empty subset of the tets: either any subset (one bit per tet) or a
// face-connected one grown from a seed tet (one bit per candidate neighbour).
inline std::vector<Tet> pick_tets(const std::vector<Tet>& tets, Bytes& in) {
  std::vector<char> chosen(tets.size(), 0);
  const std::uint8_t mode = in.byte();
  if (mode % 2 == 0) {
    for (std::size_t t = 0; t < tets.size(); ++t) chosen[t] = in.byte() % 2;
  } else {
    const auto adjacency = lastresort::face_adjacency(tets);
    std::vector<Index> queue = {static_cast<Index>(in.byte() % tets.size())};
    chosen[queue[0]] = 1;
    for (std::size_t k = 0; k < queue.size(); ++k)
      for (Index n : adjacency[queue[k]])
        if (n >= 0 && !chosen[n] && in.byte() % 3 != 0) {
          chosen[n] = 1;
          queue.push_back(n);
        }
  }
  std::vector<Tet> subset;
  for (std::size_t t = 0; t < tets.size(); ++t)
    if (chosen[t]) subset.push_back(tets[t]);
  if (subset.empty()) subset.push_back(tets[in.byte() % tets.size()]);
  return subset;
}

// Outward boundary triangles of a set of tets.
inline std::vector<Tri> boundary_of(const std::vector<Tet>& tets) {
  std::vector<Tri> shell;
  for (const auto& f : lastresort::boundary_faces(tets)) shell.push_back(f.vertices);
  return shell;
}

// Faces shared by two of the tets (sorted triples, ascending).
inline std::vector<Tri> interior_faces_of(const std::vector<Tet>& tets) {
  std::map<Tri, int> uses;
  for (const Tet& t : tets)
    for (const auto& f : lastresort::kTetFaces) ++uses[lastresort::sorted_face({t[f[0]], t[f[1]], t[f[2]]})];
  std::vector<Tri> interior;
  for (const auto& [face, n] : uses)
    if (n == 2) interior.push_back(face);
  return interior;
}

// Whether every edge of the triangle set is in exactly two triangles.
inline bool edge_manifold(const std::vector<Tri>& s) {
  std::map<std::pair<Index, Index>, int> uses;
  for (const Tri& t : s)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  for (const auto& [e, n] : uses)
    if (n != 2) return false;
  return true;
}

// Whether every vertex's link (of a consistently oriented, edge-manifold set)
// is one cycle: no vertex where two sheets are pinched together.
inline bool vertex_manifold(const std::vector<Tri>& s) {
  std::map<Index, std::vector<std::pair<Index, Index>>> link;
  for (const Tri& t : s)
    for (int k = 0; k < 3; ++k) link[t[k]].push_back({t[(k + 1) % 3], t[(k + 2) % 3]});
  for (const auto& [v, edges] : link) {
    // The link edges must form one cycle: walk it from the first edge.
    std::map<Index, Index> next;
    for (const auto& [a, b] : edges) next[a] = b;
    if (next.size() != edges.size()) return false;
    std::size_t steps = 0;
    Index at = edges.front().first;
    do {
      auto it = next.find(at);
      if (it == next.end()) return false;
      at = it->second;
      ++steps;
    } while (at != edges.front().first && steps <= edges.size());
    if (steps != edges.size()) return false;
  }
  return true;
}

inline std::set<Index> vertices_of(const std::vector<Tri>& s) {
  std::set<Index> v;
  for (const Tri& t : s) v.insert(t.begin(), t.end());
  return v;
}

// Whether point q lies in the closed tet t (exact).
inline bool in_closed_tet(const std::vector<Point>& p, const Tet& t, const Point& q) {
  for (int i = 0; i < 4; ++i) {
    const double* c[4] = {p[t[0]].data(), p[t[1]].data(), p[t[2]].data(), p[t[3]].data()};
    c[i] = q.data();
    if (exact_orient3d(c[0], c[1], c[2], c[3]) < 0) return false;
  }
  return true;
}

}  // namespace fuzz
