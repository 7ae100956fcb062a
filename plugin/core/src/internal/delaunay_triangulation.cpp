#include "internal/delaunay_triangulation.h"

#include <string>
#include <utility>

#include "internal/delaunay_predicates.h"
#include "internal/huge_pages.h"
#include "lastresort/errors.h"

namespace lastresort::internal {
namespace {

// For a tet whose new vertex is at local index i, face f != i (outward
// oriented as kTetFaces[f]) reads (i, x, y) from the new vertex: its other two
// vertices as the directed edge x -> y. The tet on the other side of that
// face is positive too, so it sees the same face as (i, y, x).
struct DirectedEdges {
  int x[4][4];
  int y[4][4];
};
constexpr DirectedEdges make_directed_edges() {
  DirectedEdges d{};
  for (int i = 0; i < 4; ++i)
    for (int f = 0; f < 4; ++f) {
      d.x[i][f] = d.y[i][f] = -1;
      if (f == i) continue;
      for (int k = 0; k < 3; ++k)
        if (kTetFaces[f][k] == i) {
          d.x[i][f] = kTetFaces[f][(k + 1) % 3];
          d.y[i][f] = kTetFaces[f][(k + 2) % 3];
        }
    }
  return d;
}
constexpr DirectedEdges kDirected = make_directed_edges();

// Neighbour codes pack 4 * tet + face into 32 bits, computed in Index (int32)
// arithmetic: 4 * tet must stay below 2^31 (about 80 million points).
constexpr std::int64_t kMaxSlots = std::int64_t{1} << 29;
// Above this many boundary vertices, edges are matched by hashing instead of
// a K×K matrix.
constexpr Index kMaxMatrixVertices = 192;

std::uint64_t directed_key(Index a, Index b) {
  return std::uint64_t{static_cast<std::uint32_t>(a)} << 32 | static_cast<std::uint32_t>(b);
}

}  // namespace

void DelaunayTriangulation::EdgeTable::begin(std::size_t inserts) {
  std::size_t capacity = 256;
  while (capacity < 2 * inserts) capacity *= 2;
  if (capacity > entries_.size()) {
    reserve_huge(entries_, capacity);
    entries_.assign(capacity, Entry{0, 0, 0});
    stamp_ = 0;
    mask_ = capacity - 1;
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
  }
  if (++stamp_ == 0) {  // wrapped: old stamps could look current
    for (auto& e : entries_) e.stamp = 0;
    stamp_ = 1;
  }
}

void DelaunayTriangulation::EdgeTable::put(std::uint64_t key, std::uint32_t code) {
  std::size_t h = static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ULL) >> shift_);
  while (entries_[h].stamp == stamp_) h = (h + 1) & mask_;
  entries_[h] = Entry{key, code, stamp_};
}

std::uint32_t DelaunayTriangulation::EdgeTable::get(std::uint64_t key) const {
  std::size_t h = static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ULL) >> shift_);
  for (; entries_[h].stamp == stamp_; h = (h + 1) & mask_)
    if (entries_[h].key == key) return entries_[h].code;
  return kNone;
}

DelaunayTriangulation::DelaunayTriangulation(PointsView points, const std::vector<Index>& order,
                                             bool use_filters)
    : use_filters_(use_filters) {
  reserve_huge(vertices_, order.size());
  vertices_.resize(order.size());
  for (std::size_t v = 0; v < order.size(); ++v) {
    const double* p = points[order[v]];
    vertices_[v] = Vertex{{p[0], p[1], p[2]}, order[v], -1};
  }
}

Index DelaunayTriangulation::new_slot() {
  if (!free_.empty()) {
    const Index t = free_.back();
    free_.pop_back();
    return t;
  }
  const std::size_t t = cells_.size();
  if (static_cast<std::int64_t>(t) >= kMaxSlots)
    throw Error(ErrorCode::invalid_argument, "delaunay: too many tetrahedra for 32-bit adjacency");
  cells_.push_back(Cell{{kDead, kDead, kDead, kDead}, {0, 0, 0, 0}});
  mark_.push_back(kUntested);
  return static_cast<Index>(t);
}

void DelaunayTriangulation::make_first_tet() {
  Index v[4] = {0, 1, 2, 3};
  if (orient3d(point(0), point(1), point(2), point(3)) < 0) std::swap(v[0], v[1]);
  const Index finite = new_slot();
  for (int k = 0; k < 4; ++k) cells_[finite].v[k] = v[k];
  Index tets[5] = {finite};
  for (int i = 0; i < 4; ++i) {
    const Index g = tets[i + 1] = new_slot();
    for (int k = 0; k < 3; ++k) cells_[g].v[k] = v[kTetFaces[i][k]];
    cells_[g].v[3] = kInfinite;
  }
  // Five tets: match faces by brute force.
  auto has = [&](Index t, Index x) {
    for (int k = 0; k < 4; ++k)
      if (cells_[t].v[k] == x) return true;
    return false;
  };
  for (Index a : tets)
    for (int fa = 0; fa < 4; ++fa)
      for (Index b : tets) {
        if (b == a) continue;
        bool shared = true;
        for (int k = 0; k < 4 && shared; ++k)
          if (k != fa && !has(b, cells_[a].v[k])) shared = false;
        if (!shared) continue;
        for (int fb = 0; fb < 4; ++fb)
          if (!has(a, cells_[b].v[fb])) cells_[a].n[fa] = static_cast<std::uint32_t>(4 * b + fb);
      }
  hint_ = finite;
}

template <bool Filtered>
inline bool DelaunayTriangulation::finite_in_conflict(Index t, const double* p, Index id_p) const {
  const Cell& c = cells_[t];
  const double *a = point(c.v[0]), *b = point(c.v[1]), *d = point(c.v[2]), *e = point(c.v[3]);
  if constexpr (Filtered) {
    const int s = insphere_filter(a, b, d, e, p);
    if (s != 0) return s > 0;
  }
  return exact_in_conflict(t, p, id_p);
}

bool DelaunayTriangulation::exact_in_conflict(Index t, const double* p, Index id_p) const {
  const Cell& c = cells_[t];
  return insphere_sos(point(c.v[0]), point(c.v[1]), point(c.v[2]), point(c.v[3]), p,
                      vertices_[c.v[0]].id, vertices_[c.v[1]].id, vertices_[c.v[2]].id,
                      vertices_[c.v[3]].id, id_p) > 0;
}

template <bool Filtered>
inline bool DelaunayTriangulation::in_conflict(Index t, const double* p, Index id_p) const {
  if (__builtin_expect(!is_ghost(cells_[t]), 1)) return finite_in_conflict<Filtered>(t, p, id_p);
  return ghost_in_conflict<Filtered>(t, p, id_p);
}

template <bool Filtered>
bool DelaunayTriangulation::ghost_in_conflict(Index t, const double* p, Index id_p) const {
  // The sign of the tet with the infinite vertex replaced by p.
  const Cell& c = cells_[t];
  const int inf = infinite_position(c);
  const double* q[4];
  for (int k = 0; k < 4; ++k) q[k] = k == inf ? p : point(c.v[k]);
  const int o = orient3d_filtered<Filtered>(q[0], q[1], q[2], q[3]);
  if (o != 0) return o > 0;
  return finite_in_conflict<Filtered>(static_cast<Index>(c.n[inf] >> 2), p, id_p);
}

template <bool Filtered>
Index DelaunayTriangulation::locate(const double* p) {
  // Visibility walk: cross a face only when p is strictly beyond it. In a
  // (regular) Delaunay triangulation this cannot cycle; the step budget and the
  // brute-force fallback only guard against a broken invariant.
  Index t = hint_;
  if (is_ghost(cells_[t])) t = static_cast<Index>(cells_[t].n[infinite_position(cells_[t])] >> 2);
  int from = -1;
  std::uint32_t rng = walk_rng_;
  const std::int64_t budget = 4 * static_cast<std::int64_t>(slot_count()) + 64;
  for (std::int64_t step = 0; step < budget; ++step) {
    const Cell& c = cells_[t];
    const double* q[4] = {point(c.v[0]), point(c.v[1]), point(c.v[2]), point(c.v[3])};
    auto beyond = [&](int i) {  // p strictly beyond face i
      const double* saved = q[i];
      q[i] = p;
      const int o = orient3d_filtered<Filtered>(q[0], q[1], q[2], q[3]);
      q[i] = saved;
      return o < 0;
    };
    // Deterministic pseudo-random first face, so that the walk does not
    // favour one direction (the "stochastic" walk). After the first step the
    // face just crossed is skipped by taking the other three from kTetFaces
    // (no branch on the random entry face).
    rng = rng * 1664525u + 1013904223u;
    int exit = -1;
    if (from < 0) {
      const int first = static_cast<int>(rng >> 30);
      for (int k = 0; k < 4 && exit < 0; ++k)
        if (beyond((first + k) & 3)) exit = (first + k) & 3;
    } else {
      static constexpr int kMod3[5] = {0, 1, 2, 0, 1};
      const int first = static_cast<int>(((rng >> 16) * 3) >> 16);  // in [0, 3)
      const auto& others = kTetFaces[from];
      for (int k = 0; k < 3 && exit < 0; ++k)
        if (beyond(others[kMod3[first + k]])) exit = others[kMod3[first + k]];
    }
    if (exit < 0) {
      walk_rng_ = rng;
      return t;
    }
    const std::uint32_t code = c.n[exit];
    t = static_cast<Index>(code >> 2);
    from = static_cast<int>(code & 3);
    if (is_ghost(cells_[t])) {
      walk_rng_ = rng;
      return t;
    }
  }
  walk_rng_ = rng;
  return locate_brute_force(p);
}

Index DelaunayTriangulation::locate_brute_force(const double* p) {
  const Index n = slot_count();
  for (Index t = 0; t < n; ++t) {
    const Cell& c = cells_[t];
    if (c.v[0] == kDead || is_ghost(c)) continue;
    bool inside = true;
    for (int i = 0; i < 4 && inside; ++i) {
      const double* q[4] = {point(c.v[0]), point(c.v[1]), point(c.v[2]), point(c.v[3])};
      q[i] = p;
      inside = orient3d(q[0], q[1], q[2], q[3]) >= 0;
    }
    if (inside) return t;
  }
  for (Index t = 0; t < n; ++t) {
    const Cell& c = cells_[t];
    if (c.v[0] == kDead || !is_ghost(c)) continue;
    const double* q[4];
    for (int k = 0; k < 4; ++k) q[k] = c.v[k] == kInfinite ? p : point(c.v[k]);
    if (orient3d(q[0], q[1], q[2], q[3]) > 0) return t;
  }
  throw Error(ErrorCode::internal, "delaunay: point location failed (broken triangulation)");
}

template <bool Filtered>
void DelaunayTriangulation::insert(Index v) {
  const double* p = point(v);
  const Index id_p = vertices_[v].id;
  const Index start = locate<Filtered>(p);

  // Conflict region by breadth-first search from the located tet (which is in
  // conflict: p is in it, or strictly beyond its hull face).
  cavity_.clear();
  cavity_entry_.clear();
  mark_[start] = kInCavity;
  cavity_.push_back(start);
  cavity_entry_.push_back(0);
  for (std::size_t k = 0; k < cavity_.size(); ++k) {
    const Index t = cavity_[k];
    // The faces after the one the search came through (which leads back into
    // the cavity), in cyclic order: no branch on the random entry face. All
    // four for the start tet.
    const int entry = cavity_entry_[k];
    for (int r = (k == 0 ? 0 : 1); r < 4; ++r) {
      const int i = (entry + r) & 3;
      const std::uint32_t code = cells_[t].n[i];
      const Index n = static_cast<Index>(code >> 2);
      if (mark_[n] != kUntested) continue;
      if (in_conflict<Filtered>(n, p, id_p)) {
        mark_[n] = kInCavity;
        cavity_.push_back(n);
        cavity_entry_.push_back(static_cast<std::uint8_t>(code & 3));
        // Its neighbours are tested later in the search: start loading them.
        for (int j = 0; j < 4; ++j) {
          const std::uint32_t next = cells_[n].n[j] >> 2;
          __builtin_prefetch(&cells_[next]);
          __builtin_prefetch(&mark_[next]);
        }
      } else {
        mark_[n] = kOutside;
      }
    }
  }
  // Boundary faces: faces of cavity tets whose neighbour is outside. Their
  // codes are appended without a branch (written always, kept when outside):
  // which faces are on the boundary is unpredictable.
  if (boundary_codes_.size() < 4 * cavity_.size()) boundary_codes_.resize(8 * cavity_.size());
  std::size_t count = 0;
  for (const Index t : cavity_) {
    const Cell& c = cells_[t];
    for (int i = 0; i < 4; ++i) {
      boundary_codes_[count] = static_cast<std::uint32_t>(4 * t + i);
      count += mark_[c.n[i] >> 2] != kInCavity;
    }
  }
  if (boundary_.size() < count) boundary_.resize(2 * count);
  for (std::size_t j = 0; j < count; ++j) {
    const std::uint32_t code = boundary_codes_[j];
    const Cell& c = cells_[code >> 2];
    const int i = static_cast<int>(code & 3);
    BoundaryFace& b = boundary_[j];
    for (int k = 0; k < 4; ++k) b.v[k] = c.v[k];
    b.v[i] = v;
    b.outer = c.n[i];
    b.face = i;
  }
  boundary_count_ = count;

  // New tets reuse the cavity's slots first.
  slots_.resize(count);
  for (std::size_t j = 0; j < count; ++j) slots_[j] = j < cavity_.size() ? cavity_[j] : new_slot();
  for (Index t : cavity_) mark_[t] = kUntested;
  for (std::size_t j = count; j < cavity_.size(); ++j) {
    const Index t = cavity_[j];
    for (int c = 0; c < 4; ++c) cells_[t].v[c] = kDead;
    free_.push_back(t);
  }
  for (std::size_t j = 0; j < count; ++j) {
    const Index t = slots_[j];
    const BoundaryFace& b = boundary_[j];
    Cell& c = cells_[t];
    for (int k = 0; k < 4; ++k) c.v[k] = b.v[k];
    const auto own = static_cast<std::uint32_t>(4 * t + b.face);
    c.n[b.face] = b.outer;
    neighbour_slot(b.outer) = own;
    mark_[b.outer >> 2] = kUntested;
  }
  link_new_cells();
  hint_ = slots_[0];  // from the first boundary face found, near where p was located
}

void DelaunayTriangulation::link_new_cells() {
  // The three faces of a new tet through p are shared with other new tets;
  // the partner sees the same directed edge reversed. Loops run over the three
  // positions other than the new vertex (kTetFaces[face]) and numbering is
  // branch-free: the face index is random, so branches on it mispredict.
  const std::size_t count = boundary_count_;
  numbered_.resize(3 * count);
  Index numbered = 1;  // 0 is the infinite vertex
  std::size_t listed = 0;
  for (std::size_t j = 0; j < count; ++j) {
    BoundaryFace& b = boundary_[j];
    for (const int k : kTetFaces[b.face]) {
      const Index w = b.v[k];
      if (__builtin_expect(w < 0, 0)) {
        b.local[k] = 0;
        continue;
      }
      Index& l = vertices_[w].local;
      const bool fresh = l < 0;
      numbered_[listed] = w;
      listed += fresh;
      l = fresh ? numbered : l;
      numbered += fresh;
      b.local[k] = l;
    }
  }
  if (numbered <= kMaxMatrixVertices) {
    const std::size_t stride = static_cast<std::size_t>(numbered);
    if (edge_matrix_.size() < stride * stride) edge_matrix_.resize(stride * stride);
    std::uint32_t* matrix = edge_matrix_.data();
    for (std::size_t j = 0; j < count; ++j) {
      const BoundaryFace& b = boundary_[j];
      const auto own = static_cast<std::uint32_t>(4 * slots_[j]);
      const int* xs = kDirected.x[b.face];
      const int* ys = kDirected.y[b.face];
      for (const int f : kTetFaces[b.face])
        matrix[b.local[xs[f]] * stride + b.local[ys[f]]] = own + f;
    }
    for (std::size_t j = 0; j < count; ++j) {
      const BoundaryFace& b = boundary_[j];
      Cell& c = cells_[slots_[j]];
      const int* xs = kDirected.x[b.face];
      const int* ys = kDirected.y[b.face];
      for (const int f : kTetFaces[b.face]) c.n[f] = matrix[b.local[ys[f]] * stride + b.local[xs[f]]];
    }
  } else {
    edges_.begin(3 * count);
    for (std::size_t j = 0; j < count; ++j) {
      const BoundaryFace& b = boundary_[j];
      const auto own = static_cast<std::uint32_t>(4 * slots_[j]);
      for (const int f : kTetFaces[b.face])
        edges_.put(directed_key(b.v[kDirected.x[b.face][f]], b.v[kDirected.y[b.face][f]]), own + f);
    }
    for (std::size_t j = 0; j < count; ++j) {
      const BoundaryFace& b = boundary_[j];
      Cell& c = cells_[slots_[j]];
      for (const int f : kTetFaces[b.face]) {
        const std::uint32_t other =
            edges_.get(directed_key(b.v[kDirected.y[b.face][f]], b.v[kDirected.x[b.face][f]]));
        if (other == EdgeTable::kNone)
          throw Error(ErrorCode::internal, "delaunay: cavity boundary is not a closed surface");
        c.n[f] = other;
      }
    }
  }
  for (std::size_t i = 0; i < listed; ++i) vertices_[numbered_[i]].local = -1;
}

template <bool Filtered>
void DelaunayTriangulation::build_impl() {
  make_first_tet();
  const auto n = static_cast<Index>(vertices_.size());
  for (Index v = 4; v < n; ++v) insert<Filtered>(v);
}

void DelaunayTriangulation::build() {
  // About 6.5 cells per vertex in the end with interior points, 7.6 for points
  // on a surface only; a reservation beyond that is never touched, so it
  // costs no memory (page_allocator.h), while outgrowing it would copy the
  // cells. The advice covers the first 6 per vertex.
  reserve_huge(cells_, 8 * vertices_.size() + 64, 6 * vertices_.size());
  reserve_huge(mark_, cells_.capacity(), 6 * vertices_.size());
  if (use_filters_)
    build_impl<true>();
  else
    build_impl<false>();
}

std::vector<Tet> DelaunayTriangulation::finite_tets(
    std::vector<std::array<Index, 4>>* adjacency) const {
  std::vector<Tet> tets;
  reserve_huge(tets, cells_.size());
  // Output index of each finite cell; -1 for ghosts and free slots.
  std::vector<Index> output(adjacency != nullptr ? cells_.size() : 0, -1);
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    const Cell& c = cells_[k];
    if (is_ghost(c)) continue;  // ghost or free
    if (adjacency != nullptr) output[k] = static_cast<Index>(tets.size());
    tets.push_back({vertices_[c.v[0]].id, vertices_[c.v[1]].id, vertices_[c.v[2]].id,
                    vertices_[c.v[3]].id});
  }
  if (adjacency != nullptr) {
    reserve_huge(*adjacency, tets.size());
    adjacency->resize(tets.size());
    for (std::size_t k = 0; k < cells_.size(); ++k) {
      if (output[k] < 0) continue;
      for (int i = 0; i < 4; ++i) (*adjacency)[output[k]][i] = output[cells_[k].n[i] >> 2];
    }
  }
  return tets;
}

}  // namespace lastresort::internal
