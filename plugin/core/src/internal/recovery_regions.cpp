#include "internal/recovery_regions.h"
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
  r.of_slot.assign(n, -1);
  // Per tet slot: bit i set when face i is a Θ triangle; bit 4+i when the tet
  // is on its inner side. Found from the surface (one face lookup per Θ
  // triangle), not by hashing every face of every tet.
  std::vector<std::uint8_t> theta(n, 0);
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
  std::vector<Index> stack;
  for (Index seed = 0; seed < n; ++seed) {
    if (!mesh.alive(seed) || r.of_slot[seed] >= 0) continue;
    const Index id = r.count++;
    bool exterior = false, inner = false;
    r.of_slot[seed] = id;
    stack.push_back(seed);
    while (!stack.empty()) {
      Index t = stack.back();
      stack.pop_back();
      const Tet& tt = mesh.tets[t];
      for (Index v : tt)
        if (v >= first_ghost) exterior = true;
      if (theta[t] >> 4) inner = true;
      for (int i = 0; i < 4; ++i) {
        if (theta[t] & (1u << i)) continue;  // Θ separates regions
        Index nb = mesh.adjacent[t][i];
        if (nb < 0) {
          if (boundary_is_exterior) exterior = true;
          continue;
        }
        if (r.of_slot[nb] < 0) {
          r.of_slot[nb] = id;
          stack.push_back(nb);
        }
      }
    }
    r.exterior.push_back(exterior || !inner);
    r.leaky.push_back(exterior && inner);
  }
  return r;
}

std::vector<char> inside_by_rays(PointsView points, const std::vector<Tet>& tets,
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
    FaceIndex theta = index_faces(surface);
    auto adj = face_adjacency(tets);
    for (int round = 0; round < 8; ++round) {
      bool changed = false;
      for (std::size_t t = 0; t < tets.size(); ++t) {
        if (decided[t]) continue;
        for (int i = 0; i < 4; ++i) {
          Index nb = adj[t][i];
          if (nb < 0 || !decided[nb]) continue;
          if (theta.count(sorted_face(tet_face(tets[t], i)))) continue;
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
