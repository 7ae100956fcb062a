#include "lastresort/tet_mesh.h"

#include <algorithm>
#include <limits>
#include <string>

#include "internal/mesh_faces.h"
#include "lastresort/errors.h"

namespace lastresort {

using internal::FaceUse;

namespace {

bool has_repeated_vertex(const Tet& t) {
  return t[0] == t[1] || t[0] == t[2] || t[0] == t[3] || t[1] == t[2] || t[1] == t[3] ||
         t[2] == t[3];
}

std::string face_name(const Tri& f) {
  return "(" + std::to_string(f[0]) + ", " + std::to_string(f[1]) + ", " + std::to_string(f[2]) + ")";
}

// The topology functions need real tets: a repeated vertex has no faces to match.
void require_distinct_vertices(TetsView tets) {
  std::vector<std::vector<Index>> bad;
  for (std::size_t t = 0; t < tets.size(); ++t)
    if (has_repeated_vertex(tets[t])) bad.push_back({static_cast<Index>(t)});
  if (bad.empty()) return;
  // The message first: argument evaluation order must not see `bad` moved from.
  const std::string message = std::to_string(bad.size()) +
                              " tet(s) with a repeated vertex, the first is tet " +
                              std::to_string(bad.front().front());
  throw Error(ErrorCode::invalid_mesh, message, ElementKind::tet, std::move(bad));
}

internal::FaceTable checked_face_table(TetsView tets) {
  const Index bound = internal::vertex_bound_of(tets);
  require_distinct_vertices(tets);
  return internal::build_face_table(tets, bound);
}

}  // namespace

Tri sorted_face(Tri f) {
  internal::sort_triple(f[0], f[1], f[2]);
  return f;
}

Edge sorted_edge(Index a, Index b) { return a < b ? Edge{a, b} : Edge{b, a}; }

std::vector<std::array<Index, 4>> face_adjacency(TetsView tets) {
  const internal::FaceTable table = checked_face_table(tets);
  std::vector<std::array<Index, 4>> adjacency(tets.size(), {-1, -1, -1, -1});
  std::vector<Index> offending;
  Tri first_bad{};
  std::size_t bad_faces = 0;
  table.for_each_face([&](const Tri& key, const FaceUse* first, const FaceUse* last) {
    const auto uses = last - first;
    if (uses == 2 && first[0].odd() != first[1].odd()) {
      adjacency[first[0].tet()][first[0].local()] = first[1].tet();
      adjacency[first[1].tet()][first[1].local()] = first[0].tet();
    } else if (uses >= 2) {
      if (bad_faces++ == 0) first_bad = key;
      for (const FaceUse* u = first; u != last; ++u) offending.push_back(u->tet());
    }
  });
  if (!offending.empty()) {
    std::sort(offending.begin(), offending.end());
    offending.erase(std::unique(offending.begin(), offending.end()), offending.end());
    std::vector<std::vector<Index>> elements;
    for (Index t : offending) elements.push_back({t});
    throw Error(ErrorCode::invalid_mesh,
                std::to_string(bad_faces) +
                    " face(s) in more than two tets or shared with the same orientation, the first "
                    "is " + face_name(first_bad),
                ElementKind::tet, std::move(elements));
  }
  return adjacency;
}

std::vector<BoundaryFace> boundary_faces(TetsView tets) {
  const internal::FaceTable table = checked_face_table(tets);
  std::vector<BoundaryFace> faces;
  table.for_each_face([&](const Tri&, const FaceUse* first, const FaceUse* last) {
    if (last - first != 1) return;
    const Tet& t = tets[first->tet()];
    const auto& f = kTetFaces[first->local()];
    faces.push_back({first->tet(), first->local(), {t[f[0]], t[f[1]], t[f[2]]}});
  });
  std::sort(faces.begin(), faces.end(), [](const BoundaryFace& x, const BoundaryFace& y) {
    return x.tet != y.tet ? x.tet < y.tet : x.local_face < y.local_face;
  });
  return faces;
}

std::vector<BoundaryFace> interface_faces(TetsView tets,
                                          const std::vector<Index>& materials) {
  if (materials.empty()) return {};
  if (materials.size() != tets.size())
    throw Error(ErrorCode::invalid_argument,
                "materials has " + std::to_string(materials.size()) + " entries for " +
                    std::to_string(tets.size()) + " tets");
  const auto adjacency = face_adjacency(tets);
  std::vector<BoundaryFace> faces;
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (int i = 0; i < 4; ++i) {
      const Index n = adjacency[t][i];
      if (n < 0 || materials[t] >= materials[n]) continue;
      const auto& f = kTetFaces[i];
      faces.push_back({static_cast<Index>(t), i, {tets[t][f[0]], tets[t][f[1]], tets[t][f[2]]}});
    }
  return faces;
}

std::vector<Tri> all_faces(TetsView tets) {
  const internal::FaceTable table = checked_face_table(tets);
  std::vector<Tri> faces;
  table.for_each_face([&](const Tri& key, const FaceUse*, const FaceUse*) { faces.push_back(key); });
  return faces;
}

std::vector<Edge> all_edges(TetsView tets) {
  const Index bound = internal::vertex_bound_of(tets);
  require_distinct_vertices(tets);
  const internal::EdgeTable table = internal::build_edge_table(tets, bound);
  std::vector<Edge> edges;
  edges.reserve(table.others.size());
  const Index buckets = static_cast<Index>(table.offsets.size()) - 1;
  for (Index a = 0; a < buckets; ++a)
    for (std::size_t k = table.offsets[a]; k < table.offsets[a + 1]; ++k)
      edges.push_back(table.edge(a, k));
  return edges;
}

VertexTets vertex_tets(TetsView tets, Index point_count) {
  if (point_count < 0)
    throw Error(ErrorCode::invalid_argument, "negative point count " + std::to_string(point_count));
  if (tets.size() * 4 > static_cast<std::size_t>(std::numeric_limits<Index>::max()))
    throw Error(ErrorCode::invalid_argument, "too many tets for 32-bit CSR offsets");
  VertexTets result;
  result.offsets.assign(static_cast<std::size_t>(point_count) + 1, 0);
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (Index v : tets[t]) {
      if (v < 0 || v >= point_count)
        throw Error(ErrorCode::invalid_argument,
                    "tet " + std::to_string(t) + " has vertex index " + std::to_string(v) +
                        " outside [0, " + std::to_string(point_count) + ")",
                    ElementKind::tet, {{static_cast<Index>(t)}});
      ++result.offsets[v + 1];
    }
  for (Index v = 0; v < point_count; ++v) result.offsets[v + 1] += result.offsets[v];
  result.tet_ids.resize(tets.size() * 4);
  std::vector<Index> fill(result.offsets.begin(), result.offsets.end() - 1);
  // Tets in ascending order within each vertex; a repeated vertex lists its tet once per use.
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (Index v : tets[t]) result.tet_ids[fill[v]++] = static_cast<Index>(t);
  return result;
}

ConformityReport check_conformity(TetsView tets, Index point_count) {
  ConformityReport report;
  std::vector<char> skip(tets.size(), 0);
  for (std::size_t t = 0; t < tets.size(); ++t) {
    const Tet& v = tets[t];
    if (std::any_of(v.begin(), v.end(), [&](Index i) { return i < 0 || i >= point_count; })) {
      report.out_of_range_tets.push_back(static_cast<Index>(t));
      skip[t] = 1;
    } else if (has_repeated_vertex(v)) {
      report.repeated_vertex_tets.push_back(static_cast<Index>(t));
      skip[t] = 1;
    }
  }
  const internal::FaceTable table =
      internal::build_face_table(tets, std::max<Index>(point_count, 0), skip);
  table.for_each_face([&](const Tri& key, const FaceUse* first, const FaceUse* last) {
    const auto uses = last - first;
    if (uses > 2)
      report.overshared_faces.push_back(key);
    else if (uses == 2 && first[0].odd() == first[1].odd())
      report.misoriented_faces.push_back(key);
  });
  return report;
}

}  // namespace lastresort
