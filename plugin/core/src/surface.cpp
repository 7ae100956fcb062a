// Checks of a triangulated surface: per-triangle validity, edge topology from
// a bucketed edge table, and exact self-intersections with candidate pairs
// from a bounding-box tree.
#include "lastresort/surface.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "internal/exact_range.h"
#include "internal/parallel.h"
#include "internal/bvh.h"
#include "internal/surface_crossings.h"
#include "internal/surface_twins.h"
#include "internal/surface_edges.h"
#include "lastresort/errors.h"
#include "lastresort/intersections.h"
#include "lastresort/predicates.h"
#include "lastresort/tet_mesh.h"

namespace lastresort {

namespace {

bool collinear(const double* a, const double* b, const double* c) {
  // The normal (b-a)×(c-a) is zero iff each of its components is: each
  // projected orientation is the exact sign of one component.
  return orient2d_projected(a, b, c, 0) == 0 && orient2d_projected(a, b, c, 1) == 0 &&
         orient2d_projected(a, b, c, 2) == 0;
}

// Non-finite coordinates have no geometry to check: refuse them, naming the vertices.
void require_finite(PointsView points, const std::vector<Tri>& surface,
                    const std::vector<char>& in_range) {
  std::vector<Index> bad;
  for (std::size_t f = 0; f < surface.size(); ++f) {
    if (!in_range[f]) continue;
    for (Index v : surface[f]) {
      const double* p = points[v];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) bad.push_back(v);
    }
  }
  if (bad.empty()) return;
  std::sort(bad.begin(), bad.end());
  bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
  std::vector<std::vector<Index>> elements;
  for (Index v : bad) elements.push_back({v});
  const std::string message = std::to_string(bad.size()) +
                              " surface vertex(es) with non-finite coordinates, the first is vertex " +
                              std::to_string(bad.front());
  throw Error(ErrorCode::non_finite, message, ElementKind::vertex, std::move(elements));
}

// Border, non-manifold and misoriented edges, from the edge table.
void check_edges(Index point_count, const std::vector<Tri>& surface,
                 const std::vector<char>& usable, bool allow_interfaces, SurfaceReport& report) {
  const internal::SurfaceEdges edges = internal::surface_edges(surface, point_count, usable);
  for (Index a = 0; a < point_count; ++a) {
    const internal::SurfaceEdgeUse* first = edges.uses.data() + edges.offsets[a];
    const internal::SurfaceEdgeUse* last = edges.uses.data() + edges.offsets[a + 1];
    for (const internal::SurfaceEdgeUse* it = first; it != last;) {
      const internal::SurfaceEdgeUse* run = it;
      while (run != last && run->larger() == it->larger()) ++run;
      const auto count = run - it;
      const Edge e{a, it->larger()};
      if (count == 1) {
        report.border_edges.push_back(e);
      } else if (count == 2) {
        if (it[0].reversed() == it[1].reversed()) report.misoriented_edges.push_back(e);
      } else if (!allow_interfaces) {
        report.non_manifold_edges.push_back(e);
      }
      it = run;
    }
  }
}

// Triangles (v,a,b) and (v,c,d) share exactly the vertex v. They meet beyond v
// iff the far edge of one meets the other: the intersection is convex and
// contains v, so if it has another point, the farthest point from v along that
// direction is where a triangle is left, which is on its far edge (leaving along
// an edge at v only happens at its far endpoint, which is on the far edge too).
bool meet_beyond_vertex(const double* v, const double* a, const double* b, const double* c,
                        const double* d) {
  // Exact culls first: a far edge whose box misses the other triangle's box
  // cannot meet it (this settles most fan neighbours without a predicate).
  const bool ab_may_meet = internal::boxes_overlap(internal::Box::of_points(a, b, b),
                                                   internal::Box::of_points(v, c, d));
  const bool cd_may_meet = internal::boxes_overlap(internal::Box::of_points(c, d, d),
                                                   internal::Box::of_points(v, a, b));
  if (!ab_may_meet && !cd_may_meet) return false;
  // When c and d are strictly on one side of the plane of (v,a,b), (v,c,d)
  // meets that plane only in v (and symmetrically).
  const int sc = orient3d(v, a, b, c), sd = orient3d(v, a, b, d);
  if (sc != 0 && sc == sd) return false;
  const int sa = orient3d(v, c, d, a), sb = orient3d(v, c, d, b);
  if (sa != 0 && sa == sb) return false;
  return (ab_may_meet && segment_triangle(a, b, v, c, d) != Contact::disjoint) ||
         (cd_may_meet && segment_triangle(c, d, v, a, b) != Contact::disjoint);
}

// Triangles (u,v,a) and (u,v,b) share the edge uv. They meet beyond it only
// when coplanar with a and b on the same side of uv (folded onto each other).
// In the plane, projecting along the normal's dominant axis preserves sides.
bool folded_onto_each_other(const double* u, const double* v, const double* a, const double* b) {
  if (orient3d(u, v, a, b) != 0) return false;
  const int axis = dominant_axis(u, v, a);
  return orient2d_projected(u, v, a, axis) == orient2d_projected(u, v, b, axis);
}

// Whether two non-degenerate, non-duplicate triangles intersect in more than
// what neighbours sharing vertices or an edge must share.
bool improper_contact(PointsView points, const Tri& s, const Tri& t) {
  int shared = 0;
  int s_at = -1, t_at = -1;  // positions of one shared vertex
  int s_free = -1, t_free = -1;  // with two shared: the vertices not in the other
  for (int i = 0; i < 3; ++i) {
    int j = 0;
    while (j < 3 && t[j] != s[i]) ++j;
    if (j < 3) {
      ++shared;
      s_at = i;
      t_at = j;
    } else {
      s_free = i;
    }
  }
  for (int j = 0; j < 3; ++j)
    if (t[j] != s[0] && t[j] != s[1] && t[j] != s[2]) t_free = j;
  auto P = [&](Index v) { return points[v]; };
  if (shared == 0)
    return triangle_triangle(P(s[0]), P(s[1]), P(s[2]), P(t[0]), P(t[1]), P(t[2])) !=
           Contact::disjoint;
  if (shared == 1)
    return meet_beyond_vertex(P(s[s_at]), P(s[(s_at + 1) % 3]), P(s[(s_at + 2) % 3]),
                              P(t[(t_at + 1) % 3]), P(t[(t_at + 2) % 3]));
  if (shared == 2)
    return folded_onto_each_other(P(s[(s_free + 1) % 3]), P(s[(s_free + 2) % 3]), P(s[s_free]),
                                  P(t[t_free]));
  return false;  // same vertex triple: reported as a duplicate instead
}

}  // namespace

internal::SurfaceBoxTree internal::surface_box_tree(PointsView points,
                                                    const std::vector<Tri>& surface,
                                                    const std::vector<char>& solid) {
  std::vector<Index> ids;
  std::vector<internal::Box> boxes;
  const auto count = static_cast<std::size_t>(std::count(solid.begin(), solid.end(), 1));
  ids.reserve(count);
  boxes.reserve(count);
  for (std::size_t f = 0; f < surface.size(); ++f) {
    if (!solid[f]) continue;
    const Tri& t = surface[f];
    ids.push_back(static_cast<Index>(f));
    boxes.push_back(internal::Box::of_points(points[t[0]], points[t[1]], points[t[2]]));
  }
  return {std::move(ids), internal::BoxTree(std::move(boxes))};
}

std::vector<std::array<Index, 2>> internal::surface_crossings(
    PointsView points, const std::vector<Tri>& surface, const std::vector<char>& solid,
    const std::vector<char>* faces_of_valid_mesh) {
  return surface_crossings(points, surface, surface_box_tree(points, surface, solid),
                           faces_of_valid_mesh);
}

std::vector<std::array<Index, 2>> internal::surface_crossings(
    PointsView points, const std::vector<Tri>& surface, const SurfaceBoxTree& boxes,
    const std::vector<char>* faces_of_valid_mesh) {
  const std::vector<Index>& ids = boxes.ids;
  const internal::BoxTree& tree = boxes.tree;
  const std::size_t count = ids.size();
  std::vector<std::vector<std::array<Index, 2>>> found;
  if (faces_of_valid_mesh != nullptr) {
    // Only the triangles that are not faces of the mesh look for partners,
    // in fixed chunks on every core; a pair of two of them is reported by its
    // first, a pair with a face of the mesh by the other.
    const std::vector<char>& mesh_face = *faces_of_valid_mesh;
    std::vector<Index> seekers;
    for (std::size_t i = 0; i < ids.size(); ++i)
      if (!mesh_face[ids[i]]) seekers.push_back(static_cast<Index>(i));
    constexpr std::size_t kChunk = 256;
    const int n = static_cast<int>((seekers.size() + kChunk - 1) / kChunk);
    found.resize(n);
    internal::parallel_for(n, internal::worker_count(n, 0), [&](int k, int) {
      const std::size_t end = std::min(seekers.size(), (k + 1) * kChunk);
      for (std::size_t q = k * kChunk; q < end; ++q) {
        const Index i = seekers[q];
        const Tri& seeker = surface[ids[i]];
        const internal::Box box =
            internal::Box::of_points(points[seeker[0]], points[seeker[1]], points[seeker[2]]);
        tree.for_each_overlapping(box, [&](Index j) {
          if (j == i || (!mesh_face[ids[j]] && j < i)) return;
          const Index s = std::min(ids[i], ids[j]), t = std::max(ids[i], ids[j]);
          if (improper_contact(points, surface[s], surface[t])) found[k].push_back({s, t});
        });
      }
    });
  } else {
    // Parts of the pair search on every core; the pairs are sorted at the end,
    // so the answer does not depend on the split. (From a few thousand
    // triangles the search takes milliseconds, far more than starting threads.)
    const std::vector<std::array<Index, 2>> tasks = tree.pair_tasks(count > 2000 ? 256 : 1);
    found.resize(tasks.size());
    const int n = static_cast<int>(tasks.size());
    internal::parallel_for(n, internal::worker_count(n, 0), [&](int k, int) {
      tree.for_each_overlapping_pair(tasks[k], [&](Index i, Index j) {
        const Index s = ids[i], t = ids[j];  // ids ascend with items, so s < t
        if (improper_contact(points, surface[s], surface[t])) found[k].push_back({s, t});
      });
    });
  }
  std::vector<std::array<Index, 2>> pairs;
  for (const auto& part : found) pairs.insert(pairs.end(), part.begin(), part.end());
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

SurfaceReport check_surface(PointsView points, const std::vector<Tri>& surface,
                            const SurfaceCheckOptions& options) {
  if (points.count < 0 || (points.count > 0 && points.data == nullptr))
    throw Error(ErrorCode::invalid_argument, "check_surface: invalid point array");
  const internal::ExactRangePoints exact(points, "check_surface");
  points = exact.view();
  SurfaceReport report;
  const std::size_t n = surface.size();
  std::vector<char> in_range(n, 0);
  for (std::size_t f = 0; f < n; ++f) {
    const Tri& t = surface[f];
    in_range[f] = std::all_of(t.begin(), t.end(), [&](Index v) { return v >= 0 && v < points.count; });
    if (!in_range[f]) report.out_of_range_triangles.push_back(static_cast<Index>(f));
  }
  require_finite(points, surface, in_range);

  // usable: takes part in edge topology; solid: also in intersection tests.
  // A repeated vertex has no proper edges; a collinear triangle keeps its edges
  // (it is part of the surface's combinatorics) but has no interior to test.
  std::vector<char> usable(n, 0), solid(n, 0);
  for (std::size_t f = 0; f < n; ++f) {
    if (!in_range[f]) continue;
    const Tri& t = surface[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      report.degenerate_triangles.push_back(static_cast<Index>(f));
      continue;
    }
    usable[f] = 1;
    if (collinear(points[t[0]], points[t[1]], points[t[2]]))
      report.degenerate_triangles.push_back(static_cast<Index>(f));
    else
      solid[f] = 1;
  }
  const internal::SurfaceRepeats repeats =
      internal::find_repeats(surface, usable, options.allow_interfaces);
  report.duplicate_triangles = repeats.duplicates;
  for (const auto& pair : repeats.twins) report.interface_twins.push_back(pair[1]);
  std::sort(report.interface_twins.begin(), report.interface_twins.end());
  // Repeats are left out of the edge and intersection tests.
  for (Index f : report.duplicate_triangles) usable[f] = solid[f] = 0;
  for (Index f : report.interface_twins) usable[f] = solid[f] = 0;

  check_edges(points.count, surface, usable, options.allow_interfaces, report);
  if (options.self_intersections) report.intersecting_pairs = internal::surface_crossings(points, surface, solid);
  return report;
}

}  // namespace lastresort
