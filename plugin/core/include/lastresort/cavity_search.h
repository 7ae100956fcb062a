// LAST RESORT: fill a closed cavity with tetrahedra on its own vertices only,
// by an exhaustive fail-first backtracking search (the seed paper, §3.1,
// Algorithm 1), extended with branch and bound and a transposition table.
#pragma once

#include <cstdint>
#include <vector>

#include "lastresort/quality.h"
#include "lastresort/types.h"

namespace lastresort {

struct CavityOptions {
  // Only tets with quality strictly above this are allowed (the paper's η_e).
  double threshold = 0.0;
  QualityMeasure measure = QualityMeasure::volume_ratio;
  // Search nodes (tets placed) before giving up; <= 0 means unlimited.
  std::int64_t node_budget = 200000;
  // Nodes to find a first fill in; a search without one by then gives up
  // (status budget). <= 0: node_budget alone. In the improvement's 20k-triangle
  // run, 10,776 first fills came within 136 nodes at the 99th percentile, and
  // the searches still without one at 500 nodes rarely found one at all.
  std::int64_t first_fill_node_budget = 0;
  // Wall-clock budget in seconds; <= 0 means unlimited. Results with a time
  // budget can depend on machine speed; the node budget alone is deterministic.
  double time_budget_seconds = 0.0;
  // After the first complete fill keep searching for a better worst element
  // (branch and bound) until optimality is proven or the budget ends.
  bool optimize = true;
  // When branch and bound is slow to finish, probes that halve the gap
  // between the best fill and the upper bound (searches with the bound raised
  // to the midpoint) before the final proof. Never changes the optimum, only
  // the effort (and which of equally good fills is found).
  bool probes = true;
  // With probes, before any fill: up to four searches with the bound raised
  // four fifths of the way from the threshold to the upper bound (the worst
  // face's best tet), each below the last, each within three nodes per shell
  // face. Branch and bound goes on from the first fill they find, without the
  // bisecting probes. The optimum of a cavity cut from a mesh is typically
  // within a tenth of that bound, and the first fill found greedily an eighth
  // of the optimum (bench/cavity.py: median nodes to the proven optimum
  // 200 -> 80, 36% fewer in all). Off where fills well above the threshold are rare:
  // the improvement's searches (their threshold is the cavity's worst element,
  // and nine in ten find nothing better) took twice the nodes with them.
  bool top_probes = true;
  // The paper's rule: expand the front face with the fewest valid candidates.
  // Off: expand the first active face (for benchmarks of the rule's effect).
  bool fail_first = true;
  // Remember front states proven dead so they are not searched twice.
  bool transposition_table = true;
  // Conflict-directed backjumping: when a subtree fails for reasons that do
  // not involve the tet just placed (e.g. an unfillable pocket elsewhere),
  // skip that tet's alternatives too. Never changes the result, only the effort.
  bool backjumping = true;
  // 0: each face's candidates are tried best quality first. Otherwise, for a
  // search without optimize (any fill will do), in a pseudo-random order
  // given by this seed: a restart with another seed explores another part of
  // the tree (runs of backtracking searches have heavy tails; restarts cut
  // them off). Deterministic for the same seed.
  std::uint64_t order_seed = 0;
};

enum class CavityStatus {
  // A fill whose worst element quality is proven best. Among fills with that
  // worst element, the one returned is the first found in best-quality-first
  // order; its mean is not proven best.
  optimal,
  feasible,    // a fill was found; the budget ended before optimality was proven
  infeasible,  // proven: no fill exists above the threshold with these vertices
  budget,      // budget ended before any fill was found
};
const char* to_string(CavityStatus s);

struct CavityResult {
  CavityStatus status = CavityStatus::budget;
  std::vector<Tet> tets;   // positively oriented; empty unless optimal/feasible
  // Of `tets`. A positively oriented tet whose floating-point quality rounds
  // to 0 or below is usable when the threshold is 0 and counts as the smallest
  // positive double here.
  double min_quality = 0;
  double mean_quality = 0;
  std::int64_t nodes = 0;  // tets placed during the search
  // When `infeasible` was proven before any tet was placed: a face of the
  // cavity that no valid tet can take, oriented outward from the side that
  // cannot be filled (a shell triangle as given; a constraint triangle with
  // the failed side behind it). Growing the cavity across it is the cheapest
  // next try. Empty otherwise.
  std::vector<Tri> dead_faces;
};

// Fills the cavity bounded by `shell` (closed, triangles oriented outward, over
// indices into `points`). Every shell triangle becomes a face of exactly one
// tet; every `constraints` triangle (strictly inside) becomes a face of two
// tets; every point of `free_points` (strictly inside) is used as a vertex, and
// no tet contains another cavity vertex. Only shell, constraint and free
// points are used: no new vertex. Deterministic for the same input and node budget.
// Throws Error(invalid_argument) for a shell that is not closed and edge-manifold.
CavityResult fill_cavity(PointsView points, const std::vector<Tri>& shell,
                         const std::vector<Tri>& constraints, const std::vector<Index>& free_points,
                         const CavityOptions& options = {});

}  // namespace lastresort
