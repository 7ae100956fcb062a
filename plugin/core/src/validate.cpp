// The exact validator. One pass of exact orient3d over the tets, one sort-based
// face table (see internal/mesh_faces.h) and a merge of its faces, in key
// order, with the sorted surface triangles: O(#T + #Θ log #Θ) with small
// constants, so it can run as the postcondition of every pipeline.
#include "lastresort/validate.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "internal/concurrent_union_find.h"
#include "internal/parallel.h"
#include "internal/exact_range.h"
#include "internal/huge_pages.h"
#include "internal/input_mesh.h"
#include "internal/winding.h"
#include "internal/mesh_faces.h"
#include "internal/release.h"
#include "lastresort/errors.h"
#include "lastresort/predicates.h"
#include "lastresort/surface.h"
#include "lastresort/tet_mesh.h"

namespace lastresort {

using internal::FaceUse;

namespace {

bool finite_point(const double* p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

// Element-wise comparison of sorted triples (std::array's < goes through memcmp).
bool key_less(const Tri& x, const Tri& y) {
  if (x[0] != y[0]) return x[0] < y[0];
  if (x[1] != y[1]) return x[1] < y[1];
  return x[2] < y[2];
}

// One surface triangle as its sorted key, with its orientation parity.
struct SurfaceKey {
  Tri key;
  std::uint8_t odd;
  Index index;
};

std::vector<SurfaceKey> sorted_surface(PointsView points, const std::vector<Tri>& surface) {
  std::vector<std::vector<Index>> bad;
  std::vector<SurfaceKey> keys;
  keys.reserve(surface.size());
  for (std::size_t f = 0; f < surface.size(); ++f) {
    Tri k = surface[f];
    if (std::any_of(k.begin(), k.end(), [&](Index v) { return v < 0 || v >= points.count; }))
      bad.push_back({static_cast<Index>(f)});
    const bool odd = internal::sort_triple(k[0], k[1], k[2]);
    keys.push_back({k, static_cast<std::uint8_t>(odd), static_cast<Index>(f)});
  }
  if (!bad.empty()) {
    const std::string message = std::to_string(bad.size()) +
                                " surface triangle(s) with a vertex index outside [0, " +
                                std::to_string(points.count) + "), the first is triangle " +
                                std::to_string(bad.front().front());
    throw Error(ErrorCode::invalid_argument, message, ElementKind::face, std::move(bad));
  }
  std::sort(keys.begin(), keys.end(), [](const SurfaceKey& x, const SurfaceKey& y) {
    return key_less(x.key, y.key) || (!key_less(y.key, x.key) && x.index < y.index);
  });
  return keys;
}

Tri outward_face(const Tet& t, int local) {
  const auto& f = kTetFaces[local];
  return {t[f[0]], t[f[1]], t[f[2]]};
}

template <class T>
void append_list(std::ostringstream& out, const std::vector<T>& items, const char* what,
                 void (*print)(std::ostringstream&, const T&)) {
  if (items.empty()) return;
  constexpr std::size_t kShown = 5;
  out << items.size() << ' ' << what << ':';
  for (std::size_t i = 0; i < items.size() && i < kShown; ++i) {
    out << ' ';
    print(out, items[i]);
  }
  if (items.size() > kShown) out << " ...";
  out << '\n';
}

void print_index(std::ostringstream& out, const Index& i) { out << i; }
void print_tri(std::ostringstream& out, const Tri& t) {
  out << '(' << t[0] << ',' << t[1] << ',' << t[2] << ')';
}

// The crossings among a subset of known triangles: subset_index[f] is the known
// triangle that is face f (every one present), the result indexes the faces.
std::vector<std::array<Index, 2>> crossings_of_subset(const internal::KnownCrossings& known,
                                                      const std::vector<Index>& subset_index) {
  std::vector<Index> face_of(known.triangles.size(), -1);
  for (std::size_t f = 0; f < subset_index.size(); ++f)
    face_of[subset_index[f]] = static_cast<Index>(f);
  std::vector<std::array<Index, 2>> out;
  for (const auto& pair : known.pairs)
    if (face_of[pair[0]] >= 0 && face_of[pair[1]] >= 0)
      out.push_back({face_of[pair[0]], face_of[pair[1]]});
  return out;
}

// The crossings of `faces` taken from `known`, or nothing when some face is not
// a known triangle (matched as vertex sets: crossing is orientation-free).
std::optional<std::vector<std::array<Index, 2>>> crossings_from(
    PointsView points, const internal::KnownCrossings& known, const std::vector<Tri>& faces) {
  const std::vector<SurfaceKey> keys = sorted_surface(points, known.triangles);
  auto below = [](const SurfaceKey& k, const Tri& t) { return key_less(k.key, t); };
  std::vector<Index> known_index(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Tri key = sorted_face(faces[f]);
    const auto it = std::lower_bound(keys.begin(), keys.end(), key, below);
    if (it == keys.end() || it->key != key) return std::nullopt;
    known_index[f] = it->index;
  }
  return crossings_of_subset(known, known_index);
}

}  // namespace

std::string ValidationReport::summary() const {
  if (valid()) return "valid";
  std::ostringstream out;
  append_list(out, out_of_range_tets, "tets with a vertex index out of range", print_index);
  append_list(out, non_positive_tets, "tets not positively oriented (inverted or flat)", print_index);
  append_list(out, overshared_faces, "faces in more than two tets", print_tri);
  append_list(out, misoriented_faces, "faces shared with the same orientation", print_tri);
  append_list(out, overlapping_tets, "tets overlapped by another part of the mesh", print_index);
  append_list(out, extra_boundary_faces, "boundary faces not on the surface", print_tri);
  append_list(out, flipped_boundary_faces, "boundary faces oriented against the surface", print_tri);
  append_list(out, missing_surface_faces, "surface triangles missing from the mesh", print_index);
  append_list(out, missing_vertices, "surface vertices used by no tet", print_index);
  append_list(out, material_mismatch_faces,
              "surface triangles inside the mesh not separating two materials", print_index);
  std::string s = out.str();
  if (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

ValidationReport validate(PointsView points, TetsView tets,
                          const std::vector<Tri>& surface, const std::vector<Index>& materials) {
  return internal::validate_with_adjacency(points, tets, surface, materials, nullptr);
}

ValidationReport internal::validate_with_adjacency(
    PointsView points, TetsView tets, const std::vector<Tri>& surface,
    const std::vector<Index>& materials, std::vector<std::array<Index, 4>>* adjacency,
    const KnownCrossings* known, KnownCrossings* boundary) {
  if (points.count < 0 || (points.count > 0 && points.data == nullptr))
    throw Error(ErrorCode::invalid_argument, "validate: invalid point array");
  const internal::ExactRangePoints in_range(points, "validate");
  points = in_range.view();
  if (!materials.empty() && materials.size() != tets.size())
    throw Error(ErrorCode::invalid_argument,
                "validate: " + std::to_string(materials.size()) + " materials for " +
                    std::to_string(tets.size()) + " tets");
  const std::vector<SurfaceKey> theta = sorted_surface(points, surface);

  ValidationReport report;
  // Tets that cannot take part in face matching: out of range, or a repeated
  // vertex (no proper faces). Flat and inverted tets with distinct vertices do
  // take part, so that one bad tet does not also show up as boundary faces.
  // Each tet's verdict, computed on every core in fixed chunks (orient3d is most
  // of it), then listed in tet order.
  enum Verdict : char { kPositive = 0, kOutOfRange = 1, kNotPositive = 2, kRepeated = 3 };
  std::vector<char> verdict(tets.size());
  constexpr std::size_t kChunk = std::size_t{1} << 16;
  const int chunks = static_cast<int>((tets.size() + kChunk - 1) / kChunk);
  internal::parallel_for(chunks, internal::worker_count(chunks, 0), [&](int chunk, int) {
    const std::size_t end = std::min(tets.size(), (static_cast<std::size_t>(chunk) + 1) * kChunk);
    for (std::size_t t = static_cast<std::size_t>(chunk) * kChunk; t < end; ++t) {
      const Tet& v = tets[t];
      // The points of a large mesh's tets are scattered: fetch a few tets ahead.
      if (t + 8 < end)
        for (Index i : tets[t + 8])
          if (i >= 0 && i < points.count) __builtin_prefetch(points[i]);
      if (std::any_of(v.begin(), v.end(), [&](Index i) { return i < 0 || i >= points.count; })) {
        verdict[t] = kOutOfRange;
        continue;
      }
      if (v[0] == v[1] || v[0] == v[2] || v[0] == v[3] || v[1] == v[2] || v[1] == v[3] ||
          v[2] == v[3]) {
        verdict[t] = kRepeated;
        continue;
      }
      const double *a = points[v[0]], *b = points[v[1]], *c = points[v[2]], *d = points[v[3]];
      // Non-finite coordinates have no orientation: report the tet rather than guess.
      const bool finite = finite_point(a) && finite_point(b) && finite_point(c) && finite_point(d);
      verdict[t] = finite && orient3d(a, b, c, d) > 0 ? kPositive : kNotPositive;
    }
  });
  std::vector<char> skip(tets.size(), 0);
  std::vector<char> used(static_cast<std::size_t>(points.count), 0);
  for (std::size_t t = 0; t < tets.size(); ++t) {
    if (verdict[t] == kPositive) {
      for (Index i : tets[t]) used[i] = 1;
      continue;
    }
    if (verdict[t] == kOutOfRange) {
      report.out_of_range_tets.push_back(static_cast<Index>(t));
      skip[t] = 1;
      continue;
    }
    for (Index i : tets[t]) used[i] = 1;
    // Flat and inverted tets with distinct vertices do take part in face matching.
    skip[t] = verdict[t] == kRepeated;
    report.non_positive_tets.push_back(static_cast<Index>(t));
  }
  internal::release(verdict);

  internal::FaceTable table = internal::build_face_table(tets, points.count, skip);
  const bool with_surface = !surface.empty();
  std::vector<char> present(surface.size(), 0);
  // Face-connected parts and the mesh boundary, for the overlap test.
  internal::ConcurrentUnionFind parts(tets.size());
  if (adjacency) {
    internal::reserve_huge(*adjacency, tets.size());
    adjacency->assign(tets.size(), {-1, -1, -1, -1});
  }
  // The faces in fixed ranges of smallest vertex on every core, each range
  // listing what it finds; the lists joined in range order are those of one
  // pass in key order, so the report does not depend on the thread count.
  struct RangeFindings {
    std::vector<Tri> overshared, misoriented, boundary, extra_boundary, flipped_boundary;
    std::vector<Index> boundary_owner;  // the tet of each mesh boundary face
    std::vector<Index> boundary_theta;  // its surface triangle, or -1
    std::vector<Index> material_mismatch;
  };
  constexpr Index kVerticesPerRange = 1 << 14;
  const Index vertex_count = table.vertex_count();
  const int ranges = static_cast<int>((vertex_count + kVerticesPerRange - 1) / kVerticesPerRange);
  std::vector<RangeFindings> found(static_cast<std::size_t>(ranges));
  internal::parallel_for(ranges, internal::worker_count(ranges, 0), [&](int range, int) {
    RangeFindings& out = found[static_cast<std::size_t>(range)];
    const Index first_vertex = static_cast<Index>(range) * kVerticesPerRange;
    const Index last_vertex = std::min(vertex_count, first_vertex + kVerticesPerRange);
    // First Θ key not below the current face key.
    const Index lowest = table.ids.to_global(first_vertex);
    std::size_t next = static_cast<std::size_t>(
        std::lower_bound(theta.begin(), theta.end(), lowest,
                         [](const SurfaceKey& k, Index v) { return k.key[0] < v; }) -
        theta.begin());
    table.for_each_face(first_vertex, last_vertex, [&](const Tri& key, const FaceUse* first,
                                                       const FaceUse* last) {
      const auto uses = last - first;
      if (adjacency && uses == 2 && first[0].odd() != first[1].odd()) {
        (*adjacency)[first[0].tet()][first[0].local()] = first[1].tet();
        (*adjacency)[first[1].tet()][first[1].local()] = first[0].tet();
      }
      if (uses > 2) out.overshared.push_back(key);
      if (uses == 2 && first[0].odd() == first[1].odd()) out.misoriented.push_back(key);
      if (uses == 1) {
        out.boundary.push_back(outward_face(tets[first->tet()], first->local()));
        out.boundary_owner.push_back(first->tet());
      }
      if (uses == 2) parts.unite(first[0].tet(), first[1].tet());
      if (!with_surface) return;

      while (next < theta.size() && theta[next].key < key) ++next;
      std::size_t end = next;
      bool same_orientation = false;
      for (; end < theta.size() && theta[end].key == key; ++end) {
        present[theta[end].index] = 1;  // Θ keys of one face: in this range only
        if (uses == 1 && theta[end].odd == first->odd()) same_orientation = true;
      }
      const bool on_surface = end > next;
      if (uses == 1) {
        out.boundary_theta.push_back(on_surface ? theta[next].index : -1);
        const Tri face = outward_face(tets[first->tet()], first->local());
        if (!on_surface) out.extra_boundary.push_back(face);
        else if (!same_orientation) out.flipped_boundary.push_back(face);
      } else if (uses == 2 && on_surface && !materials.empty() &&
                 materials[first[0].tet()] == materials[first[1].tet()]) {
        for (std::size_t k = next; k < end; ++k) out.material_mismatch.push_back(theta[k].index);
      }
    });
  });
  std::vector<Tri> mesh_boundary;
  std::vector<Index> boundary_owner;
  std::vector<Index> boundary_theta;
  auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
  for (const RangeFindings& r : found) {
    append(report.overshared_faces, r.overshared);
    append(report.misoriented_faces, r.misoriented);
    append(mesh_boundary, r.boundary);
    append(boundary_owner, r.boundary_owner);
    append(boundary_theta, r.boundary_theta);
    append(report.extra_boundary_faces, r.extra_boundary);
    append(report.flipped_boundary_faces, r.flipped_boundary);
    append(report.material_mismatch_faces, r.material_mismatch);
  }
  internal::release(found);

  table = {};  // the largest structure here: free it before the overlap tests
  // A conforming mesh covers each point of its union once: the winding number
  // of its boundary is 1 inside. A part lying over another part (sharing no
  // face with it) is inside the other's boundary too and winds 2 or more.
  // Checked at one interior point per part; a part overlapping itself has
  // boundary faces that cross, which are looked for below.
  if (report.overshared_faces.empty() && report.misoriented_faces.empty() &&
      report.out_of_range_tets.empty()) {
    // One sample per part: its smallest tet, its representative. (A skipped
    // tet is in no face and so alone in its part: no part with a tet in the
    // table has a skipped representative.)
    std::vector<Tet> samples;
    std::vector<Index> sample_ids;
    for (std::size_t t = 0; t < tets.size(); ++t) {
      if (skip[t] || !parts.is_representative(static_cast<Index>(t))) continue;
      samples.push_back(tets[t]);
      sample_ids.push_back(static_cast<Index>(t));
    }
    const std::vector<int> winding = internal::tet_windings(points, samples, mesh_boundary);
    for (std::size_t k = 0; k < samples.size(); ++k)
      if (winding[k] != internal::kUndecidedWinding && winding[k] != 1)
        report.overlapping_tets.push_back(sample_ids[k]);
    // Positive tets matched face to face cover each point as often as their
    // boundary winds around it, so the winding can only exceed 1 past boundary
    // faces that cross or overlap (a part folding over itself): those are
    // found exactly, and named by their tets.
    if (report.non_positive_tets.empty() && !mesh_boundary.empty()) {
      std::optional<std::vector<std::array<Index, 2>>> crossings;
      if (known != nullptr) {
        const bool boundary_on_surface =
            with_surface && std::find(boundary_theta.begin(), boundary_theta.end(), -1) ==
                                boundary_theta.end();
        crossings = boundary_on_surface && known->triangles == surface
                        ? crossings_of_subset(*known, boundary_theta)
                        : crossings_from(points, *known, mesh_boundary);
      }
      if (!crossings) {
        SurfaceCheckOptions crossing;
        crossing.allow_interfaces = true;  // only the crossings matter here
        crossings = check_surface(points, mesh_boundary, crossing).intersecting_pairs;
      }
      for (const auto& pair : *crossings)
        for (Index f : pair) report.overlapping_tets.push_back(boundary_owner[f]);
      if (boundary != nullptr) {
        boundary->pairs = std::move(*crossings);
        boundary->triangles = std::move(mesh_boundary);
      }
    }
    std::sort(report.overlapping_tets.begin(), report.overlapping_tets.end());
    report.overlapping_tets.erase(
        std::unique(report.overlapping_tets.begin(), report.overlapping_tets.end()),
        report.overlapping_tets.end());
  }

  if (with_surface) {
    for (std::size_t f = 0; f < surface.size(); ++f)
      if (!present[f]) report.missing_surface_faces.push_back(static_cast<Index>(f));
    std::vector<Index> vertices;
    for (const Tri& t : surface)
      for (Index v : t)
        if (!used[v]) vertices.push_back(v);
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    report.missing_vertices = std::move(vertices);
    std::sort(report.material_mismatch_faces.begin(), report.material_mismatch_faces.end());
  }
  return report;
}

}  // namespace lastresort
