#include "internal/surface_twins.h"

#include <algorithm>

#include "internal/mesh_faces.h"

namespace lastresort::internal {

SurfaceRepeats find_repeats(const std::vector<Tri>& surface, const std::vector<char>& usable,
                            bool twins_allowed) {
  struct Key {
    Tri sorted;
    bool odd;
    Index face;
  };
  std::vector<Key> keys;
  keys.reserve(surface.size());
  for (std::size_t f = 0; f < surface.size(); ++f) {
    if (!usable[f]) continue;
    Tri s = surface[f];
    const bool odd = sort_triple(s[0], s[1], s[2]);
    keys.push_back({s, odd, static_cast<Index>(f)});
  }
  // Element-wise comparisons (std::array's == goes through memcmp).
  auto same = [](const Key& x, const Key& y) {
    return x.sorted[0] == y.sorted[0] && x.sorted[1] == y.sorted[1] && x.sorted[2] == y.sorted[2];
  };
  std::sort(keys.begin(), keys.end(), [](const Key& x, const Key& y) {
    if (x.sorted[0] != y.sorted[0]) return x.sorted[0] < y.sorted[0];
    if (x.sorted[1] != y.sorted[1]) return x.sorted[1] < y.sorted[1];
    if (x.sorted[2] != y.sorted[2]) return x.sorted[2] < y.sorted[2];
    return x.face < y.face;
  });
  SurfaceRepeats out;
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i + 1;
    while (j < keys.size() && same(keys[j], keys[i])) ++j;
    if (twins_allowed && j - i == 2 && keys[i].odd != keys[i + 1].odd)
      out.twins.push_back({keys[i].face, keys[i + 1].face});
    else
      for (std::size_t k = i + 1; k < j; ++k) out.duplicates.push_back(keys[k].face);
    i = j;
  }
  std::sort(out.duplicates.begin(), out.duplicates.end());
  std::sort(out.twins.begin(), out.twins.end());
  return out;
}

SurfaceTwins merge_surface_twins(const std::vector<Tri>& surface) {
  std::vector<char> distinct(surface.size());
  for (std::size_t f = 0; f < surface.size(); ++f) {
    const Tri& t = surface[f];
    distinct[f] = t[0] != t[1] && t[1] != t[2] && t[0] != t[2];  // degenerate: the check names it
  }
  SurfaceTwins out;
  out.input = &surface;
  const std::vector<std::array<Index, 2>> twins = find_repeats(surface, distinct, true).twins;
  out.pairs = static_cast<Index>(twins.size());
  if (out.pairs == 0) return out;
  std::vector<Index> second_of(surface.size(), -1);  // first copy → second copy, or -1
  std::vector<char> dropped(surface.size(), 0);
  for (const auto& [first, second] : twins) second_of[first] = second, dropped[second] = 1;
  out.merged.reserve(surface.size() - twins.size());
  for (Index f = 0; f < static_cast<Index>(surface.size()); ++f) {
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
