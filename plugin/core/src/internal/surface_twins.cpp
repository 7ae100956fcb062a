#include "internal/surface_twins.h"

#include <algorithm>

#include "internal/mesh_faces.h"

namespace lastresort::internal {

SurfaceTwins merge_surface_twins(const std::vector<Tri>& surface) {
  const Index n = static_cast<Index>(surface.size());
  struct Key {
    Tri sorted;
    bool odd;
    Index face;
  };
  std::vector<Key> keys;
  keys.reserve(surface.size());
  for (Index f = 0; f < n; ++f) {
    Tri s = surface[f];
    const bool odd = sort_triple(s[0], s[1], s[2]);
    if (s[0] == s[1] || s[1] == s[2]) continue;  // degenerate: the check names it
    keys.push_back({s, odd, f});
  }
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    return a.sorted != b.sorted ? a.sorted < b.sorted : a.face < b.face;
  });
  std::vector<Index> second_of(surface.size(), -1);  // first copy → second copy
  std::vector<char> dropped(surface.size(), 0);
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;
    while (j < keys.size() && keys[j].sorted == keys[i].sorted) ++j;
    if (j - i == 2 && keys[i].odd != keys[i + 1].odd) {
      second_of[keys[i].face] = keys[i + 1].face;
      dropped[keys[i + 1].face] = 1;
    }
    i = j;
  }
  SurfaceTwins out;
  out.input = &surface;
  out.pairs = static_cast<Index>(std::count(dropped.begin(), dropped.end(), 1));
  if (out.pairs == 0) return out;
  out.merged.reserve(surface.size() - out.pairs);
  for (Index f = 0; f < n; ++f) {
    if (dropped[f]) continue;
    out.merged.push_back(surface[f]);
    out.merged_kept.push_back(f);
    out.merged_twin.push_back(second_of[f]);
  }
  return out;
}

std::vector<Index> SurfaceTwins::to_input(const std::vector<Index>& merged_faces) const {
  std::vector<Index> out;
  out.reserve(merged_faces.size());
  for (Index m : merged_faces) {
    out.push_back(kept(m));
    if (twin(m) >= 0) out.push_back(twin(m));
  }
  std::sort(out.begin(), out.end());
  return out;
}

Error SurfaceTwins::to_input(const Error& e) const {
  if (!any() || e.element_kind() != ElementKind::face) return e;
  std::vector<std::vector<Index>> elements;
  for (const std::vector<Index>& element : e.elements()) {
    // Indices name one triangle each ({f}); vertex triples are left as they are.
    if (element.size() != 1 || element[0] < 0 ||
        element[0] >= static_cast<Index>(merged.size())) {
      elements.push_back(element);
      continue;
    }
    for (Index f : to_input({element[0]})) elements.push_back({f});
  }
  return Error(e.code(), e.what(), e.element_kind(), std::move(elements));
}

}  // namespace lastresort::internal
