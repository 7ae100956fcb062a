// recover_boundary (boundary_recovery.h) on small point sets: Θ is the
// outward boundary of a subset of the tets of another triangulation of the
// same points (the Delaunay one changed by exact 2-3 flips), so Θ is embedded
// and recoverable without new vertices; or (one input in four) arbitrary
// triangles over the points. The input mesh is the Delaunay tetrahedralization.
// Properties: an invalid Θ (open, non-manifold, degenerate, ...) gets a
// specific Error, never Error(internal); otherwise no vertex is added, the
// result's `valid` is the exact validator's verdict, a run that recovers every
// face is valid, an embedded Θ never reports intersecting input, and the same
// input twice gives the same result. No crash, no hang (bounded budgets).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <vector>

#include "fuzz_mesh_builders.h"
#include "lastresort/boundary_recovery.h"
#include "lastresort/surface.h"
#include "lastresort/validate.h"

using namespace lastresort;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Bytes in(data, size);
  const std::uint8_t flags = in.byte();
  const std::vector<Point> p = fuzz::points(in, 4, 14, fuzz::Range::moderate, /*finite_only=*/true);
  const auto delaunay_tets = fuzz::triangulate(p);
  if (!delaunay_tets) return 0;

  std::vector<Tri> theta;
  const bool embedded = flags % 4 != 0;
  if (embedded) {
    std::vector<Tet> other = *delaunay_tets;
    fuzz::random_flips(p, other, in, in.byte() % 12);
    theta = fuzz::boundary_of(fuzz::pick_tets(other, in));
  } else {
    const int n = 1 + in.byte() % 24;
    for (int k = 0; k < n; ++k) {
      Tri t;
      for (Index& v : t) v = static_cast<Index>(in.byte() % (p.size() + 1)) - (in.byte() == 255);
      theta.push_back(t);
    }
  }

  if (std::getenv("FUZZ_PRINT")) {
    fuzz::maybe_print(p);
    for (const Tri& t : theta) std::fprintf(stderr, "  tri {%d, %d, %d}\n", t[0], t[1], t[2]);
  }
  RecoveryOptions options;
  options.path = static_cast<RecoveryPath>((flags >> 2) % 3);
  options.cavity_node_budget = 500 + 50 * in.byte();
  options.max_growth = (flags >> 4) % 4;
  options.total_node_budget = 20000;

  RecoveryResult r;
  try {
    r = recover_boundary(view(p), *delaunay_tets, theta, {}, options);
  } catch (const Error& e) {
    fuzz::check_error(e, "recover_boundary");
    // An embedded boundary of tets is refused only where it is pinched.
    FUZZ_CHECK(!embedded || !fuzz::edge_manifold(theta) || !fuzz::vertex_manifold(theta),
               "recover_boundary refused an embedded manifold surface of %zu triangles: %s %s",
               theta.size(), to_string(e.code()), e.what());
    return 0;
  }
  FUZZ_CHECK(r.points == p, "points changed (%zu in, %zu out) without allow_steiner", p.size(), r.points.size());
  FUZZ_CHECK(r.steiner_points == 0, "%d Steiner points without allow_steiner", r.steiner_points);
  FUZZ_CHECK(r.materials.empty() || r.materials.size() == r.tets.size(), "%zu materials for %zu tets",
             r.materials.size(), r.tets.size());
  const ValidationReport v = validate(view(r.points), r.tets, theta, r.materials);
  FUZZ_CHECK(r.valid == v.valid(), "result says valid=%d, the validator: %s", int(r.valid), v.summary().c_str());
  // Accepted surfaces are closed, without degenerate or duplicate triangles
  // (edges in 3+ triangles may be material interfaces).
  SurfaceCheckOptions topology;
  topology.self_intersections = false;
  topology.allow_interfaces = true;
  const SurfaceReport s = check_surface(view(p), theta, topology);
  FUZZ_CHECK(s.closed() && s.degenerate_triangles.empty() && s.duplicate_triangles.empty() &&
                 s.out_of_range_triangles.empty(),
             "accepted a surface with %zu border edges, %zu degenerate, %zu duplicate, %zu out-of-range triangles",
             s.border_edges.size(), s.degenerate_triangles.size(), s.duplicate_triangles.size(),
             s.out_of_range_triangles.size());
  if (r.unrecovered.empty() && r.missing_faces_after == 0)
    FUZZ_CHECK(r.valid, "every face recovered but the mesh is not valid: %s", v.summary().c_str());
  for (const UnrecoveredFace& u : r.unrecovered) {
    FUZZ_CHECK(u.face >= 0 && static_cast<std::size_t>(u.face) < theta.size(), "unrecovered face %d", u.face);
    FUZZ_CHECK(!(embedded && u.reason == UnrecoveredReason::intersecting_input),
               "face %d of an embedded surface reported as intersecting", u.face);
  }
  const RecoveryResult again = recover_boundary(view(p), *delaunay_tets, theta, {}, options);
  FUZZ_CHECK(again.tets == r.tets && again.materials == r.materials && again.nodes == r.nodes,
             "second run differs: %zu/%zu tets", r.tets.size(), again.tets.size());
  return 0;
}
