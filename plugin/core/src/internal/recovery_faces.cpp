#include "internal/recovery_faces.h"

#include <algorithm>

#include "internal/batches.h"
#include "internal/cavity_parts.h"
#include "internal/flips.h"
#include "internal/mesh_cavity.h"
#include "internal/recovery_contacts.h"
#include "lastresort/errors.h"
#include "lastresort/intersections.h"
#include "lastresort/predicates.h"
#include "lastresort/tet_mesh.h"

namespace lastresort::internal {

namespace {

struct Box {
  double lo[3], hi[3];
};

Box box_of(const WorkMesh& m, const Tri& t) {
  Box b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = std::min({m.point(t[0])[a], m.point(t[1])[a], m.point(t[2])[a]});
    b.hi[a] = std::max({m.point(t[0])[a], m.point(t[1])[a], m.point(t[2])[a]});
  }
  return b;
}

// Boxes of exact coordinates: disjoint boxes prove disjoint triangles.
bool boxes_meet(const Box& x, const Box& y) {
  for (int a = 0; a < 3; ++a)
    if (x.hi[a] < y.lo[a] || y.hi[a] < x.lo[a]) return false;
  return true;
}

int shared_vertices(const Tri& x, const Tri& y) {
  int n = 0;
  for (Index v : x) n += (v == y[0] || v == y[1] || v == y[2]);
  return n;
}

// Remaining seconds of a run budget, or 0 for unlimited.
double remaining_seconds(const RecoveryBudget& b) {
  if (b.seconds <= 0) return 0;
  double used =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - b.start).count();
  return std::max(1e-6, b.seconds - used);
}

}  // namespace

bool RecoveryBudget::spent() {
  if (exhausted) return true;
  if (total_nodes > 0 && nodes_used >= total_nodes) exhausted = true;
  if (seconds > 0 &&
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >= seconds)
    exhausted = true;
  return exhausted;
}

FaceRecoverer::FaceRecoverer(WorkMesh& mesh, const std::vector<Tri>& surface,
                             const FaceIndex& faces, std::vector<char>& present,
                             const std::vector<char>& excluded, const RecoveryOptions& options,
                             RecoveryBudget& budget)
    : mesh_(mesh),
      surface_(surface),
      faces_(faces),
      present_(present),
      excluded_(excluded),
      options_(options),
      budget_(budget),
      builder_(mesh),
      remember_failures_(options.time_budget_seconds <= 0) {
  vt_offsets_.assign(mesh.points.size() + 1, 0);
  for (const Tri& t : surface)
    for (Index v : t) ++vt_offsets_[v + 1];
  for (std::size_t i = 1; i < vt_offsets_.size(); ++i) vt_offsets_[i] += vt_offsets_[i - 1];
  vt_faces_.resize(vt_offsets_.back());
  std::vector<Index> fill_at(vt_offsets_.begin(), vt_offsets_.end() - 1);
  for (Index f = 0; f < static_cast<Index>(surface.size()); ++f)
    for (Index v : surface[f]) vt_faces_[fill_at[v]++] = f;
}

bool FaceRecoverer::vertex_in(const Cavity& cavity, Index v) const {
  return std::binary_search(cavity.vertices.begin(), cavity.vertices.end(), v);
}

std::vector<Index> FaceRecoverer::missing_spanned_by(const Cavity& cavity, Index f) const {
  std::vector<Index> out;
  for (Index v : cavity.vertices) {
    if (v + 1 >= static_cast<Index>(vt_offsets_.size())) continue;
    for (Index k = vt_offsets_[v]; k < vt_offsets_[v + 1]; ++k) {
      const Index g = vt_faces_[k];
      const Tri& t = surface_[g];
      if (g == f || present_[g] || excluded_[g]) continue;
      if (std::min({t[0], t[1], t[2]}) != v) continue;  // visit each triangle once
      if (vertex_in(cavity, t[0]) && vertex_in(cavity, t[1]) && vertex_in(cavity, t[2]))
        out.push_back(g);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool FaceRecoverer::enclose(CavityBuilder& builder, const Tri& tri, Cavity& cavity) const {
  const Box tb = box_of(mesh_, tri);
  for (int round = 0; round < 64; ++round) {
    cavity = builder.extract_manifold();
    bool added = false, blocked = false;
    for (std::size_t i = 0; i < cavity.shell.size(); ++i) {
      const Tri& s = cavity.shell[i];
      const int shared = shared_vertices(s, tri);
      if (shared == 3 || !boxes_meet(tb, box_of(mesh_, s))) continue;
      // Sharing an edge, the two meet beyond it only when coplanar; in general,
      // a plane through the shared vertices that separates the rest settles it.
      const Contact contact = triangle_contact(mesh_, tri, s);
      if (contact == Contact::crossing || (contact == Contact::touching && shared == 0)) {
        if (cavity.shell_outside[i].tet >= 0) {
          builder.add(cavity.shell_outside[i].tet);
          added = true;
        } else {
          blocked = true;
        }
      }
    }
    if (!added) return !blocked && cavity.nonmanifold_edges.empty();
  }
  return false;
}

std::vector<Tri> FaceRecoverer::constraints_for(const Cavity& cavity, Index f,
                                                bool with_extra_missing) const {
  std::vector<Tri> out{surface_[f]};
  // Θ triangles already present inside the cavity must survive the refill.
  for (const Tri& face : cavity.interior_faces) {
    const Index g = faces_.find(face);
    if (g >= 0 && g != f) out.push_back(surface_[g]);
  }
  if (!with_extra_missing) return out;
  // Other missing Θ triangles spanned by cavity vertices and lying inside it.
  for (Index g : missing_spanned_by(cavity, f)) {
    const Tri& t = surface_[g];
    const double* a = mesh_.point(t[0]);
    const double* b = mesh_.point(t[1]);
    const double* c = mesh_.point(t[2]);
    const Box tb = box_of(mesh_, t);
    bool crosses_shell = false;
    for (const Tri& s : cavity.shell) {
      if (!boxes_meet(tb, box_of(mesh_, s))) continue;
      if (triangle_contact(mesh_, t, s) == Contact::crossing) {
        crosses_shell = true;
        break;
      }
    }
    if (crosses_shell) continue;
    bool inside = false;
    for (Index tid : cavity.tets) {
      if (triangle_meets_open_tet_ids(mesh_, t, mesh_.tets[tid])) {
        inside = true;
        break;
      }
    }
    for (std::size_t k = 0; k < cavity.interior_faces.size() && !inside; ++k) {
      const Tri& s = cavity.interior_faces[k];
      inside = coplanar_triangles_overlap(a, b, c, mesh_.point(s[0]), mesh_.point(s[1]),
                                          mesh_.point(s[2]));
    }
    if (inside) out.push_back(t);
  }
  return out;
}

bool FaceRecoverer::over_budget() const {
  if (budget_.exhausted) return true;
  if (budget_.total_nodes > 0 && budget_.nodes_used >= budget_.total_nodes) return true;
  return budget_.seconds > 0 &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - budget_.start).count() >=
             budget_.seconds;
}

CavityOptions FaceRecoverer::fill_options() const {
  CavityOptions co;
  co.threshold = options_.threshold;
  co.measure = options_.measure;
  co.optimize = options_.optimize;
  co.node_budget = options_.cavity_node_budget;
  if (budget_.total_nodes > 0) {
    std::int64_t left = std::max<std::int64_t>(1, budget_.total_nodes - budget_.nodes_used);
    co.node_budget = co.node_budget > 0 ? std::min(co.node_budget, left) : left;
  }
  co.time_budget_seconds = remaining_seconds(budget_);
  return co;
}

CavityResult FaceRecoverer::search(const Cavity& cavity, const std::vector<Tri>& constraints,
                                   const std::vector<Index>& free_points) const {
  auto run = [&](const CavityOptions& options) {
    try {
      // The stitched shells of open cavities get fill_cavity's checks.
      return cavity.closed_manifold
                 ? fill_mesh_cavity(mesh_.view(), cavity.shell, constraints, free_points, options)
                 : fill_cavity(mesh_.view(), cavity.shell, constraints, free_points, options);
    } catch (const Error& e) {
      // A cavity the search refuses (e.g. a constraint it cannot place) is a
      // failed attempt, not a failed run; anything else is a bug.
      if (e.code() != ErrorCode::invalid_argument) throw;
      return CavityResult{};
    }
  };
  CavityOptions options = fill_options();
  const std::int64_t budget = options.node_budget;
  if (options.optimize || budget < kRestartBudget) return run(options);
  // The largest budgets come after a pass at 5,000 nodes and full growth
  // left the face: half goes to the search in quality order, the rest to
  // restarts in other orders (kRestarts seeds). Backtracking run lengths
  // have heavy tails: on a 320k-triangle surface, a pair of nearly coplanar
  // neighbours needing surface slivers filled in 940 nodes in one order and
  // not in 100,000 in another; planned in batches of 128, the pair was still
  // missing after 70 s, and recovered in 12 s with the restarts. (Restarts
  // at 5,000 nodes cost 0.5 s more there: each rebuilds the whole front.)
  options.node_budget = budget / 2;
  CavityResult r = run(options);
  std::int64_t nodes = r.nodes;
  for (int seed = 1; seed <= kRestarts && r.status == CavityStatus::budget; ++seed) {
    options.order_seed = static_cast<std::uint64_t>(seed);
    options.node_budget = (budget - budget / 2) / kRestarts;
    r = run(options);
    nodes += r.nodes;
  }
  r.nodes = nodes;
  return r;
}

CavityResult FaceRecoverer::fill(const Cavity& cavity, const std::vector<Tri>& constraints,
                                 const std::vector<Index>& free_points) {
  CavityResult r = search(cavity, constraints, free_points);
  budget_.nodes_used += r.nodes;
  ++budget_.cavities;
  return r;
}

bool FaceRecoverer::commit(const Cavity& cavity, TetsView fill_tets) {
  // Θ faces of the removed tets that are not on the new shell or constraints
  // disappear (an open cavity may drop old boundary faces): recheck them all.
  std::vector<Index> touched;
  auto note = [&](const Tet& tt) {
    for (int i = 0; i < 4; ++i) {
      const Index g = faces_.find({tt[kTetFaces[i][0]], tt[kTetFaces[i][1]], tt[kTetFaces[i][2]]});
      if (g >= 0) touched.push_back(g);
    }
  };
  for (Index t : cavity.tets) note(mesh_.tets[t]);
  std::vector<Index> ids;
  if (!replace_cavity(mesh_, cavity, fill_tets, -1, &ids)) return false;
  for (Index t : ids) note(mesh_.tets[t]);
  clock_.replaced(cavity, ids);  // plans that read these slots before now are stale
  for (Index g : touched) {
    const Tri& s = surface_[g];
    present_[g] = mesh_.find_face(s[0], s[1], s[2]).tet >= 0;
  }
  return true;
}

bool FaceRecoverer::grow_across(CavityBuilder& builder, const Cavity& cavity,
                                const std::vector<Tri>& dead_faces) const {
  bool added = false;
  for (const Tri& d : dead_faces) {
    const Tri key = sorted_face(d);
    bool on_shell = false;
    for (std::size_t i = 0; i < cavity.shell.size() && !on_shell; ++i)
      if (sorted_face(cavity.shell[i]) == key) {
        on_shell = true;
        const Index across = cavity.shell_outside[i].tet;
        if (across >= 0 && !builder.contains(across)) builder.add(across), added = true;
      }
    if (on_shell) continue;
    // A constraint side that no tet can take: grow on that side only (behind
    // d), across every shell face with a vertex strictly there.
    const double *a = mesh_.point(d[0]), *b = mesh_.point(d[1]), *c = mesh_.point(d[2]);
    for (std::size_t i = 0; i < cavity.shell.size(); ++i) {
      const Index across = cavity.shell_outside[i].tet;
      if (across < 0 || builder.contains(across)) continue;
      const Tri& s = cavity.shell[i];
      if (orient3d(a, b, c, mesh_.point(s[0])) < 0 || orient3d(a, b, c, mesh_.point(s[1])) < 0 ||
          orient3d(a, b, c, mesh_.point(s[2])) < 0)
        builder.add(across), added = true;
    }
  }
  return added;
}

bool FaceRecoverer::plan_flip(Index f, CavityBuilder& builder, FacePlan& p) const {
  const Tri& tri = surface_[f];
  auto is_theta = [&](Index a, Index b, Index c) { return faces_.contains({a, b, c}); };
  Flip flip;
  bool found = false;
  for (int k = 0; k < 3 && !found; ++k) {
    const Index a = tri[k], b = tri[(k + 1) % 3], c = tri[(k + 2) % 3];
    // 2-3: the missing edge ab crosses a face with c on it; that face goes.
    if (!flip23_for_edge(mesh_, a, b, flip)) continue;
    // The new tets are (f0, f1, a, b), (f1, f2, a, b), (f2, f0, a, b).
    const Index f0 = flip.new_tets[0][0], f1 = flip.new_tets[0][1], f2 = flip.new_tets[1][1];
    found = (f0 == c || f1 == c || f2 == c) && !is_theta(f0, f1, f2);
  }
  if (!found) {
    // 3-2: every edge present, an edge xy crosses the triangle and its three
    // tets are those around it; the faces xya, xyb, xyc go.
    const Index a = tri[0], b = tri[1], c = tri[2];
    for (Index t : mesh_.vertex_tets[a]) {
      const Tet& tt = mesh_.tets[t];
      Index other[2], n = 0;
      bool has_b = false, has_c = false;
      for (Index v : tt) {
        has_b |= v == b, has_c |= v == c;
        if (v != a && v != b && n < 2) other[n++] = v;
      }
      if (!has_b || has_c || n != 2) continue;
      if (!flip32(mesh_, other[0], other[1], flip)) continue;
      const Tet& lower = flip.new_tets[0];
      bool ring_is_tri = true;
      for (int q = 0; q < 3; ++q) ring_is_tri &= lower[q] == a || lower[q] == b || lower[q] == c;
      if (!ring_is_tri) continue;
      found = !is_theta(other[0], other[1], a) && !is_theta(other[0], other[1], b) &&
              !is_theta(other[0], other[1], c);
      break;
    }
  }
  if (!found || !(worst_fill_quality(mesh_, flip, options_.measure) > options_.threshold))
    return false;
  p.found = p.have_cavity = p.flip = true;
  p.cavity = flip_cavity(builder, flip);
  p.fill.assign(flip.new_tets.begin(), flip.new_tets.begin() + flip.new_count);
  return true;
}

bool FaceRecoverer::seed_side(const Cavity& cavity, const Tri& tri, const Index* seeds,
                              std::size_t seed_count, PlanScratch& scratch, Cavity& part) const {
  if (!walled_part(mesh_, cavity, faces_, seeds, seed_count, scratch.flood)) return false;
  CavityBuilder& builder = scratch.part;
  builder.clear();
  for (Index t : scratch.flood) builder.add(t);
  return enclose(builder, tri, part) && part.tets.size() < cavity.tets.size();
}

FacePlan FaceRecoverer::plan(Index f, PlanScratch& scratch) const {
  const auto found = remember_failures_
                         ? failed_.find(2 * static_cast<std::size_t>(f) + (first_level_ > 0))
                         : failed_.end();
  if (found != failed_.end()) {
    const FailedPlan& old = found->second;
    // The growth limit shapes only the levels from the vertex stars on: a
    // failure of the smaller levels stands whatever it is.
    const bool same_growth = old.growth == options_.max_growth || last_level_ < kStarLevel;
    if (old.plan.face == f && old.plan.have_cavity && old.node_budget == fill_options().node_budget &&
        same_growth && old.first_level == first_level_ &&
        old.last_level == last_level_ && !clock_.changed_since(old.plan.cavity, old.plan.epoch)) {
      FacePlan again = old.plan;
      again.nodes = 0, again.cavities = 0, again.remembered = true;
      again.epoch = clock_.now();
      return again;
    }
  }
  FacePlan p;
  p.face = f;
  p.epoch = clock_.now();
  const Tri tri = surface_[f];
  CavityBuilder& builder = scratch.builder;
  if (first_level_ == 0 && plan_flip(f, builder, p)) return p;
  builder.clear();
  // Smallest cavity first: the tets the triangle passes through (then closed
  // under crossings by `enclose`), then one and two layers more, then the
  // paper's cavity (the vertex stars), then `max_growth` layers. The second
  // layer matters: where one layer is infeasible, the vertex stars are often
  // three times its size, and the search cost grows much faster than that.
  const Box tri_box = box_of(mesh_, tri);
  PlaneSides& sides = scratch.sides;
  sides.reset(mesh_, tri);
  for (Index v : tri)
    for (Index t : mesh_.vertex_tets[v]) {
      const Tet& tt = mesh_.tets[t];
      if (builder.contains(t)) continue;
      Box tet_box = box_of(mesh_, {tt[0], tt[1], tt[2]});
      for (int k = 0; k < 3; ++k) {
        tet_box.lo[k] = std::min(tet_box.lo[k], mesh_.point(tt[3])[k]);
        tet_box.hi[k] = std::max(tet_box.hi[k], mesh_.point(tt[3])[k]);
      }
      if (!boxes_meet(tri_box, tet_box) || !sides.cuts_open_tet(tt)) continue;
      if (triangle_meets_open_tet_ids(mesh_, tri, tt)) builder.add(t);
    }
  for (Index v : tri)
    if (builder.members().empty()) builder.add_vertex_star(v);
  // The builder only adds members after these: the seeds of seed_side.
  const std::size_t seed_count = builder.members().size();
  if (builder.members().empty()) {  // no tet near the triangle
    p.last = CavityStatus::infeasible;
    return p;
  }

  auto search_counted = [&](const Cavity& cavity, const std::vector<Tri>& constraints) {
    CavityResult r = search(cavity, constraints, cavity.free_points);
    p.nodes += r.nodes;
    ++p.cavities;
    return r;
  };
  Cavity cavity;
  // The cavity to search: its walled-off part on the triangle's side (always
  // succeeds; true, so that it can sit in a chain of conditions).
  auto keep_seed_side = [&](Cavity& c) {
    Cavity part;
    if (seed_side(c, tri, builder.members().data(), seed_count, scratch, part)) c = std::move(part);
    return true;
  };
  const int top = std::max(0, options_.max_growth) + kStarLevel;
  for (int level = 0; level <= top; ++level) {
    if (level > last_level_) {
      p.final = false;
      break;
    }
    if (level == kStarLevel) {
      for (Index v : tri) builder.add_vertex_star(v);
    } else if (level > 0) {
      builder.grow_layer();
    }
    if (!enclose(builder, tri, cavity)) {
      if (open_cavities_) break;  // the triangle leaves the mesh: an open cavity
      continue;
    }
    if (level < first_level_) continue;  // searched in an earlier phase
    keep_seed_side(cavity);
    // A fill takes about as many placements as its cavity has tets (the first
    // fill is found with little backtracking): a smaller budget is wasted on
    // it, and the face waits for a pass with a larger one.
    const std::int64_t node_budget = fill_options().node_budget;
    if (node_budget > 0 && static_cast<std::int64_t>(cavity.tets.size()) > node_budget) {
      p.final = false;
      break;
    }
    if (over_budget()) {
      p.stopped = true;
      return p;
    }
    p.have_cavity = true;
    // A proof found before any placement names a face no tet can take: the
    // cavity then grows on that side alone (grow_across), a few times, before
    // the next level adds a whole layer (whose searches cost far more). The
    // growth stays in the builder: later levels start from the larger set.
    bool grown = true;
    for (int step = 0; grown; ++step) {
      std::vector<Tri> constraints = constraints_for(cavity, f, true);
      const bool extras = constraints.size() > 1 + static_cast<std::size_t>(std::count_if(
                                                       cavity.interior_faces.begin(),
                                                       cavity.interior_faces.end(), [&](const Tri& t) {
                                                         return faces_.contains(t);
                                                       }));
      CavityResult r = search_counted(cavity, constraints);
      // Without the extra missing triangles only after a proof that they make
      // the cavity unfillable: when the budget ran out instead, the search
      // without them ran out too in nearly every case seen, at the same cost.
      if (r.status == CavityStatus::infeasible && extras && !over_budget())
        r = search_counted(cavity, constraints_for(cavity, f, false));
      p.last = r.status;
      if (r.status == CavityStatus::optimal || r.status == CavityStatus::feasible) {
        p.found = true;
        p.fill = std::move(r.tets);
        p.cavity = std::move(cavity);
        return p;
      }
      grown = step < kTargetedSteps && r.status == CavityStatus::infeasible && !over_budget() &&
              grow_across(builder, cavity, r.dead_faces) && enclose(builder, tri, cavity) &&
              keep_seed_side(cavity) &&
              (node_budget <= 0 || static_cast<std::int64_t>(cavity.tets.size()) <= node_budget);
    }
    // Carved path: a triangle against the mesh boundary needs an open cavity;
    // growing the closed one cannot help.
    if (open_cavities_) {
      bool on_boundary = false;
      for (std::size_t i = 0; i < cavity.shell.size() && !on_boundary; ++i)
        on_boundary = cavity.shell_outside[i].tet < 0 && shared_vertices(cavity.shell[i], tri) >= 2;
      if (on_boundary) break;
    }
  }
  p.cavity = std::move(cavity);
  return p;
}

FaceOutcome FaceRecoverer::apply(FacePlan& p) {
  const Index f = p.face;
  budget_.nodes_used += p.nodes;
  budget_.cavities += p.cavities;
  if (present_[f]) return FaceOutcome::recovered;
  if (p.stopped) return FaceOutcome::stopped;
  if (!p.found && p.have_cavity && !p.remembered && remember_failures_) {
    failed_[2 * static_cast<std::size_t>(f) + (first_level_ > 0)] = {p, fill_options().node_budget, options_.max_growth, first_level_, last_level_};
  }
  // After a commit the planned tets are gone: stop either way.
  if (p.found) {
    if (commit(p.cavity, p.fill)) {
      budget_.flips += p.flip;
      failed_.erase(2 * static_cast<std::size_t>(f));  // its failures no longer matter
      failed_.erase(2 * static_cast<std::size_t>(f) + 1);
      return present_[f] ? FaceOutcome::recovered : FaceOutcome::budget;
    }
    p.last = CavityStatus::budget;  // the safety net refused the fill
  }
  if (!p.final) return FaceOutcome::deferred;
  CavityStatus last = p.last;
  if (open_cavities_ && !budget_.spent()) {
    FaceOutcome o = recover_open(f);
    if (o == FaceOutcome::recovered || o == FaceOutcome::stopped) return o;
    if (o == FaceOutcome::infeasible) last = CavityStatus::infeasible;
  }
  const Cavity& cavity = p.cavity;
  if (options_.allow_steiner && p.have_cavity && last == CavityStatus::infeasible &&
      !budget_.spent()) {
    // One point at the average of the cavity's vertices, kept only if it is
    // strictly on the inner side of every shell face (so strictly inside).
    Point s{0, 0, 0};
    for (Index v : cavity.vertices)
      for (int k = 0; k < 3; ++k) s[k] += mesh_.point(v)[k];
    for (int k = 0; k < 3; ++k) s[k] /= static_cast<double>(cavity.vertices.size());
    bool visible = true;
    for (const Tri& t : cavity.shell)
      if (orient3d(mesh_.point(t[0]), mesh_.point(t[1]), mesh_.point(t[2]), s.data()) >= 0) {
        visible = false;
        break;
      }
    if (visible) {
      Index sid = mesh_.add_point(s);
      std::vector<Index> free_points = cavity.free_points;
      free_points.push_back(sid);
      CavityResult r = fill(cavity, constraints_for(cavity, f, false), free_points);
      if ((r.status == CavityStatus::optimal || r.status == CavityStatus::feasible) &&
          commit(cavity, r.tets)) {
        if (!mesh_.vertex_tets[sid].empty()) ++steiner_;
        return present_[f] ? FaceOutcome::recovered : FaceOutcome::budget;
      } else {
        mesh_.points.pop_back();
        mesh_.vertex_tets.remove_last_vertex();
      }
    }
  }
  if (budget_.spent()) return FaceOutcome::stopped;
  return last == CavityStatus::infeasible ? FaceOutcome::infeasible : FaceOutcome::budget;
}

std::vector<FaceOutcome> FaceRecoverer::recover_batch(const std::vector<Index>& batch,
                                                      int threads,
                                                      std::vector<Index>& conflicted) {
  const int n = static_cast<int>(batch.size());
  std::vector<FacePlan> plans(batch.size());
  const int workers = std::max(1, std::min(threads, n));
  while (static_cast<int>(worker_scratch_.size()) < workers) worker_scratch_.emplace_back(mesh_);
  // Planning only reads the mesh, the surface tables and the budget.
  parallel_for(n, workers, [&](int i, int w) {
    if (!present_[batch[i]]) plans[i] = plan(batch[i], worker_scratch_[w]);
  });

  std::vector<FaceOutcome> outcomes(batch.size(), FaceOutcome::stopped);
  for (int i = 0; i < n; ++i) {
    FacePlan& p = plans[i];
    const Index f = batch[i];
    if (present_[f]) {
      outcomes[i] = FaceOutcome::recovered;
      continue;
    }
    if (budget_.spent()) continue;  // stopped
    if (clock_.changed_since(p.cavity, p.epoch)) {  // an earlier insertion of this batch did
      conflicted.push_back(f);
      outcomes[i] = FaceOutcome::budget;
      continue;
    }
    outcomes[i] = apply(p);
  }
  return outcomes;
}

}  // namespace lastresort::internal
