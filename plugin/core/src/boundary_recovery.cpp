// Boundary recovery (Algorithm 2 of the seed paper) over LAST RESORT cavities.
#include "lastresort/boundary_recovery.h"
#include "lastresort/predicates.h"

#include <cmath>

#include <algorithm>
#include <exception>
#include <future>
#include <iterator>
#include <map>
#include <optional>

#include "internal/background.h"
#include "internal/batches.h"
#include "internal/exact_range.h"
#include "internal/improve_checked.h"
#include "internal/input_mesh.h"
#include "internal/winding.h"
#include "internal/carving.h"
#include "internal/face_index.h"
#include "internal/delaunay_mesh.h"
#include "internal/surface_crossings.h"
#include "internal/recovery_faces.h"
#include "internal/recovery_hull.h"
#include "internal/recovery_regions.h"
#include "internal/stopwatch.h"
#include "internal/surface_twins.h"
#include "internal/surface_edges.h"
#include "internal/release.h"
#include "lastresort/analysis.h"
#include "lastresort/errors.h"
#include "lastresort/surface.h"
#include "lastresort/tet_mesh.h"
#include "lastresort/validate.h"

namespace lastresort {

const char* to_string(RecoveryPath p) {
  switch (p) {
    case RecoveryPath::automatic: return "auto";
    case RecoveryPath::hull: return "hull";
    case RecoveryPath::carved: return "carved";
  }
  return "unknown";
}

RecoveryPath parse_recovery_path(const std::string& name) {
  if (name == "auto" || name == "automatic") return RecoveryPath::automatic;
  if (name == "hull") return RecoveryPath::hull;
  if (name == "carved") return RecoveryPath::carved;
  throw Error(ErrorCode::invalid_argument,
              "unknown recovery path '" + name + "' (expected auto, hull or carved)");
}

const char* to_string(UnrecoveredReason r) {
  switch (r) {
    case UnrecoveredReason::intersecting_input: return "intersecting_input";
    case UnrecoveredReason::infeasible: return "infeasible";
    case UnrecoveredReason::budget: return "budget";
  }
  return "unknown";
}

namespace {

using internal::FaceIndex;
using internal::WorkMesh;

std::vector<std::vector<Index>> as_elements(const std::vector<Index>& ids) {
  std::vector<std::vector<Index>> out;
  for (Index i : ids) out.push_back({i});
  return out;
}

std::vector<std::vector<Index>> as_elements(const std::vector<Edge>& edges) {
  std::vector<std::vector<Index>> out;
  for (const Edge& e : edges) out.push_back({e[0], e[1]});
  return out;
}

void check_tets(PointsView points, TetsView tets,
                const std::vector<Index>& materials) {
  if (points.count <= 0 || (points.data == nullptr && points.count > 0))
    throw Error(ErrorCode::invalid_argument, "recover_boundary: no points");
  std::vector<Index> bad;
  for (Index t = 0; t < static_cast<Index>(tets.size()); ++t)
    for (Index v : tets[t])
      if (v < 0 || v >= points.count) {
        bad.push_back(t);
        break;
      }
  if (!bad.empty())
    throw Error(ErrorCode::invalid_argument, "recover_boundary: tet vertex index out of range",
                ElementKind::tet, as_elements(bad));
  if (!materials.empty() && materials.size() != tets.size())
    throw Error(ErrorCode::invalid_argument,
                "recover_boundary: materials must have one entry per tet");
}

// Topological checks of Θ (throws).
void check_theta(PointsView points, const std::vector<Tri>& surface) {
  if (surface.empty()) throw Error(ErrorCode::invalid_argument, "recover_boundary: empty surface");
  SurfaceCheckOptions so;
  // Crossings are not refused, and recover_checked finds them faster.
  so.self_intersections = false;
  so.allow_interfaces = true;
  SurfaceReport r = check_surface(points, surface, so);
  if (!r.out_of_range_triangles.empty())
    throw Error(ErrorCode::invalid_argument, "surface triangle vertex index out of range",
                ElementKind::face, as_elements(r.out_of_range_triangles));
  if (!r.degenerate_triangles.empty())
    throw Error(ErrorCode::degenerate_triangle, "surface has degenerate triangles",
                ElementKind::face, as_elements(r.degenerate_triangles));
  if (!r.duplicate_triangles.empty())
    throw Error(ErrorCode::duplicate_triangle, "surface has duplicate triangles",
                ElementKind::face, as_elements(r.duplicate_triangles));
  if (!r.border_edges.empty())
    throw Error(ErrorCode::open_surface, "surface is open (border edges)", ElementKind::edge,
                as_elements(r.border_edges));
  if (!r.non_manifold_edges.empty())
    throw Error(ErrorCode::non_manifold, "surface has non-manifold edges", ElementKind::edge,
                as_elements(r.non_manifold_edges));
  if (!r.misoriented_edges.empty())
    throw Error(ErrorCode::inconsistent_orientation,
                "surface triangles are not consistently oriented", ElementKind::edge,
                as_elements(r.misoriented_edges));
}

void check_vertices_used(const WorkMesh& mesh, const std::vector<Tri>& surface) {
  std::vector<Index> unused;
  for (const Tri& t : surface)
    for (Index v : t)
      if (mesh.vertex_tets[v].empty()) unused.push_back(v);
  std::sort(unused.begin(), unused.end());
  unused.erase(std::unique(unused.begin(), unused.end()), unused.end());
  if (!unused.empty())
    throw Error(ErrorCode::unmatched_vertex, "surface vertices that no tet uses",
                ElementKind::vertex, as_elements(unused));
}

// Θ triangles of edge-connected parts oriented inward as a whole. For a part,
// a triangle present in the mesh is looked at from the tets on its two sides:
// the part's own winding number there is 1 and 0 when it is oriented outward,
// 0 and -1 when inward (exact ray crossings, internal/winding.h). Tets using
// ghost points are skipped; a part none of whose triangles is present (or
// whose tets are all undecided) is left as given.
std::vector<Index> inward_faces(const WorkMesh& mesh, const std::vector<Tri>& surface,
                                Index first_ghost) {
  const Index F = static_cast<Index>(surface.size());
  std::vector<Index> part(F);
  for (Index f = 0; f < F; ++f) part[f] = f;
  auto root = [&](Index f) {
    while (part[f] != f) f = part[f] = part[part[f]];
    return f;
  };
  {
    // Triangles sharing an edge join.
    const auto V = static_cast<Index>(mesh.points.size());
    const internal::SurfaceEdges edges = internal::surface_edges(surface, V);
    for (Index v = 0; v < V; ++v)
      for (std::size_t k = edges.offsets[v]; k + 1 < edges.offsets[v + 1]; ++k) {
        const internal::SurfaceEdgeUse x = edges.uses[k], y = edges.uses[k + 1];
        if (x.larger() != y.larger()) continue;  // uses of one edge are adjacent
        const Index a = root(x.triangle()), b = root(y.triangle());
        if (a != b) part[std::max(a, b)] = std::min(a, b);
      }
  }
  // The faces of each part, ascending, parts in order of their smallest face
  // (every root is its part's smallest face): a counting sort by root.
  std::vector<Index> part_of(F), by_part(F);
  std::vector<Index> part_start(static_cast<std::size_t>(F) + 1, 0);
  for (Index f = 0; f < F; ++f) ++part_start[(part_of[f] = root(f)) + 1];
  for (Index f = 0; f < F; ++f) part_start[f + 1] += part_start[f];
  for (Index f = 0; f < F; ++f) by_part[part_start[part_of[f]]++] = f;
  internal::release(part);
  auto real = [&](Index t) {
    if (t < 0) return false;
    for (Index v : mesh.tets[t])
      if (v >= first_ghost) return false;
    return true;
  };
  std::vector<Index> inward;
  std::vector<Tri> shell;
  for (std::size_t begin = 0; begin < by_part.size();) {
    std::size_t end = begin;
    while (end < by_part.size() && part_of[by_part[end]] == part_of[by_part[begin]]) ++end;
    // The tets beside the first few of the part's triangles present in the
    // mesh, in face order; all their windings come from one call.
    constexpr int kTries = 4;
    std::vector<Tet> beside;
    std::vector<int> tried_of;  // which try each tet of `beside` belongs to
    int tries = 0;
    for (std::size_t k = begin; k < end && tries < kTries; ++k) {
      const Tri& s = surface[by_part[k]];
      const internal::FaceRef ref = mesh.find_face(s[0], s[1], s[2]);
      if (ref.tet < 0) continue;
      for (Index t : {ref.tet, mesh.adjacent[ref.tet][ref.local]})
        if (real(t)) {
          beside.push_back(mesh.tets[t]);
          tried_of.push_back(tries);
        }
      ++tries;
    }
    int verdict = 0;  // +1 outward, -1 inward
    if (!beside.empty()) {
      shell.clear();
      for (std::size_t k = begin; k < end; ++k) shell.push_back(surface[by_part[k]]);
      const std::vector<int> windings = internal::tet_windings(mesh.view(), beside, shell);
      // Try by try: the first try whose tets agree decides; contradictory tries
      // (interfaces) are passed over.
      for (std::size_t i = 0; i < beside.size() && verdict == 0;) {
        std::size_t j = i;
        int v = 0;
        for (; j < beside.size() && tried_of[j] == tried_of[i]; ++j) {
          const int w = windings[j];
          if (w == internal::kUndecidedWinding) continue;
          if (w > 0) v = v < 0 ? 2 : 1;
          if (w < 0) v = v > 0 ? 2 : -1;
        }
        verdict = v == 2 ? 0 : v;
        i = j;
      }
    }
    if (verdict < 0)
      for (std::size_t k = begin; k < end; ++k) inward.push_back(by_part[k]);
    begin = end;
  }
  std::sort(inward.begin(), inward.end());
  return inward;
}

// Algorithm 2 over the missing faces of Θ (present[f] == 0, not excluded):
// the outcome of each face, and the search effort.
struct QueueRun {
  std::vector<internal::FaceOutcome> outcome;
  std::int64_t nodes = 0;
  Index cavities = 0;
  Index flips = 0;
};

using internal::in_background;
using internal::stats_in_background;

QueueRun recover_queued_faces(WorkMesh& mesh, const std::vector<Tri>& surface,
                              std::vector<char>& present, const std::vector<char>& excluded,
                              const RecoveryOptions& options, bool open_cavities) {
  const Index F = static_cast<Index>(surface.size());
  // Algorithm 2's queue: a face that fails waits at the back; stop when a whole
  // pass at the full per-cavity budget recovers nothing or a run budget ends.
  internal::RecoveryBudget budget;
  budget.total_nodes = options.total_node_budget;
  budget.seconds = options.time_budget_seconds;
  const FaceIndex faces(surface);  // unoriented keys
  internal::FaceRecoverer recoverer(mesh, surface, faces, present, excluded, options, budget);
  recoverer.enable_open_cavities(open_cavities);
  QueueRun run;
  std::vector<internal::FaceOutcome>& outcome = run.outcome;
  outcome.assign(F, internal::FaceOutcome::budget);
  // Cheap searches first: most cavities fill within a few hundred nodes, and a
  // hard one must not spend the whole per-cavity budget before its cavity can
  // grow (on a 20k-triangle surface that was 90% of the run). Likewise the
  // layers beyond the paper's cavity: a search costs about its faces squared
  // times its points per node, and on an 80k-triangle surface one face's grown
  // cavities (200+ points) took half the run, while the neighbours recovered
  // meanwhile often leave it a small cavity. A pass that recovers nothing
  // first raises the budget once, to 5000 nodes (on a 320k-triangle surface
  // the last two faces then filled small cavities, where the layers grown
  // first had cost 0.7 s of searches that failed), then allows one more
  // layer, up to max_growth, then raises the budget tenfold, up to
  // cavity_node_budget.
  const std::int64_t full_budget = options.cavity_node_budget;
  constexpr std::int64_t kFirstPassNodes = 500;
  std::int64_t pass_budget =
      full_budget > 0 ? std::min(kFirstPassNodes, full_budget) : kFirstPassNodes;
  int pass_growth = 0;
  recoverer.set_max_growth(pass_growth);
  auto raise_budget = [&]() {
    constexpr std::int64_t kSecondPassNodes = 10 * kFirstPassNodes;
    if (pass_budget > 0 && pass_budget < kSecondPassNodes && pass_budget != full_budget) {
      pass_budget = full_budget > 0 ? std::min(kSecondPassNodes, full_budget) : kSecondPassNodes;
      recoverer.set_cavity_node_budget(pass_budget);
      return true;
    }
    if (pass_growth < options.max_growth) {
      recoverer.set_max_growth(++pass_growth);
      return true;
    }
    if (pass_budget <= 0 || pass_budget == full_budget) return false;  // already the full budget
    const std::int64_t next = pass_budget * 10;
    pass_budget = full_budget > 0 ? std::min(next, full_budget) : (next > 200 * kFirstPassNodes ? 0 : next);
    recoverer.set_cavity_node_budget(pass_budget);
    return true;
  };
  recoverer.set_cavity_node_budget(pass_budget);
  const std::int64_t first_pass_budget = pass_budget;
  // Faces are taken in batches, in queue order, skipping a face whose vertices'
  // stars meet those of a face already in the batch (their cavities would likely
  // overlap); a batch is planned in parallel and inserted in order.
  constexpr int kBatch = 64;
  const int threads = internal::worker_count(kBatch, options.threads);
  internal::BatchSeparation separation(mesh);
  std::vector<Index> queue;
  for (Index f = 0; f < F; ++f)
    if (!present[f] && !excluded[f]) queue.push_back(f);
  // One phase over `faces`: batches in queue order until each face has an outcome.
  bool progress = false;
  // The faces waiting, in queue order, are those skipped so far (`skipped`,
  // all before faces[next]) and then faces[next..]: a batch scans only as far
  // as it needs, so a phase costs time in proportion to its faces, not to
  // their number times the number of batches.
  auto run_phase = [&](const std::vector<Index>& faces) {
    std::vector<Index> deferred, skipped, still_skipped, conflicted;
    std::size_t next = 0;
    // A phase of a few faces takes them all in one batch, neighbours too: these
    // are the hard faces of the last passes, whose searches mostly fail (and a
    // failed plan changes nothing, so it cannot make a neighbour's stale). On
    // a 320k-triangle surface two adjacent faces' searches of 250-400 ms each
    // ran one after the other, with a core idle.
    constexpr std::size_t kFewFaces = 16;
    const bool separate = faces.size() > kFewFaces;
    while ((!skipped.empty() || next < faces.size()) && !budget.exhausted) {
      separation.start_batch();
      std::vector<Index> batch;
      still_skipped.clear();
      auto consider = [&](Index f) {
        if (present[f]) progress = true;
        else if (!separate || separation.take(surface[f].data(), 3)) batch.push_back(f);
        else still_skipped.push_back(f);
      };
      std::size_t k = 0;
      for (; k < skipped.size() && static_cast<int>(batch.size()) < kBatch; ++k) consider(skipped[k]);
      still_skipped.insert(still_skipped.end(), skipped.begin() + k, skipped.end());
      for (; next < faces.size() && static_cast<int>(batch.size()) < kBatch; ++next)
        consider(faces[next]);
      conflicted.clear();
      const std::vector<internal::FaceOutcome> outs =
          recoverer.recover_batch(batch, threads, conflicted);
      std::sort(conflicted.begin(), conflicted.end());
      for (std::size_t i = 0; i < batch.size(); ++i) {
        const Index f = batch[i];
        if (std::binary_search(conflicted.begin(), conflicted.end(), f)) continue;
        if (outs[i] == internal::FaceOutcome::deferred) deferred.push_back(f);
        else outcome[f] = outs[i];
        progress = progress || outs[i] == internal::FaceOutcome::recovered;
      }
      // The batch's conflicted faces wait again, in queue order (they, like
      // every skipped face, come before faces[next]).
      skipped.clear();
      std::merge(still_skipped.begin(), still_skipped.end(), conflicted.begin(), conflicted.end(),
                 std::back_inserter(skipped));
    }
    std::sort(deferred.begin(), deferred.end());
    return deferred;
  };
  using Recoverer = internal::FaceRecoverer;
  while (!queue.empty() && !budget.exhausted) {
    progress = false;
    // Every face's small cavities first, then the vertex stars and growth for
    // the faces those failed: the large searches are few and similar in cost,
    // so batches of them keep the threads evenly busy.
    recoverer.set_levels(0, Recoverer::kStarLevel - 1);
    // The small cavities keep the first pass's budget: a raised one only let
    // them fail more slowly, where the vertex stars and growth have the room
    // (on a 320k-triangle surface, two faces' two-layer cavities spent 0.4 s
    // of 4 s on 5000-node searches that failed), and at the same budget an
    // unchanged cavity's failure is remembered instead of searched again.
    recoverer.set_cavity_node_budget(first_pass_budget);
    const std::vector<Index> hard = run_phase(queue);
    recoverer.set_cavity_node_budget(pass_budget);
    // With growth allowed, only the largest cavity: the smaller ones failed in
    // earlier passes (at this budget or a smaller one), and a larger budget
    // helps most where there is the most freedom. (On a 320k-triangle surface, two faces' smaller cavities were
    // searched pass after pass, half of their 14 s, and never filled.)
    recoverer.set_levels(Recoverer::kStarLevel + pass_growth, 1 << 20);
    run_phase(hard);
    if (!progress && !raise_budget()) break;
    // The next pass takes every face still missing (in index order), including
    // any that a later cavity might have taken away again.
    queue.clear();
    for (Index f = 0; f < F; ++f)
      if (!present[f] && !excluded[f]) queue.push_back(f);
  }
  run.nodes = budget.nodes_used;
  run.cavities = budget.cavities;
  run.flips = budget.flips;
  return run;
}

// Θ's self-intersecting pairs are found by recover_checked, which leaves out
// the pairs of two Θ triangles that are faces of the (valid) input mesh: such
// faces meet only where they share. The search's box tree over every Θ
// triangle may be built ahead (beside the Delaunay).
using ThetaBoxes = std::optional<internal::SurfaceBoxTree>;

// options.improve: the improvement of the validated output (`check`, with its
// adjacency and boundary crossings), in place of the output.
void improve_output(RecoveryResult& result, const ValidationReport& check,
                    std::vector<std::array<Index, 4>> adjacency,
                    const internal::KnownCrossings& boundary, const std::vector<Tri>& surface,
                    const RecoveryOptions& options) {
  const bool conforming = check.out_of_range_tets.empty() && check.non_positive_tets.empty() &&
                          check.overshared_faces.empty() && check.misoriented_faces.empty() &&
                          check.overlapping_tets.empty();
  if (!conforming) {  // never from the recovery; the output is returned unimproved
    result.quality_after = internal::quality_stats_on(view(result.points), result.tets,
                                                      options.measure, options.threshold,
                                                      kDefaultHistogramBins, 0);
    return;
  }
  const internal::ExactRangePoints in_range(view(result.points), "recover_boundary");
  ImproveResult improved =
      internal::improve_checked(in_range.view(), view(result.points), result.tets,
                                std::move(adjacency), boundary, surface, result.materials,
                                options.improvement);
  result.tets = std::move(improved.tets);
  result.materials = std::move(improved.materials);
  improved.tets.clear();
  improved.materials.clear();
  result.quality_after = improved.quality_after;
  result.valid = improved.valid;
  result.improved = true;
  result.improvement = std::move(improved);
}

// recover_boundary after its input checks: `tets` is a valid mesh of
// `in_range`'s points with `adjacency`; Θ passed its topological checks.
// `clock` started with the call, and `timings` has the phases so far.
RecoveryResult recover_checked(const internal::ExactRangePoints& in_range,
                               PointsView caller_points, TetsView tets,
                               std::vector<std::array<Index, 4>> adjacency,
                               const internal::SurfaceTwins& twins,
                               const std::vector<Index>& materials,
                               const RecoveryOptions& options, ThetaBoxes theta_boxes,
                               internal::Stopwatch& clock, const RecoveryTimings& timings) {
  const PointsView points = in_range.view();
  // The input's statistics on a second thread while the recovery runs: its
  // next phases (the work mesh, the flood) leave a core idle, where the checks
  // use both. (Joined before any return; on an exception, the future's
  // destructor waits for it.)
  auto quality_before =
      stats_in_background(caller_points, tets, options.measure, options.threshold);
  // Θ with each interface pair taken once; reports count and name the caller's triangles.
  const std::vector<Tri>& given_surface = twins.triangles();
  const Index F = static_cast<Index>(given_surface.size());

  WorkMesh mesh(points, tets, materials, std::move(adjacency));
  check_vertices_used(mesh, given_surface);
  // Θ triangles already faces of the mesh (by vertex set; the ghost pyramids
  // added below give no Θ triangle a tet it did not have).
  std::vector<char> present(F, 0);
  for (Index f = 0; f < F; ++f) {
    const Tri& t = given_surface[f];
    present[f] = mesh.find_face(t[0], t[1], t[2]).tet >= 0;
  }
  const std::vector<std::array<Index, 2>> intersecting =
      theta_boxes ? internal::surface_crossings(points, given_surface, *theta_boxes, &present)
                  : internal::surface_crossings(points, given_surface, std::vector<char>(F, 1),
                                                &present);
  theta_boxes.reset();

  RecoveryResult result;
  result.timings = timings;
  result.path_used = options.path;
  // One boundary topology serves the convexity test and the ghost pyramids.
  internal::BoundaryTopology boundary;
  if (options.path != RecoveryPath::carved) boundary = internal::boundary_topology(mesh);
  if (options.path == RecoveryPath::automatic)
    result.path_used =
        internal::boundary_is_convex(mesh, boundary) ? RecoveryPath::hull : RecoveryPath::carved;
  const Index first_ghost = static_cast<Index>(mesh.points.size());
  if (result.path_used == RecoveryPath::hull) internal::add_hull_pyramids(mesh, boundary);
  const Index first_steiner = static_cast<Index>(mesh.points.size());
  // Θ as recovered: shells given inward are reversed (orientation decides
  // which side is inside, for the regions and the validator).
  const std::vector<Index> reversed = inward_faces(mesh, given_surface, first_ghost);
  std::vector<Tri> surface = given_surface;
  for (Index f : reversed) std::swap(surface[f][1], surface[f][2]);
  // Of a pair, the first copy gave Θ's orientation: it is the one reversed.
  for (Index f : reversed) result.reversed_faces.push_back(twins.kept(f));

  // Self-intersecting triangles are left out; each remembers its partners.
  std::vector<char> excluded(F, 0);
  std::map<Index, std::vector<Index>> partners;  // only the intersecting triangles
  for (const auto& p : intersecting) {
    excluded[p[0]] = excluded[p[1]] = 1;
    partners[p[0]].push_back(p[1]);
    partners[p[1]].push_back(p[0]);
  }

  for (Index f = 0; f < F; ++f)
    if (!present[f]) result.missing_faces_before += twins.copies(f);

  result.timings.setup = clock.lap();
  // Every queued face's outcome; the queue's working state is freed on return.
  const QueueRun run = recover_queued_faces(mesh, surface, present, excluded, options,
                                            result.path_used == RecoveryPath::carved);
  const std::vector<internal::FaceOutcome>& outcome = run.outcome;
  result.nodes = run.nodes;
  result.cavities = run.cavities;
  result.flips = run.flips;
  result.timings.faces = clock.lap();

  // Regions separated by Θ; drop the exterior and the ghost cones.
  // A carved mesh may reach its boundary through faces not yet on Θ, so there
  // only regions with no tet inside a Θ triangle are exterior.
  internal::Regions regions = internal::flood_regions(mesh, surface, first_ghost,
                                                      result.path_used == RecoveryPath::hull);

  std::vector<Index> slots = mesh.live_slots();  // the output order
  // Leaky regions (Θ not fully recovered): keep the tets inside Θ by exact ray
  // casting, never a tet using a ghost point.
  std::vector<char> keep(slots.size(), 0);
  {
    std::vector<Tet> leaky_tets;
    std::vector<std::size_t> leaky_pos;
    for (std::size_t k = 0; k < slots.size(); ++k) {
      Index r = regions.of_slot[slots[k]];
      keep[k] = !regions.exterior[r];
      if (!regions.leaky[r]) continue;
      bool ghost = false;
      for (Index v : mesh.tets[slots[k]]) ghost |= v >= first_ghost && v < first_steiner;
      if (ghost) continue;
      leaky_tets.push_back(mesh.tets[slots[k]]);
      leaky_pos.push_back(k);
    }
    if (!leaky_tets.empty()) {
      std::vector<char> inside = internal::inside_by_rays(mesh.view(), leaky_tets, surface);
      for (std::size_t i = 0; i < leaky_pos.size(); ++i) keep[leaky_pos[i]] = inside[i];
    }
  }
  // The output needs only the tets, labels and points from here on: free the
  // rest before the output is built and validated (the peak of a large run).
  mesh.release_topology();
  // Region labels: majority input material (ties: smallest), or 1, 2, ... in order.
  std::vector<std::map<Index, Index>> votes(regions.count);
  Index max_label = 0;
  for (Index s : slots) {
    Index l = mesh.label(s);
    if (l >= 0) {
      ++votes[regions.of_slot[s]][l];
      max_label = std::max(max_label, l);
    }
  }
  std::vector<Index> region_label(regions.count, -1);
  Index next_number = 1;
  Index fresh = max_label + 1;
  for (std::size_t k = 0; k < slots.size(); ++k) {
    Index r = regions.of_slot[slots[k]];
    if (!keep[k] || region_label[r] >= 0) continue;
    if (!materials.empty()) {
      Index best = -1, best_votes = 0;
      for (const auto& [label, n] : votes[r])
        if (n > best_votes) best = label, best_votes = n;
      region_label[r] = best >= 0 ? best : fresh++;
    } else {
      region_label[r] = next_number++;
    }
  }
  // Output points: the input points, then Steiner points (ghosts are never used
  // by a kept tet).
  result.points.reserve(static_cast<std::size_t>(points.count) + mesh.points.size() -
                        first_steiner);
  for (Index i = 0; i < points.count; ++i)
    result.points.push_back({caller_points[i][0], caller_points[i][1], caller_points[i][2]});
  for (Index i = first_steiner; i < static_cast<Index>(mesh.points.size()); ++i) {
    const Point& s = mesh.points[i];
    const int e = -in_range.exponent();
    result.points.push_back({std::ldexp(s[0], e), std::ldexp(s[1], e), std::ldexp(s[2], e)});
  }
  auto remap = [&](Index v) { return v >= first_steiner ? points.count + (v - first_steiner) : v; };
  const auto kept = static_cast<std::size_t>(std::count(keep.begin(), keep.end(), 1));
  result.tets.reserve(kept);
  result.materials.reserve(kept);
  for (std::size_t k = 0; k < slots.size(); ++k) {
    if (!keep[k]) continue;
    const Tet& t = mesh.tets[slots[k]];
    result.tets.push_back({remap(t[0]), remap(t[1]), remap(t[2]), remap(t[3])});
    result.materials.push_back(region_label[regions.of_slot[slots[k]]]);
  }
  result.steiner_points = static_cast<Index>(mesh.points.size()) - first_steiner;
  // The validation below reads only the result.
  internal::release(slots);
  internal::release(keep);
  regions = {};
  internal::release(mesh.tets);
  internal::release(mesh.labels);
  internal::return_free_memory();
  result.timings.regions = clock.lap();

  // Whatever is missing from the output, with why.
  // The validator's face table also gives the missing triangles (the same ones
  // missing_faces would find: every output tet has distinct in-range vertices).
  // The output's statistics alongside its validation (which reads only the result).
  // (An improvement computes these statistics as its input's.)
  std::future<QualityStats> quality_after;
  if (!options.improve)
    quality_after = stats_in_background(view(result.points), result.tets, options.measure,
                                        options.threshold);
  // Θ's crossings were found exactly above: where the output's boundary is made
  // of Θ triangles, they are its crossings too.
  const internal::KnownCrossings theta_crossings{surface, intersecting};
  std::vector<std::array<Index, 4>> output_adjacency;
  internal::KnownCrossings output_boundary;
  ValidationReport check = internal::validate_with_adjacency(
      view(result.points), result.tets, surface, result.materials,
      options.improve ? &output_adjacency : nullptr, &theta_crossings,
      options.improve ? &output_boundary : nullptr);
  const std::vector<Index>& still_missing = check.missing_surface_faces;
  for (Index f : still_missing) {
    UnrecoveredFace u;
    u.vertices = surface[f];
    if (excluded[f]) {
      u.reason = UnrecoveredReason::intersecting_input;
      u.intersecting_faces = twins.to_input(partners[f]);
    } else {
      u.reason = outcome[f] == internal::FaceOutcome::infeasible ? UnrecoveredReason::infeasible
                                                                  : UnrecoveredReason::budget;
    }
    // Both copies of a pair are missing, each with its own orientation.
    u.face = twins.kept(f);
    result.unrecovered.push_back(u);
    if (twins.twin(f) >= 0) {
      u.face = twins.twin(f);
      std::swap(u.vertices[1], u.vertices[2]);
      result.unrecovered.push_back(std::move(u));
    }
  }
  std::sort(result.unrecovered.begin(), result.unrecovered.end(),
            [](const UnrecoveredFace& a, const UnrecoveredFace& b) { return a.face < b.face; });
  result.missing_faces_after = static_cast<Index>(result.unrecovered.size());
  result.recovered_faces = result.missing_faces_before - result.missing_faces_after;
  result.valid = check.valid();
  result.quality_before = quality_before.get();
  if (!options.improve) result.quality_after = quality_after.get();
  result.timings.validation = clock.lap();
  if (options.improve) {
    improve_output(result, check, std::move(output_adjacency), output_boundary, surface, options);
    result.timings.improvement = clock.lap();
  }
  result.timings.total = clock.total();
  return result;
}

RecoveryResult recover_mesh(PointsView caller_points, TetsView tets,
                            const internal::SurfaceTwins& twins,
                            const std::vector<Index>& materials, const RecoveryOptions& options) {
  internal::Stopwatch clock;
  const std::vector<Tri>& given_surface = twins.triangles();
  // Decisions are made on coordinates in the predicates' exact range; the output
  // carries the caller's own coordinates (Steiner points scaled back exactly).
  const internal::ExactRangePoints in_range(caller_points, "recover_boundary");
  const PointsView points = in_range.view();
  check_tets(points, tets, materials);
  // Θ's topology on a second thread while the mesh is checked. The
  // self-intersection search waits for recover_checked: once the mesh is
  // known valid, Θ triangles that are faces of it cannot cross each other, so
  // the search skips those pairs (most of Θ), as in recover_points; and its
  // box tree no longer sits beside the mesh's face table, which made the
  // check the recovery's peak (the 80k-triangle surface's peak from Python
  // 263 -> 237 bytes per output tet, the check 30% faster, the whole call the same).
  auto theta_check =
      in_background([points, &given_surface] { check_theta(points, given_surface); });
  // Inverted, flat, non-conforming or overlapping input tets would be carried
  // along silently: name them. (The surface's error comes first when both
  // fail: it names non-finite vertices, for instance.)
  std::vector<std::array<Index, 4>> adjacency;
  std::exception_ptr mesh_error;
  try {
    internal::require_conforming_mesh(points, tets, "recover_boundary", &adjacency);
  } catch (...) {
    mesh_error = std::current_exception();
  }
  theta_check.get();  // the surface's errors
  if (mesh_error) std::rethrow_exception(mesh_error);
  RecoveryTimings timings;
  timings.input_check = clock.lap();
  return recover_checked(in_range, caller_points, tets, std::move(adjacency), twins, materials,
                         options, ThetaBoxes{}, clock, timings);
}

RecoveryResult recover_points(PointsView caller_points, const internal::SurfaceTwins& twins,
                              const RecoveryOptions& options,
                              const DelaunayOptions& delaunay_options) {
  internal::Stopwatch clock;
  const std::vector<Tri>& surface = twins.triangles();
  const internal::ExactRangePoints in_range(caller_points, "recover_delaunay");
  const PointsView points = in_range.view();
  // Θ's topology on a second thread while the (sequential) Delaunay runs. The
  // mesh needs no check: the triangulation is valid by construction, and it
  // gives its adjacency. (The surface's error comes first, as in
  // recover_boundary.)
  // Then, on that thread too, the box tree of the self-intersection search
  // (which needs the triangulation only to skip the triangles that are its faces).
  auto theta_check = in_background([points, &surface] {
    check_theta(points, surface);
    return internal::surface_box_tree(points, surface, std::vector<char>(surface.size(), 1));
  });
  std::vector<std::array<Index, 4>> adjacency;
  DelaunayResult triangulation;
  std::exception_ptr delaunay_error;
  try {
    triangulation = internal::delaunay_with_adjacency(caller_points, delaunay_options, &adjacency);
  } catch (...) {
    delaunay_error = std::current_exception();
  }
  RecoveryTimings timings;
  timings.delaunay = clock.lap();
  ThetaBoxes theta_boxes = theta_check.get();
  if (delaunay_error) std::rethrow_exception(delaunay_error);
  // The Θ check and the self-intersection search's box tree ran beside the
  // triangulation: this is the wait for them, if any.
  timings.input_check = clock.lap();
  return recover_checked(in_range, caller_points, triangulation.tets, std::move(adjacency), twins,
                         {}, options, std::move(theta_boxes), clock, timings);
}

}  // namespace

// Both entry points take each interface pair as one Θ triangle (see
// surface_twins.h) and name triangles in the caller's numbering, errors too.
RecoveryResult recover_boundary(PointsView points, TetsView tets,
                                const std::vector<Tri>& surface,
                                const std::vector<Index>& materials,
                                const RecoveryOptions& options) {
  const internal::SurfaceTwins twins = internal::merge_surface_twins(surface);
  try {
    return recover_mesh(points, tets, twins, materials, options);
  } catch (const Error& e) {
    throw twins.to_input(e);
  }
}

RecoveryResult recover_delaunay(PointsView points, const std::vector<Tri>& surface,
                                const RecoveryOptions& options,
                                const DelaunayOptions& delaunay_options) {
  const internal::SurfaceTwins twins = internal::merge_surface_twins(surface);
  try {
    return recover_points(points, twins, options, delaunay_options);
  } catch (const Error& e) {
    throw twins.to_input(e);
  }
}

std::vector<Tet> carve_by_centroid(PointsView caller_points, TetsView tets,
                                   const std::vector<Tri>& surface) {
  // Only tets come out: a scaled copy decides the same.
  const internal::ExactRangePoints in_range(caller_points, "carve_by_centroid");
  const PointsView points = in_range.view();
  check_tets(points, tets, {});
  internal::require_conforming_mesh(points, tets, "carve_by_centroid");
  for (Index f = 0; f < static_cast<Index>(surface.size()); ++f)
    for (Index v : surface[f])
      if (v < 0 || v >= points.count)
        throw Error(ErrorCode::invalid_argument, "surface triangle vertex index out of range",
                    ElementKind::face, {{f}});
  std::vector<char> inside = internal::inside_by_rays(points, tets, surface);
  std::vector<Tet> out;
  for (std::size_t t = 0; t < tets.size(); ++t)
    if (inside[t]) out.push_back(tets[t]);
  return out;
}

}  // namespace lastresort
