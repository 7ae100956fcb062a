#include "internal/face_index.h"

#include <algorithm>

namespace lastresort::internal {

FaceIndex::FaceIndex(const std::vector<Tri>& surface) {
  Index vertex_bound = 0;
  for (const Tri& t : surface)
    for (Index v : t) vertex_bound = std::max(vertex_bound, v + 1);
  // A counting sort by smallest vertex, stable: each run stays in surface order,
  // so find() meets the first of repeated triangles first. A triangle with a
  // negative vertex is left out: find() answers -1 for such keys anyway.
  first_.assign(static_cast<std::size_t>(vertex_bound) + 1, 0);
  for (const Tri& t : surface) {
    const Index smallest = sorted_face(t)[0];
    if (smallest >= 0) ++first_[static_cast<std::size_t>(smallest) + 1];
  }
  for (std::size_t v = 1; v < first_.size(); ++v) first_[v] += first_[v - 1];
  others_.resize(static_cast<std::size_t>(first_.back()));
  std::vector<Index> next(first_.begin(), first_.end() - 1);
  for (Index f = 0; f < static_cast<Index>(surface.size()); ++f) {
    const Tri key = sorted_face(surface[f]);
    if (key[0] >= 0) others_[next[key[0]]++] = {key[1], key[2], f};
  }
}

}  // namespace lastresort::internal
