#include "internal/delaunay_triangulation.h"

#include <string>

#include "internal/delaunay_predicates.h"
#include "lastresort/errors.h"

namespace lastresort::internal {
namespace {

// The two local indices other than i and j (i != j).
constexpr int kOtherTwo[4][4][2] = {
    {{-1, -1}, {2, 3}, {1, 3}, {1, 2}},
    {{2, 3}, {-1, -1}, {0, 3}, {0, 2}},
    {{1, 3}, {0, 3}, {-1, -1}, {0, 1}},
    {{1, 2}, {0, 2}, {0, 1}, {-1, -1}},
};

// Neighbour codes pack 4 * tet + face into 32 bits.
constexpr std::int64_t kMaxSlots = std::int64_t{1} << 30;

std::uint64_t edge_key(Index a, Index b) {
  const auto ua = static_cast<std::uint32_t>(a), ub = static_cast<std::uint32_t>(b);
  return ua < ub ? (std::uint64_t{ua} << 32 | ub) : (std::uint64_t{ub} << 32 | ua);
}

}  // namespace

void DelaunayTriangulation::EdgeTable::begin(std::size_t inserts) {
  std::size_t capacity = 256;
  while (capacity < 4 * inserts) capacity *= 2;
  if (capacity > entries_.size()) {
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

std::uint32_t DelaunayTriangulation::EdgeTable::match(std::uint64_t key, std::uint32_t code) {
  std::size_t h = static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ULL) >> shift_);
  for (;; h = (h + 1) & mask_) {
    Entry& e = entries_[h];
    if (e.stamp != stamp_) {
      e = Entry{key, code, stamp_};
      return kNone;
    }
    if (e.key == key) return e.code;
  }
}

DelaunayTriangulation::DelaunayTriangulation(const double* coords, const Index* ids,
                                             Index vertex_count, bool use_filters)
    : coords_(coords), ids_(ids), vertex_count_(vertex_count), use_filters_(use_filters) {}

int DelaunayTriangulation::infinite_position(Index t) const {
  const Index* v = &verts_[4 * static_cast<std::size_t>(t)];
  return v[0] == kInfinite ? 0 : v[1] == kInfinite ? 1 : v[2] == kInfinite ? 2 : 3;
}

Index DelaunayTriangulation::new_slot() {
  if (!free_.empty()) {
    const Index t = free_.back();
    free_.pop_back();
    return t;
  }
  const std::size_t t = verts_.size() / 4;
  if (static_cast<std::int64_t>(t) >= kMaxSlots)
    throw Error(ErrorCode::invalid_argument, "delaunay: too many tetrahedra for 32-bit adjacency");
  verts_.resize(verts_.size() + 4, kDead);
  nbrs_.resize(nbrs_.size() + 4, 0);
  mark_.push_back(0);
  return static_cast<Index>(t);
}

void DelaunayTriangulation::make_first_tet() {
  Index v[4] = {0, 1, 2, 3};
  if (orient3d(point(0), point(1), point(2), point(3)) < 0) std::swap(v[0], v[1]);
  const Index finite = new_slot();
  for (int k = 0; k < 4; ++k) verts_[4 * finite + k] = v[k];
  Index ghosts[4];
  for (int i = 0; i < 4; ++i) {
    const Index g = ghosts[i] = new_slot();
    for (int k = 0; k < 3; ++k) verts_[4 * g + k] = v[kTetFaces[i][k]];
    verts_[4 * g + 3] = kInfinite;
  }
  // Five tets: match faces by brute force.
  const Index tets[5] = {finite, ghosts[0], ghosts[1], ghosts[2], ghosts[3]};
  auto has = [&](Index t, Index x) {
    for (int k = 0; k < 4; ++k)
      if (verts_[4 * t + k] == x) return true;
    return false;
  };
  for (Index a : tets)
    for (int fa = 0; fa < 4; ++fa)
      for (Index b : tets) {
        if (b == a) continue;
        bool shared = true;
        for (int k = 0; k < 4 && shared; ++k)
          if (k != fa && !has(b, verts_[4 * a + k])) shared = false;
        if (!shared) continue;
        for (int fb = 0; fb < 4; ++fb)
          if (!has(a, verts_[4 * b + fb])) nbrs_[4 * a + fa] = static_cast<std::uint32_t>(4 * b + fb);
      }
  hint_ = finite;
}

template <bool Filtered>
bool DelaunayTriangulation::finite_in_conflict(Index t, const double* p, Index id_p) {
  const Index* v = &verts_[4 * static_cast<std::size_t>(t)];
  return insphere_sos_filtered<Filtered>(point(v[0]), point(v[1]), point(v[2]), point(v[3]), p,
                                         ids_[v[0]], ids_[v[1]], ids_[v[2]], ids_[v[3]],
                                         id_p) > 0;
}

template <bool Filtered>
bool DelaunayTriangulation::in_conflict(Index t, const double* p, Index id_p) {
  const Index* v = &verts_[4 * static_cast<std::size_t>(t)];
  if ((v[0] | v[1] | v[2] | v[3]) >= 0) return finite_in_conflict<Filtered>(t, p, id_p);
  // Ghost: the sign of the tet with the infinite vertex replaced by p.
  const double* q[4];
  int inf = 0;
  for (int k = 0; k < 4; ++k) {
    if (v[k] == kInfinite) {
      q[k] = p;
      inf = k;
    } else {
      q[k] = point(v[k]);
    }
  }
  const int o = orient3d_filtered<Filtered>(q[0], q[1], q[2], q[3]);
  if (o != 0) return o > 0;
  return finite_in_conflict<Filtered>(static_cast<Index>(nbrs_[4 * t + inf] >> 2), p, id_p);
}

template <bool Filtered>
Index DelaunayTriangulation::locate(const double* p) {
  // Visibility walk: cross a face only when p is strictly beyond it. In a
  // (regular) Delaunay triangulation this cannot cycle; the step budget and the
  // brute-force fallback only guard against a broken invariant.
  Index t = hint_;
  if (is_ghost(t)) t = static_cast<Index>(nbrs_[4 * t + infinite_position(t)] >> 2);
  int from = -1;
  std::uint32_t rng = walk_rng_;
  const std::int64_t budget = 4 * static_cast<std::int64_t>(slot_count()) + 64;
  for (std::int64_t step = 0; step < budget; ++step) {
    const Index* v = &verts_[4 * static_cast<std::size_t>(t)];
    const double* q[4] = {point(v[0]), point(v[1]), point(v[2]), point(v[3])};
    // Deterministic pseudo-random first face, so that the walk does not
    // favour one direction (the "stochastic" walk).
    rng = rng * 1664525u + 1013904223u;
    const int first = static_cast<int>(rng >> 30);
    int exit = -1;
    for (int k = 0; k < 4; ++k) {
      const int i = (first + k) & 3;
      if (i == from) continue;
      const double* saved = q[i];
      q[i] = p;
      const int o = orient3d_filtered<Filtered>(q[0], q[1], q[2], q[3]);
      q[i] = saved;
      if (o < 0) {
        exit = i;
        break;
      }
    }
    if (exit < 0) {
      walk_rng_ = rng;
      return t;
    }
    const std::uint32_t code = nbrs_[4 * t + exit];
    t = static_cast<Index>(code >> 2);
    from = static_cast<int>(code & 3);
    if (is_ghost(t)) {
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
    const Index* v = &verts_[4 * static_cast<std::size_t>(t)];
    if (v[0] == kDead || is_ghost(t)) continue;
    bool inside = true;
    for (int i = 0; i < 4 && inside; ++i) {
      const double* q[4] = {point(v[0]), point(v[1]), point(v[2]), point(v[3])};
      q[i] = p;
      inside = orient3d(q[0], q[1], q[2], q[3]) >= 0;
    }
    if (inside) return t;
  }
  for (Index t = 0; t < n; ++t) {
    const Index* v = &verts_[4 * static_cast<std::size_t>(t)];
    if (v[0] == kDead || !is_ghost(t)) continue;
    const double* q[4];
    for (int k = 0; k < 4; ++k) q[k] = v[k] == kInfinite ? p : point(v[k]);
    if (orient3d(q[0], q[1], q[2], q[3]) > 0) return t;
  }
  throw Error(ErrorCode::internal, "delaunay: point location failed (broken triangulation)");
}

template <bool Filtered>
void DelaunayTriangulation::insert(Index v) {
  const double* p = point(v);
  const Index id_p = ids_[v];
  const Index start = locate<Filtered>(p);

  // Conflict region by breadth-first search from the located tet (which is in
  // conflict: p is in it, or strictly beyond its hull face). Marks: 2g = in
  // the cavity, 2g+1 = tested and not in conflict.
  ++generation_;
  const std::uint32_t in = 2 * generation_, out = in + 1;
  cavity_.clear();
  boundary_.clear();
  mark_[start] = in;
  cavity_.push_back(start);
  for (std::size_t k = 0; k < cavity_.size(); ++k) {
    const Index t = cavity_[k];
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t code = nbrs_[4 * t + i];
      const Index n = static_cast<Index>(code >> 2);
      const std::uint32_t m = mark_[n];
      if (m == in) continue;
      if (m != out) {
        if (in_conflict<Filtered>(n, p, id_p)) {
          mark_[n] = in;
          cavity_.push_back(n);
          continue;
        }
        mark_[n] = out;
      }
      BoundaryFace b;
      for (int c = 0; c < 4; ++c) b.v[c] = verts_[4 * t + c];
      b.v[i] = v;
      b.outer = code;
      b.face = i;
      boundary_.push_back(b);
    }
  }

  // New tets reuse the cavity's slots first.
  const std::size_t count = boundary_.size();
  slots_.resize(count);
  for (std::size_t j = 0; j < count; ++j) slots_[j] = j < cavity_.size() ? cavity_[j] : new_slot();
  for (std::size_t j = count; j < cavity_.size(); ++j) {
    const Index t = cavity_[j];
    for (int c = 0; c < 4; ++c) verts_[4 * t + c] = kDead;
    free_.push_back(t);
  }

  edges_.begin(3 * count / 2);
  for (std::size_t j = 0; j < count; ++j) {
    const Index t = slots_[j];
    const BoundaryFace& b = boundary_[j];
    for (int c = 0; c < 4; ++c) verts_[4 * t + c] = b.v[c];
    const auto own = static_cast<std::uint32_t>(4 * t);
    nbrs_[own + b.face] = b.outer;
    nbrs_[b.outer] = own + b.face;
    // The three faces through p are shared with other new tets; the edge of
    // the boundary face that each contains identifies the partner.
    for (int f = 0; f < 4; ++f) {
      if (f == b.face) continue;
      const std::uint64_t key = edge_key(b.v[kOtherTwo[b.face][f][0]], b.v[kOtherTwo[b.face][f][1]]);
      const std::uint32_t other = edges_.match(key, own + f);
      if (other != EdgeTable::kNone) {
        nbrs_[own + f] = other;
        nbrs_[other] = own + f;
      }
    }
  }
  hint_ = slots_[count - 1];
}

template <bool Filtered>
void DelaunayTriangulation::build_impl() {
  make_first_tet();
  for (Index v = 4; v < vertex_count_; ++v) insert<Filtered>(v);
}

void DelaunayTriangulation::build() {
  const std::size_t expected = 7 * static_cast<std::size_t>(vertex_count_) + 64;
  verts_.reserve(4 * expected);
  nbrs_.reserve(4 * expected);
  mark_.reserve(expected);
  if (use_filters_)
    build_impl<true>();
  else
    build_impl<false>();
}

std::vector<Tet> DelaunayTriangulation::finite_tets() const {
  std::vector<Tet> tets;
  tets.reserve(verts_.size() / 4);
  const Index n = slot_count();
  for (Index t = 0; t < n; ++t) {
    const Index* v = &verts_[4 * static_cast<std::size_t>(t)];
    if ((v[0] | v[1] | v[2] | v[3]) < 0) continue;  // ghost or free
    tets.push_back({ids_[v[0]], ids_[v[1]], ids_[v[2]], ids_[v[3]]});
  }
  return tets;
}

}  // namespace lastresort::internal
