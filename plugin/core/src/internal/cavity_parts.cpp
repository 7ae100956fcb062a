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
  // Position of a tet in the sorted cavity list, or tets.size() if not in it.
  auto position = [&](Index t) {
    const auto it = std::lower_bound(tets.begin(), tets.end(), t);
    return it != tets.end() && *it == t ? static_cast<std::size_t>(it - tets.begin()) : tets.size();
  };
  std::vector<char> seen(tets.size(), 0);
  reached.clear();
  for (std::size_t k = 0; k < seed_count; ++k) {
    const std::size_t at = position(seeds[k]);
    if (at < tets.size() && !seen[at]) seen[at] = 1, reached.push_back(seeds[k]);
  }
  // Flood over the cavity's tets, the list itself as the work queue.
  for (std::size_t k = 0; k < reached.size(); ++k) {
    const Tet& t = mesh.tets[reached[k]];
    for (int i = 0; i < 4; ++i) {
      const Index n = mesh.adjacent[reached[k]][i];
      const std::size_t at = n < 0 ? tets.size() : position(n);
      if (at == tets.size() || seen[at]) continue;
      if (walls.contains({t[kTetFaces[i][0]], t[kTetFaces[i][1]], t[kTetFaces[i][2]]})) continue;
      seen[at] = 1;
      reached.push_back(n);
    }
  }
  if (reached.empty() || reached.size() == tets.size()) return false;
  std::sort(reached.begin(), reached.end());
  return true;
}

}  // namespace lastresort::internal
