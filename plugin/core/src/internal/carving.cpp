#include "internal/carving.h"

#include <algorithm>
#include <utility>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "internal/huge_pages.h"
#include "internal/release.h"
#include "lastresort/errors.h"
#include "lastresort/tet_mesh.h"

namespace lastresort::internal {

namespace {

// The oriented triangle rotated so its smallest vertex comes first: two
// triangles have the same orientation iff their rotations are equal.
Tri rotate_min_first(const Tri& t) {
  if (t[1] < t[0] && t[1] < t[2]) return {t[1], t[2], t[0]};
  if (t[2] < t[0] && t[2] < t[1]) return {t[2], t[0], t[1]};
  return t;
}

Tri tet_face(const Tet& t, int i) {
  return {t[kTetFaces[i][0]], t[kTetFaces[i][1]], t[kTetFaces[i][2]]};
}

}  // namespace

WorkMesh::WorkMesh(PointsView input_points, TetsView input_tets,
                   const std::vector<Index>& input_labels,
                   std::vector<std::array<Index, 4>> adjacency)
    : adjacent(std::move(adjacency)),
      vertex_tets(input_tets, static_cast<std::size_t>(input_points.count)) {
  const std::size_t capacity = work_mesh_capacity(input_tets.size());
  reserve_huge(tets, capacity, input_tets.size());
  tets.assign(input_tets.begin(), input_tets.end());
  reserve_huge(adjacent, capacity, input_tets.size());
  if (!input_labels.empty()) {
    reserve_huge(labels, capacity, input_labels.size());
    labels.assign(input_labels.begin(), input_labels.end());
  }
  reserve_huge(points, static_cast<std::size_t>(input_points.count));
  for (Index i = 0; i < input_points.count; ++i)
    points.push_back({input_points[i][0], input_points[i][1], input_points[i][2]});
  live_ = static_cast<Index>(tets.size());
}

void return_free_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

void WorkMesh::release_topology() {
  release(adjacent);
  vertex_tets.clear();
  release(free_);
}

Index WorkMesh::add_point(const Point& p) {
  points.push_back(p);
  vertex_tets.add_vertex();
  return static_cast<Index>(points.size() - 1);
}

FaceRef WorkMesh::find_face(Index a, Index b, Index c) const {
  // Scan the smallest star of the three vertices.
  Index v = a;
  if (vertex_tets[b].size() < vertex_tets[v].size()) v = b;
  if (vertex_tets[c].size() < vertex_tets[v].size()) v = c;
  for (Index t : vertex_tets[v]) {
    const Tet& tt = tets[t];
    if (!(tet_has(tt, a) && tet_has(tt, b) && tet_has(tt, c))) continue;
    for (int i = 0; i < 4; ++i)
      if (tt[i] != a && tt[i] != b && tt[i] != c) return {t, i};
  }
  return {};
}

std::vector<Index> WorkMesh::live_slots() const {
  std::vector<Index> slots;
  slots.reserve(static_cast<std::size_t>(live_));
  for (Index t = 0; t < static_cast<Index>(tets.size()); ++t)
    if (alive(t)) slots.push_back(t);
  return slots;
}

std::vector<Tet> WorkMesh::live_tets(std::vector<Index>* slot_ids) const {
  std::vector<Index> slots = live_slots();
  std::vector<Tet> out;
  out.reserve(slots.size());
  for (Index t : slots) out.push_back(tets[t]);
  if (slot_ids) *slot_ids = std::move(slots);
  return out;
}

Index WorkMesh::add_tet(const Tet& t, Index label) {
  Index id;
  if (!free_.empty()) {
    // Reuse the smallest free slot for a deterministic, compact layout.
    std::pop_heap(free_.begin(), free_.end(), std::greater<Index>());
    id = free_.back();
    free_.pop_back();
    tets[id] = t;
    adjacent[id] = {-1, -1, -1, -1};
  } else {
    id = static_cast<Index>(tets.size());
    tets.push_back(t);
    adjacent.push_back({-1, -1, -1, -1});
  }
  if (labels.empty() && label != -1) labels.assign(tets.size(), -1);
  if (!labels.empty()) {
    labels.resize(tets.size(), -1);
    labels[id] = label;
  }
  for (Index v : t) vertex_tets.add(v, id);
  ++live_;
  return id;
}

void WorkMesh::remove_tet(Index t) {
  for (Index v : tets[t]) vertex_tets.remove(v, t);
  for (int i = 0; i < 4; ++i) {
    Index n = adjacent[t][i];
    if (n < 0) continue;
    for (int j = 0; j < 4; ++j)
      if (adjacent[n][j] == t) adjacent[n][j] = -1;
  }
  tets[t] = {-1, -1, -1, -1};
  adjacent[t] = {-1, -1, -1, -1};
  free_.push_back(t);
  std::push_heap(free_.begin(), free_.end(), std::greater<Index>());
  --live_;
}

void CavityBuilder::clear() {
  members_.clear();
  member_set_.clear();
}

bool CavityBuilder::contains(Index t) const { return member_set_.find(member_key(t)) != nullptr; }

void CavityBuilder::add(Index t) {
  if (t < 0 || !mesh_->alive(t)) return;
  if (label_ != kAnyLabel && mesh_->label(t) != label_) return;
  if (member_set_.insert(member_key(t), 1)) members_.push_back(t);
}

void CavityBuilder::add_vertex_star(Index v) {
  for (Index t : mesh_->vertex_tets[v]) add(t);
}

void CavityBuilder::add_edge_ring(Index a, Index b) {
  for (Index t : mesh_->vertex_tets[a])
    if (tet_has(mesh_->tets[t], b)) add(t);
}

void CavityBuilder::grow_layer() {
  const std::size_t n = members_.size();
  for (std::size_t k = 0; k < n; ++k) {
    Index t = members_[k];
    for (int i = 0; i < 4; ++i) add(mesh_->adjacent[t][i]);
  }
}

Cavity CavityBuilder::extract() const {
  Cavity c;
  c.tets = members_;
  std::sort(c.tets.begin(), c.tets.end());
  for (Index t : c.tets) {
    const Tet& tt = mesh_->tets[t];
    for (Index v : tt) c.vertices.push_back(v);
    for (int i = 0; i < 4; ++i) {
      Index n = mesh_->adjacent[t][i];
      Tri f = tet_face(tt, i);
      if (n >= 0 && contains(n)) {
        if (t < n) c.interior_faces.push_back(f);
        continue;
      }
      c.shell.push_back(f);
      FaceRef out;
      if (n >= 0) {
        out.tet = n;
        for (int j = 0; j < 4; ++j)
          if (mesh_->adjacent[n][j] == t) out.local = j;
      }
      c.shell_outside.push_back(out);
      for (Index v : f) c.shell_vertices.push_back(v);
    }
  }
  auto unique_sorted = [](std::vector<Index>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  unique_sorted(c.vertices);
  unique_sorted(c.shell_vertices);
  std::set_difference(c.vertices.begin(), c.vertices.end(), c.shell_vertices.begin(),
                      c.shell_vertices.end(), std::back_inserter(c.free_points));
  // Edge multiplicities of the shell.
  std::vector<Edge> edges;
  edges.reserve(c.shell.size() * 3);
  for (const Tri& f : c.shell)
    for (int k = 0; k < 3; ++k) edges.push_back(sorted_edge(f[k], f[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return x[0] != y[0] ? x[0] < y[0] : x[1] < y[1];
  });
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j][0] == edges[i][0] && edges[j][1] == edges[i][1]) ++j;
    if (j - i > 2) c.nonmanifold_edges.push_back(edges[i]);
    i = j;
  }
  // Around an edge, each run of cavity tets adds two shell faces: an edge in at
  // most two is in exactly two.
  c.closed_manifold = c.nonmanifold_edges.empty();
  return c;
}

Cavity CavityBuilder::extract_manifold(int rounds) {
  Cavity c = extract();
  for (int r = 0; r < rounds && !c.nonmanifold_edges.empty(); ++r) {
    for (const Edge& e : c.nonmanifold_edges) add_edge_ring(e[0], e[1]);
    c = extract();
  }
  return c;
}

bool replace_cavity(WorkMesh& mesh, const Cavity& cavity, TetsView fill,
                    Index label, std::vector<Index>* new_tets) {
  struct Slot {
    Tri key;       // sorted
    Tri oriented;  // rotated, smallest first
    Index owner;   // index into fill, or -1 - shell index for a shell face
    int local;
  };
  std::vector<Slot> slots;
  slots.reserve(fill.size() * 4 + cavity.shell.size());
  for (Index k = 0; k < static_cast<Index>(fill.size()); ++k)
    for (int i = 0; i < 4; ++i) {
      Tri f = tet_face(fill[k], i);
      slots.push_back({sorted_face(f), rotate_min_first(f), k, i});
    }
  for (Index s = 0; s < static_cast<Index>(cavity.shell.size()); ++s) {
    const Tri& f = cavity.shell[s];
    // The shell face as seen from outside: opposite orientation to the fill's face.
    slots.push_back({sorted_face(f), rotate_min_first({f[0], f[2], f[1]}), -1 - s, -1});
  }
  // Element-wise comparisons (std::array's == goes through memcmp).
  auto same = [](const Tri& x, const Tri& y) { return x[0] == y[0] && x[1] == y[1] && x[2] == y[2]; };
  std::sort(slots.begin(), slots.end(), [](const Slot& x, const Slot& y) {
    if (x.key[0] != y.key[0]) return x.key[0] < y.key[0];
    if (x.key[1] != y.key[1]) return x.key[1] < y.key[1];
    if (x.key[2] != y.key[2]) return x.key[2] < y.key[2];
    return x.owner < y.owner;
  });
  // Every face key must appear exactly twice with opposite orientations, one of
  // the two being a shell face or both being fill faces.
  std::vector<std::array<Index, 4>> links;  // (fill k, local i, other fill k or -1-shell, local j)
  links.reserve(slots.size() / 2);
  if (slots.size() % 2 != 0) return false;
  for (std::size_t i = 0; i < slots.size(); i += 2) {
    const Slot& x = slots[i];
    const Slot& y = slots[i + 1];
    if (!same(x.key, y.key) || (i + 2 < slots.size() && same(slots[i + 2].key, x.key))) return false;
    if (same(x.oriented, y.oriented)) return false;
    if (x.owner < 0 && y.owner < 0) return false;
    // slots are sorted by owner, so a shell slot (negative) comes first.
    if (x.owner < 0)
      links.push_back({y.owner, y.local, x.owner, -1});
    else
      links.push_back({x.owner, x.local, y.owner, y.local});
  }
  for (Index t : cavity.tets) mesh.remove_tet(t);
  std::vector<Index> ids(fill.size());
  for (std::size_t k = 0; k < fill.size(); ++k) ids[k] = mesh.add_tet(fill[k], label);
  for (const auto& l : links) {
    Index t = ids[l[0]];
    if (l[2] >= 0) {
      Index u = ids[l[2]];
      mesh.adjacent[t][l[1]] = u;
      mesh.adjacent[u][l[3]] = t;
    } else {
      const FaceRef& out = cavity.shell_outside[-1 - l[2]];
      if (out.tet >= 0) {
        mesh.adjacent[t][l[1]] = out.tet;
        mesh.adjacent[out.tet][out.local] = t;
      }
    }
  }
  if (new_tets) *new_tets = std::move(ids);
  return true;
}

}  // namespace lastresort::internal
