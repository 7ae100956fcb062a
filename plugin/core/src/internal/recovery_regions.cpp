#include "internal/recovery_regions.h"
#include "internal/huge_pages.h"
#include "internal/face_index.h"
#include "internal/winding.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "lastresort/intersections.h"
#include "lastresort/predicates.h"
#include "lastresort/tet_mesh.h"

namespace lastresort::internal {

namespace {

Tri tet_face(const Tet& t, int i) {
  return {t[kTetFaces[i][0]], t[kTetFaces[i][1]], t[kTetFaces[i][2]]};
}

bool same_orientation(const Tri& x, const Tri& y) {
  for (int r = 0; r < 3; ++r)
    if (x[0] == y[r] && x[1] == y[(r + 1) % 3] && x[2] == y[(r + 2) % 3]) return true;
  return false;
}

}  // namespace

Regions flood_regions(const WorkMesh& mesh, const std::vector<Tri>& surface, Index first_ghost,
                      bool boundary_is_exterior) {
  Regions r;
  const Index n = static_cast<Index>(mesh.tets.size());
  reserve_huge(r.of_slot, static_cast<std::size_t>(n));
  r.of_slot.assign(n, -1);
  // Per tet slot: bit i set when face i is a Θ triangle; bit 4+i when the tet
  // is on its inner side. Found from the surface (one face lookup per Θ
  // triangle), not by hashing every face of every tet.
  std::vector<std::uint8_t> theta;
  reserve_huge(theta, static_cast<std::size_t>(n));
  theta.assign(n, 0);
  for (const Tri& s : surface) {
    FaceRef ref = mesh.find_face(s[0], s[1], s[2]);
    if (ref.tet < 0) continue;
    for (int side = 0; side < 2; ++side) {
      Index t = side == 0 ? ref.tet : mesh.adjacent[ref.tet][ref.local];
      if (t < 0) continue;
      int local = ref.local;
      if (side == 1) {
        for (int j = 0; j < 4; ++j)
          if (mesh.adjacent[t][j] == ref.tet) local = j;
      }
      theta[t] |= static_cast<std::uint8_t>(1u << local);
      if (same_orientation(tet_face(mesh.tets[t], local), s))
        theta[t] |= static_cast<std::uint8_t>(1u << (4 + local));
    }
  }
  // Union-find over the non-Θ faces, taking tets in slot order: the mesh
  // arrays are read in order and most neighbours are near in slot order (a
  // depth-first flood jumps through memory). Each set's root is its smallest
  // slot, so numbering roots in slot order numbers regions by their smallest
  // tet.
  std::vector<Index> parent;
  reserve_huge(parent, static_cast<std::size_t>(n));
  parent.resize(n);
  for (Index t = 0; t < n; ++t) parent[t] = t;
  auto root = [&](Index t) {
    while (parent[t] != t) t = parent[t] = parent[parent[t]];
    return t;
  };
  for (Index t = 0; t < n; ++t) {
    if (!mesh.alive(t)) continue;
    for (int i = 0; i < 4; ++i) {
      const Index nb = mesh.adjacent[t][i];
      if (nb < 0 || nb > t || (theta[t] & (1u << i))) continue;  // each shared face once
      const Index a = root(t), b = root(nb);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<char> reaches_outside, has_inner;  // per region
  for (Index t = 0; t < n; ++t) {
    if (!mesh.alive(t)) continue;
    const Index a = root(t);
    if (a == t) {
      r.of_slot[t] = r.count++;
      reaches_outside.push_back(0);
      has_inner.push_back(0);
    }
    const Index id = r.of_slot[t] = r.of_slot[a];
    bool outside = false;
    for (Index v : mesh.tets[t]) outside |= v >= first_ghost;
    for (int i = 0; i < 4 && boundary_is_exterior && !outside; ++i)
      outside = mesh.adjacent[t][i] < 0 && !(theta[t] & (1u << i));
    reaches_outside[id] |= outside;
    has_inner[id] |= (theta[t] >> 4) != 0;
  }
  for (Index id = 0; id < r.count; ++id) {
    r.exterior.push_back(reaches_outside[id] || !has_inner[id]);
    r.leaky.push_back(reaches_outside[id] && has_inner[id]);
  }
  return r;
}

std::vector<char> inside_by_rays(PointsView points, TetsView tets,
                                 const std::vector<Tri>& surface) {
  std::vector<char> inside(tets.size(), 0);
  if (surface.empty() || points.count == 0) return inside;
  const std::vector<int> winding = tet_windings(points, tets, surface);
  std::vector<char> decided(tets.size(), 0);
  for (std::size_t t = 0; t < tets.size(); ++t) {
    decided[t] = winding[t] != kUndecidedWinding;
    inside[t] = decided[t] && winding[t] > 0;
  }
  // Undecided tets (no representable interior point found): inherit from a
  // decided face neighbour across a face that is not on Θ.
  bool any_undecided = std::find(decided.begin(), decided.end(), 0) != decided.end();
  if (any_undecided) {
    const FaceIndex theta(surface);
    auto adj = face_adjacency(tets);
    for (int round = 0; round < 8; ++round) {
      bool changed = false;
      for (std::size_t t = 0; t < tets.size(); ++t) {
        if (decided[t]) continue;
        for (int i = 0; i < 4; ++i) {
          Index nb = adj[t][i];
          if (nb < 0 || !decided[nb]) continue;
          if (theta.contains(tet_face(tets[t], i))) continue;
          inside[t] = inside[nb];
          decided[t] = 1;
          changed = true;
          break;
        }
      }
      if (!changed) break;
    }
  }
  return inside;
}

}  // namespace lastresort::internal
