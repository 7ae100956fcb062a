#include "internal/cavity_parts.h"

#include <algorithm>

namespace lastresort::internal {

bool walled_part(const WorkMesh& mesh, const Cavity& cavity, const FaceIndex& walls,
                 const Index* seeds, std::size_t seed_count, std::vector<Index>& reached) {
  const std::vector<Index>& tets = cavity.tets;
  // Without a wall inside, the part is the whole cavity (most cavities).
  const bool walled = std::any_of(cavity.interior_faces.begin(), cavity.interior_faces.end(),
                                  [&](const Tri& f) { return walls.contains(f); });
  if (!walled) return false;
  auto in_cavity = [&](Index t) { return std::binary_search(tets.begin(), tets.end(), t); };
  reached.clear();
  for (std::size_t k = 0; k < seed_count; ++k)
    if (in_cavity(seeds[k])) reached.push_back(seeds[k]);
  std::sort(reached.begin(), reached.end());
  reached.erase(std::unique(reached.begin(), reached.end()), reached.end());
  // Flood over the cavity's tets, the list itself as the work queue; a small
  // sorted copy answers "already reached" (cavities have at most hundreds of tets).
  std::vector<Index> seen = reached;
  for (std::size_t k = 0; k < reached.size(); ++k) {
    const Tet& t = mesh.tets[reached[k]];
    for (int i = 0; i < 4; ++i) {
      const Index n = mesh.adjacent[reached[k]][i];
      if (n < 0 || !in_cavity(n) || std::binary_search(seen.begin(), seen.end(), n)) continue;
      if (walls.contains({t[kTetFaces[i][0]], t[kTetFaces[i][1]], t[kTetFaces[i][2]]})) continue;
      reached.push_back(n);
      seen.insert(std::upper_bound(seen.begin(), seen.end(), n), n);
    }
  }
  if (reached.empty() || reached.size() == tets.size()) return false;
  std::sort(reached.begin(), reached.end());
  return true;
}

}  // namespace lastresort::internal
