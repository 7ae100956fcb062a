// fill_cavity (cavity_search.h) on shells built from the boundary of a subset
// of the Delaunay tets of a small point set, with some of the subset's
// interior faces as constraints and (optionally) its interior vertices as
// free points. The subset itself is then a fill, so with threshold 0 the
// search must never answer `infeasible`. Properties: a shell that is not
// edge-manifold gets Error(invalid_argument); a fill is valid for the shell
// and the constraints (exact validator), uses exactly the allowed vertices
// (all free points), has no cavity vertex in a tet, respects the threshold,
// and, when proven optimal, is at least as good as the subset; the same input
// twice gives the same result; no crash or hang within the node budget.
#include <algorithm>
#include <limits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "fuzz_mesh_builders.h"
#include "lastresort/cavity_search.h"
#include "lastresort/quality.h"
#include "lastresort/validate.h"

using namespace lastresort;

namespace {

// tet_quality is floating point and, for needles and nearly coincident
// vertices, depends on the vertex order (see the robustness report): the
// range of values over the 12 orientation-preserving orders.
std::pair<double, double> quality_range(const std::vector<Point>& p, const Tet& t, QualityMeasure m) {
  static const int even[12][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 0, 3, 2}, {1, 2, 0, 3},
                                  {1, 3, 2, 0}, {2, 0, 1, 3}, {2, 1, 3, 0}, {2, 3, 0, 1}, {3, 0, 2, 1},
                                  {3, 1, 0, 2}, {3, 2, 1, 0}};
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const auto& o : even) {
    const double q = tet_quality(p[t[o[0]]].data(), p[t[o[1]]].data(), p[t[o[2]]].data(), p[t[o[3]]].data(), m);
    lo = std::min(lo, q);
    hi = std::max(hi, q);
  }
  return {lo, hi};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Bytes in(data, size);
  const std::uint8_t flags = in.byte();
  const std::vector<Point> p = fuzz::points(in, 4, 13, fuzz::Range::moderate, /*finite_only=*/true);
  const auto all = fuzz::triangulate(p);
  if (!all) return 0;
  const std::vector<Tet> subset = fuzz::pick_tets(*all, in);
  const std::vector<Tri> shell = fuzz::boundary_of(subset);
  if (std::getenv("FUZZ_PRINT")) {
    fuzz::maybe_print(p);
    for (const Tet& t : subset) std::fprintf(stderr, "  tet {%d, %d, %d, %d}\n", t[0], t[1], t[2], t[3]);
  }

  const std::set<Index> shell_vertices = fuzz::vertices_of(shell);
  std::set<Index> inside;
  for (const Tet& t : subset)
    for (Index v : t)
      if (!shell_vertices.count(v)) inside.insert(v);
  const bool give_free_points = flags & 1;
  const std::vector<Index> free_points =
      give_free_points ? std::vector<Index>(inside.begin(), inside.end()) : std::vector<Index>{};
  std::vector<Tri> constraints;
  for (const Tri& f : fuzz::interior_faces_of(subset))
    if (in.byte() % 4 == 0) constraints.push_back(f);

  CavityOptions options;
  options.threshold = (flags >> 1) % 4 == 0 ? 0.05 * (flags >> 3 & 3) : 0.0;
  options.measure = static_cast<QualityMeasure>((flags >> 5) % 4);
  options.node_budget = 2000 + 100 * in.byte();
  options.optimize = flags & 0x80;
  const std::uint8_t search = in.byte();
  options.fail_first = !(search & 1);
  options.transposition_table = !(search & 2);

  if (std::getenv("FUZZ_PRINT")) {
    for (const Tri& c : constraints) std::fprintf(stderr, "  constraint {%d, %d, %d}\n", c[0], c[1], c[2]);
    for (Index v : free_points) std::fprintf(stderr, "  free %d\n", v);
  }
  if (std::getenv("FUZZ_PRINT"))
    std::fprintf(stderr, "  threshold %g measure %s budget %lld optimize %d fail_first %d tt %d, %zu free, %zu constraints\n",
                 options.threshold, to_string(options.measure), static_cast<long long>(options.node_budget),
                 int(options.optimize), int(options.fail_first), int(options.transposition_table),
                 free_points.size(), constraints.size());
  // The subset is a fill when every interior vertex is free and each of its
  // tets passes the threshold.
  double subset_min = HUGE_VAL;  // pessimistic: the lowest value over vertex orders
  for (const Tet& t : subset) subset_min = std::min(subset_min, quality_range(p, t, options.measure).first);
  // (Qualities within 1e-12 of the threshold are rounding noise: tet_quality
  // of a needle can be 0 in one vertex order and 2e-30 in another.)
  const bool witness = (inside.empty() || give_free_points) && subset_min > options.threshold + 1e-12;

  CavityResult r;
  try {
    r = fill_cavity(view(p), shell, constraints, free_points, options);
  } catch (const Error& e) {
    fuzz::check_error(e, "fill_cavity");
    FUZZ_CHECK(e.code() == ErrorCode::invalid_argument, "fill_cavity threw %s: %s", to_string(e.code()), e.what());
    FUZZ_CHECK(!fuzz::edge_manifold(shell) || !fuzz::vertex_manifold(shell),
               "fill_cavity refused a closed manifold shell of %zu triangles: %s", shell.size(), e.what());
    return 0;
  }
  FUZZ_CHECK(fuzz::edge_manifold(shell), "fill_cavity accepted a shell with a non-manifold edge");
  FUZZ_CHECK(!(witness && r.status == CavityStatus::infeasible),
             "infeasible claimed, but the %zu Delaunay tets are a fill (min quality %g > %g)", subset.size(),
             subset_min, options.threshold);
  if (r.status == CavityStatus::infeasible || r.status == CavityStatus::budget) {
    FUZZ_CHECK(r.tets.empty(), "tets returned with status %s", to_string(r.status));
  } else {
    std::vector<Tri> theta = shell;
    theta.insert(theta.end(), constraints.begin(), constraints.end());
    const ValidationReport v = validate(view(p), r.tets, theta);
    FUZZ_CHECK(v.valid(), "fill is not valid: %s", v.summary().c_str());
    std::set<Index> allowed = shell_vertices, used;
    for (const Tri& c : constraints) allowed.insert(c.begin(), c.end());
    allowed.insert(free_points.begin(), free_points.end());
    double worst_lo = HUGE_VAL, worst_hi = HUGE_VAL;
    for (const Tet& t : r.tets) {
      for (Index v : t) {
        FUZZ_CHECK(allowed.count(v), "fill uses vertex %d, not a cavity vertex", v);
        used.insert(v);
      }
      for (Index v : allowed)
        FUZZ_CHECK(std::find(t.begin(), t.end(), v) != t.end() || !fuzz::in_closed_tet(p, t, p[v]),
                   "cavity vertex %d lies in tet (%d,%d,%d,%d)", v, t[0], t[1], t[2], t[3]);
      const auto [lo, hi] = quality_range(p, t, options.measure);
      // A positive tet whose quality rounds to 0 or below counts as the smallest
      // positive double (cavity_search.h): allowed at thresholds below it.
      FUZZ_CHECK(hi > options.threshold ||
                     options.threshold < std::numeric_limits<double>::denorm_min(),
                 "tet quality %g..%g not above the threshold %g", lo, hi, options.threshold);
      worst_lo = std::min(worst_lo, lo);
      worst_hi = std::min(worst_hi, hi);
    }
    for (Index v : free_points) FUZZ_CHECK(used.count(v), "free point %d is not used", v);
    FUZZ_CHECK(r.min_quality >= worst_lo - 1e-12 && r.min_quality <= worst_hi + 1e-12,
               "min_quality %g, tets' worst %g..%g", r.min_quality, worst_lo, worst_hi);
    // Qualities are floating point (noise for near-flat tets, and dependent
    // on vertex order there): optimality is checked up to 1e-12.
    if (r.status == CavityStatus::optimal && witness)
      FUZZ_CHECK(worst_hi >= subset_min - 1e-12,
                 "optimal fill's worst quality %g (at best %g) below the subset's %g", r.min_quality,
                 worst_hi, subset_min);
  }
  // Determinism: the same input again gives the same answer.
  const CavityResult again = fill_cavity(view(p), shell, constraints, free_points, options);
  FUZZ_CHECK(again.status == r.status && again.tets == r.tets && again.nodes == r.nodes,
             "second run differs: %s/%s, %zu/%zu tets", to_string(r.status), to_string(again.status),
             r.tets.size(), again.tets.size());
  return 0;
}
