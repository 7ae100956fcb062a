#include "lastresort/analysis.h"

#include <algorithm>

#include "internal/mesh_faces.h"

namespace lastresort {

namespace {

// Tets with a repeated vertex have no proper faces or edges: they cannot
// provide a surface triangle, so they are left out of the tables.
std::vector<char> degenerate_tets(TetsView tets) {
  std::vector<char> skip(tets.size(), 0);
  for (std::size_t t = 0; t < tets.size(); ++t) {
    const Tet& v = tets[t];
    skip[t] = v[0] == v[1] || v[0] == v[2] || v[0] == v[3] || v[1] == v[2] || v[1] == v[3] ||
              v[2] == v[3];
  }
  return skip;
}

}  // namespace

std::vector<Index> missing_faces(TetsView tets, const std::vector<Tri>& surface) {
  const Index bound = internal::vertex_bound_of(tets);
  const internal::FaceTable table = internal::build_face_table(tets, bound, degenerate_tets(tets));
  std::vector<Index> missing;
  for (std::size_t f = 0; f < surface.size(); ++f) {
    Tri key = surface[f];
    internal::sort_triple(key[0], key[1], key[2]);
    const auto [first, last] = table.find(key);
    if (first == last) missing.push_back(static_cast<Index>(f));
  }
  return missing;
}

std::vector<Edge> missing_edges(TetsView tets, const std::vector<Tri>& surface) {
  const Index bound = internal::vertex_bound_of(tets);
  const internal::EdgeTable table = internal::build_edge_table(tets, bound);
  std::vector<Edge> edges;
  edges.reserve(surface.size() * 3);
  for (const Tri& t : surface)
    for (int k = 0; k < 3; ++k) {
      const Index a = t[k], b = t[(k + 1) % 3];
      if (a != b) edges.push_back(a < b ? Edge{a, b} : Edge{b, a});
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  edges.erase(std::remove_if(edges.begin(), edges.end(),
                             [&](const Edge& e) { return table.contains(e[0], e[1]); }),
              edges.end());
  return edges;
}

}  // namespace lastresort
