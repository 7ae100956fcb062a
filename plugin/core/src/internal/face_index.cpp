#include "internal/face_index.h"

#include <algorithm>

namespace lastresort::internal {

FaceIndex::FaceIndex(const std::vector<Tri>& surface) {
  Index vertex_bound = 0;
  for (const Tri& t : surface)
    for (Index v : t) vertex_bound = std::max(vertex_bound, v + 1);
  // A counting sort by smallest vertex, stable: each run stays in surface order,
  // so find() meets the first of repeated triangles first.
  first_.assign(static_cast<std::size_t>(vertex_bound) + 1, 0);
  for (const Tri& t : surface) ++first_[static_cast<std::size_t>(sorted_face(t)[0]) + 1];
  for (std::size_t v = 1; v < first_.size(); ++v) first_[v] += first_[v - 1];
  others_.resize(surface.size());
  std::vector<Index> next(first_.begin(), first_.end() - 1);
  for (Index f = 0; f < static_cast<Index>(surface.size()); ++f) {
    const Tri key = sorted_face(surface[f]);
    others_[next[key[0]]++] = {key[1], key[2], f};
  }
}

}  // namespace lastresort::internal
