#include "internal/cavity_front.h"

#include <algorithm>

#include "internal/mix64.h"
#include "lastresort/errors.h"

namespace lastresort::internal {
namespace {

// The search's order of candidates by default: best quality first, ties by apex.
bool best_first(const Candidate& x, const Candidate& y) {
  return x.quality != y.quality ? x.quality > y.quality : x.apex < y.apex;
}

bool same_vertex_set(const Index* a, const Index* b) {
  auto has = [&](Index x) { return b[0] == x || b[1] == x || b[2] == x; };
  return has(a[0]) && has(a[1]) && has(a[2]);
}

// The box grown to contain p.
Box with_point(Box box, const double* p) {
  for (int k = 0; k < 3; ++k) {
    box.lo[k] = std::min(box.lo[k], p[k]);
    box.hi[k] = std::max(box.hi[k], p[k]);
  }
  return box;
}

}  // namespace

std::uint64_t oriented_key(Index a, Index b, Index c) {
  if (b < a && b < c) {
    const Index t = a;
    a = b, b = c, c = t;
  } else if (c < a && c < b) {
    const Index t = c;
    c = b, b = a, a = t;
  }
  return static_cast<std::uint64_t>(a) << 42 | static_cast<std::uint64_t>(b) << 21 |
         static_cast<std::uint64_t>(c);
}

Front::Front(const CavityProblem& problem, CavityGeometry& geometry)
    : problem_(problem), geometry_(geometry), uses_(problem.size(), 0) {}

void Front::reset() {
  face_count_ = 0;
  active_.clear();
  active_list_.clear();
  levels_.clear();
  placed_.clear();
  kills_.clear();
  lazy_builds_.clear();
  uses_.assign(problem_.size(), 0);
  hash_ = check_ = 0;
}

void Front::toggle_hash(std::uint64_t key) {
  hash_ ^= mix64(key);
  check_ ^= mix64(key ^ 0x5bd1e9955bd1e995ULL);
}

int Front::add_face(const std::array<Index, 3>& v, int level) {
  if (face_count_ == static_cast<int>(faces_.size())) faces_.emplace_back();
  const int slot = face_count_++;
  FrontFace& f = faces_[slot];
  f.v = v;
  f.key = oriented_key(v[0], v[1], v[2]);
  f.box = geometry_.box_of(v.data(), 3);
  f.side = geometry_.sides(v[0], v[1], v[2]);
  f.active = true;
  f.two_sided = false;
  f.created_level = level;
  f.built = false;
  f.built_level = level;
  f.usable.clear();
  f.blockers.clear();
  f.blocked_by_all = false;
  f.candidates.clear();
  if (!active_.insert(f.key, slot))
    throw Error(ErrorCode::internal, "fill_cavity: a front face was activated twice");
  active_list_.push_back({f.box, slot});  // the newest slot: the list stays in slot order
  toggle_hash(f.key);
  return slot;
}

void Front::deactivate(int slot) {
  const auto it = std::lower_bound(active_list_.begin(), active_list_.end(), slot,
                                   [](const ActiveFace& a, int s) { return a.slot < s; });
  active_list_.erase(it);
}

void Front::reactivate(int slot) {
  const auto it = std::lower_bound(active_list_.begin(), active_list_.end(), slot,
                                   [](const ActiveFace& a, int s) { return a.slot < s; });
  active_list_.insert(it, {faces_[slot].box, slot});
}

bool Front::start(double bound, int* failed) {
  for (const auto& v : problem_.faces) add_face(v, 0);
  for (int s = 0; s < face_count_; ++s) {
    const auto& v = faces_[s].v;
    faces_[s].two_sided = active_.find(oriented_key(v[0], v[2], v[1])) != nullptr;
  }
  // The usable apices come without the conflict tests, which cost most; a face
  // with none proves the cavity unfillable. (The qualities are memoized for
  // the builds.)
  for (int s = 0; s < face_count_; ++s) {
    fill_usable(faces_[s], bound);
    if (faces_[s].usable.empty()) {
      *failed = s;
      return false;
    }
  }
  // Constraint sides, fewest usable apices first: most often some has no
  // candidate at all when a search that improves quality ends here.
  std::vector<std::pair<std::size_t, int>> order;  // (usable apices, slot)
  for (int s = 0; s < face_count_; ++s)
    if (faces_[s].two_sided) order.push_back({faces_[s].usable.size(), s});
  std::sort(order.begin(), order.end());
  for (const auto& [usable, s] : order)
    if (!build(s, bound)) {
      *failed = s;
      return false;
    }
  return true;
}

bool Front::build_all(double bound, int* failed) {
  std::vector<std::pair<std::size_t, int>> order;  // (usable apices, slot)
  for (int s = 0; s < face_count_; ++s)
    if (faces_[s].active && !faces_[s].built) order.push_back({faces_[s].usable.size(), s});
  std::sort(order.begin(), order.end());
  for (const auto& [usable, s] : order)
    if (!build(s, bound)) {
      *failed = s;
      return false;
    }
  return true;
}

void Front::fill_usable(FrontFace& f, double bound) {
  f.usable.clear();
  for (Index apex = 0; apex < problem_.size(); ++apex) {
    if (f.side[apex] <= 0) continue;
    const double q = geometry_.shape_quality(f.v[0], f.v[1], f.v[2], apex);
    if (q > bound) f.usable.push_back({apex, true, 0, q});
  }
  std::sort(f.usable.begin(), f.usable.end(), best_first);
}

bool Front::build(int slot, double bound) {
  build_candidates(slot, bound);
  FrontFace& f = faces_[slot];
  f.built_level = static_cast<int>(placed_.size());
  if (!levels_.empty()) lazy_builds_.push_back(slot);
  return has_candidate_above(f, bound);
}

bool Front::has_candidate_above(const FrontFace& f, double bound) const {
  for (const Candidate& c : f.candidates) {
    if (c.quality <= bound) return false;
    if (c.alive) return true;
  }
  return false;
}

Front::Block Front::tet_conflicts_with_face(TetProbe& probe, const FrontFace& h) {
  if (geometry_.face_blocks_tet(h.v.data(), h.side, h.box, probe)) return Block::by_face;
  const Tet& tet = probe.tet;
  auto in_tet = [&](Index v) { return v == tet[0] || v == tet[1] || v == tet[2] || v == tet[3]; };
  if (!in_tet(h.v[0]) || !in_tet(h.v[1]) || !in_tet(h.v[2])) return Block::none;
  // The three faces of the tet other than its base (outward orientation).
  for (int i = 0; i < 3; ++i) {
    const auto& lf = kTetFaces[i];
    const Index e[3] = {tet[lf[0]], tet[lf[1]], tet[lf[2]]};
    // Same vertices and orientation as h: the tet lies on h's closed side,
    // allowed only when h's reverse is active too (a two-sided constraint),
    // which the tet then closes. The reverse of h: the tet closes h, as intended.
    if (same_vertex_set(e, h.v.data())) {
      if (oriented_key(e[0], e[1], e[2]) != h.key ||
          active_.find(oriented_key(e[0], e[2], e[1])) != nullptr)
        return Block::none;
      // For a constraint side the reason is that its reverse was closed, by some placement.
      return h.two_sided ? Block::by_front : Block::by_face;
    }
  }
  return Block::none;
}

void Front::build_candidates(int slot, double bound) {
  FrontFace& f = faces_[slot];
  f.built = true;
  const Index a = f.v[0], b = f.v[1], c = f.v[2];
  int last_blocker = -1;
  f.reach = f.box;
  // Only faces with a vertex strictly ahead of f can block a tet on it (every
  // such tet is on f's closed positive side, and front faces do not overlap).
  std::vector<AheadFace>& ahead = ahead_scratch_;
  ahead.clear();
  for (const ActiveFace& h : active_list_) {
    const FrontFace& hf = faces_[h.slot];
    if (h.slot == slot || geometry_.inert(hf.side)) continue;
    const auto& hv = hf.v;
    if (f.side[hv[0]] <= 0 && f.side[hv[1]] <= 0 && f.side[hv[2]] <= 0) continue;
    AheadFace x{h.box, h.slot, hf.side, false, false, false, -1};
    int zeros = 0;
    for (Index v : f.v) {
      const int o = hf.side[v];
      x.base_above = x.base_above || o > 0;
      x.base_below = x.base_below || o < 0;
      zeros += o == 0;
    }
    x.base_coplanar_edge = zeros == 2;
    int off_base = 0;
    for (Index v : hv)
      if (v != a && v != b && v != c) ++off_base, x.lone = v;
    if (off_base != 1) x.lone = -1;
    ahead.push_back(x);
  }
  // Whether tet_conflicts_with_face can find the face blocking the tet on
  // `apex`, from the signs alone; exactly its own first tests: the face's plane
  // must cut the tet strictly, or hold one of its faces other than the base
  // (the apex and two base vertices in the plane), or the face's vertices must
  // all be the tet's (its one vertex off the base, strictly ahead, is the apex).
  auto may_block = [](const AheadFace& h, Index apex) {
    const int o = h.side[apex];
    return ((h.base_above || o > 0) && (h.base_below || o < 0)) ||
           (o == 0 && h.base_coplanar_edge) || apex == h.lone;
  };
  for (Index apex = 0; apex < problem_.size(); ++apex) {
    if (f.side[apex] <= 0) continue;  // also skips the face's own vertices
    const double q = geometry_.shape_quality(a, b, c, apex);
    if (q <= bound) continue;
    TetProbe probe{Tet{a, b, c, apex}, with_point(f.box, geometry_.point(apex)), f.side};
    // The face that blocked the previous apex often blocks this one too: try
    // it first (the verdict is the same, only found sooner), and before the
    // emptiness test, which scans the cavity's points. (A tet both blocked and
    // not empty is then recorded as blocked: a true reason, so still sound.)
    Block block = Block::none;
    int blocker = 0;
    auto test = [&](int s) {
      const FrontFace& h = faces_[s];
      block = tet_conflicts_with_face(probe, h);
      blocker = h.created_level;
      return block != Block::none;
    };
    const bool blocked_by_last =
        last_blocker >= 0 && !faces_[last_blocker].box.disjoint(probe.box) && test(last_blocker);
    if (!blocked_by_last && !geometry_.empty(a, b, c, apex)) continue;
    if (!blocked_by_last) {
      for (const AheadFace& h : ahead)
        if (h.slot != last_blocker && may_block(h, apex) && !h.box.disjoint(probe.box) &&
            test(h.slot)) {
          last_blocker = h.slot;
          break;
        }
    }
    if (block == Block::none) {
      f.candidates.push_back({apex, true, 0, q});
      f.reach = with_point(f.reach, geometry_.point(apex));
    } else if (block == Block::by_front) {
      f.blocked_by_all = true;
    } else if (blocker > 0) {
      f.blockers.push_back(blocker);
    } else {
      // Blocked by a face of the initial front, which only the tets of a fill
      // close: no fill has this tet.
      geometry_.mark_unfillable(a, b, c, apex);
    }
  }
  std::sort(f.blockers.begin(), f.blockers.end());
  f.blockers.erase(std::unique(f.blockers.begin(), f.blockers.end()), f.blockers.end());
  std::sort(f.candidates.begin(), f.candidates.end(), best_first);
}

void Front::place(int face, Index apex, double quality) {
  const FrontFace& base = faces_[face];
  const Tet tet{base.v[0], base.v[1], base.v[2], apex};
  const int placement = static_cast<int>(placed_.size()) + 1;
  Level level{face_count_, lazy_builds_.size(), {}, 0, kills_.size(), hash_, check_};
  for (const auto& lf : kTetFaces) {
    const std::array<Index, 3> g{tet[lf[0]], tet[lf[1]], tet[lf[2]]};
    const std::uint64_t twin_key = oriented_key(g[0], g[2], g[1]);
    if (const int* twin = active_.find(twin_key)) {
      const int slot = *twin;
      faces_[slot].active = false;
      deactivate(slot);
      toggle_hash(twin_key);
      active_.erase(twin_key);
      level.retired[level.retired_count++] = slot;
    } else {
      add_face(g, placement);
    }
  }
  for (Index v : tet) ++uses_[v];
  levels_.push_back(level);
  placed_.push_back({tet, quality});
}

bool Front::conflicts_with_new_faces(TetProbe& probe, const Level& level) {
  for (int s = level.first_new_face; s < face_count_; ++s)
    if (!faces_[s].box.disjoint(probe.box) &&
        tet_conflicts_with_face(probe, faces_[s]) != Block::none)
      return true;
  return false;
}

bool Front::refresh(double bound, int* failed) {
  const Level& level = levels_.back();
  const int placement = static_cast<int>(placed_.size());
  const Box placed_box = geometry_.box_of(placed_.back().tet.data(), 4);
  // The planes of the new tet's faces, as signs with the tet on the negative
  // side: the new faces' own, and the reverse of each face it retired.
  struct SignedRow {
    const std::int8_t* row;
    int sign;
  };
  SignedRow tet_planes[4];
  int plane_count = 0;
  for (int s = level.first_new_face; s < face_count_; ++s)
    tet_planes[plane_count++] = {faces_[s].side, 1};
  for (int r = 0; r < level.retired_count; ++r)
    tet_planes[plane_count++] = {faces_[level.retired[r]].side, -1};
  // The active faces older than the placement, in slot order (the new ones
  // end the list).
  for (const ActiveFace& active : active_list_) {
    const int s = active.slot;
    if (s >= level.first_new_face) break;
    FrontFace& f = faces_[s];
    if (!f.built || f.reach.disjoint(placed_box)) continue;
    // A plane of the new tet with f's vertices on its closed outer side
    // separates each candidate whose apex is there too: the candidate's open
    // interior and its faces through the apex lie strictly beyond the plane,
    // so no new face meets it or overlaps one of its faces — unless one of
    // those faces lies in the plane (the apex and two of f's vertices on it).
    SignedRow separating[4];
    int zeros[4];
    int separating_count = 0;
    for (int k = 0; k < plane_count; ++k) {
      const SignedRow& pl = tet_planes[k];
      int z = 0;
      bool outer = true;
      for (Index v : f.v) {
        const int o = pl.sign * pl.row[v];
        outer = outer && o >= 0;
        z += o == 0;
      }
      if (outer) zeros[separating_count] = z, separating[separating_count++] = pl;
    }
    bool killed = false;
    for (std::size_t i = 0; i < f.candidates.size(); ++i) {
      Candidate& c = f.candidates[i];
      if (!c.alive) continue;
      bool separated = false;
      for (int k = 0; k < separating_count && !separated; ++k) {
        const int o = separating[k].sign * separating[k].row[c.apex];
        separated = o > 0 || (o == 0 && zeros[k] < 2);
      }
      if (separated) continue;
      TetProbe probe{Tet{f.v[0], f.v[1], f.v[2], c.apex},
                     with_point(f.box, geometry_.point(c.apex)), f.side};
      if (probe.box.disjoint(placed_box)) continue;
      if (conflicts_with_new_faces(probe, level)) {
        c.alive = false;
        c.killed_level = placement;
        kills_.emplace_back(s, static_cast<int>(i));
        killed = true;
      }
    }
    if (killed && !has_candidate_above(f, bound)) {
      *failed = s;
      return false;
    }
  }
  for (int s = level.first_new_face; s < face_count_; ++s) {
    if (lazy_new_faces_) {
      fill_usable(faces_[s], bound);
      if (faces_[s].usable.empty()) {
        *failed = s;
        return false;
      }
      continue;
    }
    build_candidates(s, bound);
    if (!has_candidate_above(faces_[s], bound)) {
      *failed = s;
      return false;
    }
  }
  return true;
}

void Front::undo() {
  const Level level = levels_.back();
  levels_.pop_back();
  for (std::size_t k = level.first_kill; k < kills_.size(); ++k)
    faces_[kills_[k].first].candidates[kills_[k].second].alive = true;
  kills_.resize(level.first_kill);
  for (std::size_t k = level.first_lazy_build; k < lazy_builds_.size(); ++k) {
    FrontFace& f = faces_[lazy_builds_[k]];
    f.built = false;
    f.candidates.clear();
    f.blockers.clear();
    f.blocked_by_all = false;
  }
  lazy_builds_.resize(level.first_lazy_build);
  for (int s = face_count_ - 1; s >= level.first_new_face; --s) active_.erase(faces_[s].key);
  while (!active_list_.empty() && active_list_.back().slot >= level.first_new_face)
    active_list_.pop_back();
  face_count_ = level.first_new_face;
  for (int r = 0; r < level.retired_count; ++r) {
    FrontFace& f = faces_[level.retired[r]];
    f.active = true;
    active_.insert(f.key, level.retired[r]);
    reactivate(level.retired[r]);
  }
  hash_ = level.hash;
  check_ = level.check;
  for (Index v : placed_.back().tet) --uses_[v];
  placed_.pop_back();
}

}  // namespace lastresort::internal
