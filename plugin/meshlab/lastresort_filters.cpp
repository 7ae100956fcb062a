#include "lastresort_filters.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <new>
#include <numeric>
#include <string>

#include "lastresort/analysis.h"
#include "lastresort/boundary_recovery.h"
#include "lastresort/delaunay.h"
#include "lastresort/errors.h"
#include "lastresort/improve.h"
#include "lastresort/medit_io.h"

namespace lastresort::meshlab {
namespace {

// The tet mesh a filter works on, and the layer expressed over its points.
struct Prepared {
  TetMesh mesh;
  std::string origin;               // for the log: the file, or "Delaunay of N points"
  Index flipped = 0;                // tets of the file turned to positive orientation
  bool matched = false;             // vertex_point and surface are set
  std::vector<Index> vertex_point;  // layer vertex → mesh point
  std::vector<Tri> surface;         // layer faces over mesh points (same order)
};

std::string format(const char* fmt, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, value);
  return buf;
}

void match_layer(const SurfaceLayer& layer, Prepared& p) {
  if (p.vertex_point.empty()) p.vertex_point = match_vertices(layer.vertices, p.mesh.points);
  const auto n = static_cast<Index>(layer.vertices.size());
  p.surface.reserve(layer.faces.size());
  for (std::size_t f = 0; f < layer.faces.size(); ++f) {
    Tri t;
    for (int k = 0; k < 3; ++k) {
      const Index v = layer.faces[f][k];
      if (v < 0 || v >= n)
        throw Error(ErrorCode::invalid_argument, "face " + std::to_string(f) + " uses a vertex index out of range",
                    ElementKind::face, {{static_cast<Index>(f)}});
      t[k] = p.vertex_point[v];
    }
    p.surface.push_back(t);
  }
  p.matched = true;
}

// need_surface: the filter uses the layer as Θ (matching its vertices to tet points).
void prepare(const SurfaceLayer& layer, const TetSource& source, bool need_surface, Prepared& p) {
  if (source.delaunay) {
    std::vector<Point>& points = p.mesh.points;
    points.reserve(layer.vertices.size() + source.interior_points.size());
    for (const FloatPoint& v : layer.vertices) points.push_back({v[0], v[1], v[2]});
    for (const FloatPoint& v : source.interior_points) points.push_back({v[0], v[1], v[2]});
    DelaunayResult d = delaunay(view(points));
    p.mesh.tets = std::move(d.tets);
    p.origin = "the Delaunay tetrahedralization of " + std::to_string(points.size()) + " points";
    // Layer vertex i is point i; a duplicated layer vertex is two layer vertices on one point.
    const auto nv = static_cast<Index>(layer.vertices.size());
    std::vector<std::vector<Index>> shared;
    for (const auto& [duplicate, kept] : d.duplicates)
      if (duplicate < nv) shared.push_back({kept}), shared.push_back({duplicate});
    if (!shared.empty()) {
      std::sort(shared.begin(), shared.end());
      shared.erase(std::unique(shared.begin(), shared.end()), shared.end());
      throw Error(ErrorCode::unmatched_vertex,
                  std::to_string(shared.size()) + " vertices of the layer are duplicates of each other: "
                  "remove duplicated vertices first",
                  ElementKind::vertex, std::move(shared));
    }
    p.vertex_point.resize(layer.vertices.size());
    std::iota(p.vertex_point.begin(), p.vertex_point.end(), 0);
  } else {
    if (source.tet_file.empty())
      throw Error(ErrorCode::invalid_argument,
                  "no tet mesh: give a tet mesh file (.mesh, .node, .ele) or check the Delaunay option");
    TetMeshFile file = read_tet_mesh_file(source.tet_file);
    p.mesh = std::move(file.mesh);
    p.origin = source.tet_file;
    p.flipped = orient_tets_positive(p.mesh);
  }
  if (need_surface) match_layer(layer, p);
}

std::string mesh_summary(const Prepared& p) {
  std::string s = std::to_string(p.mesh.tets.size()) + " tets over " + std::to_string(p.mesh.points.size()) +
                  " points from " + p.origin;
  if (p.flipped) s += " (" + std::to_string(p.flipped) + " tets reoriented)";
  return s;
}

// A layer of triangles over its own compacted copy of the used points.
NewLayer triangles_layer(const std::string& name, const std::vector<Point>& points, const std::vector<Tri>& faces,
                         std::vector<double> face_quality = {}, bool selected = false) {
  NewLayer layer;
  layer.name = name;
  layer.selected = selected;
  layer.face_quality = std::move(face_quality);
  std::vector<Index> remap(points.size(), -1);
  layer.faces.reserve(faces.size());
  for (const Tri& f : faces) {
    Tri g;
    for (int k = 0; k < 3; ++k) {
      Index& r = remap[f[k]];
      if (r < 0) {
        r = static_cast<Index>(layer.points.size());
        layer.points.push_back(points[f[k]]);
      }
      g[k] = r;
    }
    layer.faces.push_back(g);
  }
  return layer;
}

NewLayer boundary_layer(const std::string& name, const std::vector<Point>& points, const std::vector<Tet>& tets) {
  std::vector<Tri> faces;
  for (const BoundaryFace& b : boundary_faces(tets)) faces.push_back(b.vertices);
  return triangles_layer(name, points, faces);
}

// The faces of the tets with quality <= threshold, each with its tet's quality; logs the count.
NewLayer low_quality_layer(const std::vector<Point>& points, const std::vector<Tet>& tets,
                           const FilterParams& params, Outcome& out) {
  const std::vector<double> q = tet_qualities(view(points), tets, params.measure);
  std::vector<Tri> faces;
  std::vector<double> quality;
  Index count = 0;
  double worst = 1;
  for (std::size_t t = 0; t < tets.size(); ++t) {
    worst = std::min(worst, q[t]);
    if (!(q[t] <= params.threshold)) continue;
    ++count;
    for (const auto& lf : kTetFaces) {
      faces.push_back({tets[t][lf[0]], tets[t][lf[1]], tets[t][lf[2]]});
      quality.push_back(q[t]);
    }
  }
  out.log.push_back(std::to_string(count) + " of " + std::to_string(tets.size()) + " tets have " +
                    to_string(params.measure) + " <= " + format("%g", params.threshold) +
                    (tets.empty() ? std::string() : " (worst " + format("%.4g", worst) + ")"));
  return triangles_layer("low-quality tetrahedra", points, faces, std::move(quality), true);
}

void select_faces(const SurfaceLayer& layer, std::vector<Index> faces, Outcome& out) {
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  std::vector<Index> vertices;
  for (Index f : faces)
    for (Index v : layer.faces[f]) vertices.push_back(v);
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  out.selected_faces = std::move(faces);
  out.selected_vertices = std::move(vertices);
}

// Turns a core error into a message plus the offending elements selected on the
// layer (or, for tets, shown as a layer of their faces).
Outcome failure(const std::string& filter, const Error& e, const SurfaceLayer& layer, const Prepared& p) {
  Outcome out;
  out.ok = false;
  out.error = filter + ": " + e.what() + " [" + to_string(e.code()) + "]";
  const auto nf = static_cast<Index>(layer.faces.size());
  const auto nv = static_cast<Index>(layer.vertices.size());
  // Mesh point → layer vertices (once matched, the core speaks of mesh points).
  std::multimap<Index, Index> point_vertices;
  if (p.matched)
    for (std::size_t v = 0; v < p.vertex_point.size(); ++v) point_vertices.insert({p.vertex_point[v], static_cast<Index>(v)});
  auto layer_vertices = [&](Index i) {
    std::vector<Index> vs;
    if (!p.matched) {
      if (i >= 0 && i < nv) vs.push_back(i);
    } else {
      auto [a, b] = point_vertices.equal_range(i);
      for (auto it = a; it != b; ++it) vs.push_back(it->second);
    }
    return vs;
  };
  // Layer faces by sorted vertex triple and by edge, to find named faces and edges in O(log n).
  std::vector<std::pair<Tri, Index>> face_keys;
  std::vector<std::pair<Edge, Index>> edge_keys;
  if (p.matched) {
    for (Index f = 0; f < nf; ++f) {
      face_keys.push_back({sorted_face(p.surface[f]), f});
      for (int k = 0; k < 3; ++k) edge_keys.push_back({sorted_edge(p.surface[f][k], p.surface[f][(k + 1) % 3]), f});
    }
    std::sort(face_keys.begin(), face_keys.end());
    std::sort(edge_keys.begin(), edge_keys.end());
  }
  auto faces_with = [](const auto& keys, const auto& key, std::vector<Index>& faces) {
    auto it = std::lower_bound(keys.begin(), keys.end(), std::make_pair(key, Index(-1)));
    for (; it != keys.end() && it->first == key; ++it) faces.push_back(it->second);
  };
  std::vector<Index> faces, vertices;
  std::vector<Tri> tet_faces;
  for (const std::vector<Index>& el : e.elements()) {
    switch (e.element_kind()) {
      case ElementKind::face:
        if (el.size() == 1 && el[0] >= 0 && el[0] < nf) {
          faces.push_back(el[0]);
        } else if (el.size() == 3) {
          faces_with(face_keys, sorted_face({el[0], el[1], el[2]}), faces);
        }
        break;
      case ElementKind::edge:
        if (el.size() == 2) {
          faces_with(edge_keys, sorted_edge(el[0], el[1]), faces);
          for (Index i : el)
            for (Index v : layer_vertices(i)) vertices.push_back(v);
        }
        break;
      case ElementKind::vertex:
        if (!el.empty())
          for (Index v : layer_vertices(el[0])) vertices.push_back(v);
        break;
      case ElementKind::tet:
        if (el.size() == 1 && el[0] >= 0 && el[0] < static_cast<Index>(p.mesh.tets.size())) {
          const Tet& t = p.mesh.tets[el[0]];
          for (const auto& lf : kTetFaces) tet_faces.push_back({t[lf[0]], t[lf[1]], t[lf[2]]});
        }
        break;
      case ElementKind::none:
        break;
    }
  }
  select_faces(layer, faces, out);
  // Vertices named on their own (e.g. unmatched ones) are selected too, with their faces.
  if (!vertices.empty()) {
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    for (Index f = 0; f < nf; ++f)
      for (Index v : layer.faces[f])
        if (std::binary_search(vertices.begin(), vertices.end(), v)) faces.push_back(f);
    if (e.element_kind() != ElementKind::edge) select_faces(layer, faces, out);
    std::vector<Index> all = out.selected_vertices;
    all.insert(all.end(), vertices.begin(), vertices.end());
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    out.selected_vertices = std::move(all);
  }
  if (!tet_faces.empty())
    out.layers.push_back(triangles_layer("offending tetrahedra", p.mesh.points, tet_faces, {}, true));
  out.log.push_back(out.error);
  return out;
}

template <class Body>
Outcome run(const std::string& filter, const SurfaceLayer& layer, Body&& body) {
  Prepared prepared;
  try {
    Outcome out;
    body(prepared, out);
    for (std::string& line : out.log) line = filter + ": " + line;
    return out;
  } catch (const Error& e) {
    return failure(filter, e, layer, prepared);
  } catch (const std::bad_alloc&) {
    Outcome out;
    out.ok = false;
    out.error = filter + ": out of memory";
    return out;
  }
}

void write_output(const FilterParams& params, const std::vector<Point>& points, const std::vector<Tet>& tets,
                  const std::vector<Index>& materials, const std::vector<Tri>& surface, Outcome& out) {
  if (params.output_file.empty()) return;
  TetMeshFile file;
  file.mesh.points = points;
  file.mesh.tets = tets;
  file.mesh.materials = materials;
  file.triangles = surface;
  write_tet_mesh_file(params.output_file, file);
  out.log.push_back("wrote " + std::to_string(tets.size()) + " tets to " + params.output_file);
}

ImproveOptions improve_options(const FilterParams& params) {
  ImproveOptions options;
  options.threshold = params.threshold;
  options.measure = params.measure;
  options.time_budget_seconds = params.time_budget;
  return options;
}

// The log line of an improvement: elements improved, worst and mean quality and
// slivers before and after, what was left and why.
void log_improvement(const ImproveResult& r, std::size_t tets, const FilterParams& params, Outcome& out) {
  std::map<std::string, Index> reasons;
  Index on_surface = 0;
  for (const UnimprovedElement& u : r.unimproved) {
    ++reasons[to_string(u.reason)];
    on_surface += u.on_surface;
  }
  std::string line = "quality improvement: " + std::to_string(r.improved_elements) + " elements improved, worst " +
                     to_string(params.measure) + " " + format("%.4g", r.min_quality_before) + " -> " +
                     format("%.4g", r.min_quality_after) + ", mean " + format("%.4g", r.mean_quality_before) +
                     " -> " + format("%.4g", r.mean_quality_after) + ", slivers " +
                     std::to_string(r.quality_before.slivers) + " -> " +
                     std::to_string(r.quality_after.slivers) + " (" + std::to_string(r.cavities) +
                     " cavities, " + std::to_string(r.nodes) + " search nodes); " + std::to_string(tets) +
                     " tets; " + (r.valid ? "valid" : "NOT valid");
  for (const auto& [reason, n] : reasons) line += "; " + std::to_string(n) + " left: " + reason;
  if (!r.unimproved.empty())
    line += " (" + std::to_string(on_surface) + " of them with all four vertices on the surface)";
  out.log.push_back(line);
}

// Runs the core's quality improvement on (points, tets, materials) in place, keeping `surface`.
void improve_in_place(const std::vector<Point>& points, std::vector<Tet>& tets, std::vector<Index>& materials,
                      const std::vector<Tri>& surface, const FilterParams& params, Outcome& out) {
  ImproveResult r = improve_quality(view(points), tets, surface, materials, improve_options(params));
  log_improvement(r, r.tets.size(), params, out);
  tets = std::move(r.tets);
  materials = std::move(r.materials);
}

}  // namespace

Outcome select_missing_faces(const SurfaceLayer& layer, const TetSource& source) {
  return run("Select Missing Boundary Faces", layer, [&](Prepared& p, Outcome& out) {
    prepare(layer, source, true, p);
    const std::vector<Index> missing = missing_faces(p.mesh.tets, p.surface);
    const std::vector<Edge> edges = missing_edges(p.mesh.tets, p.surface);
    select_faces(layer, missing, out);
    out.log.push_back(std::to_string(missing.size()) + " of " + std::to_string(layer.faces.size()) +
                      " surface faces and " + std::to_string(edges.size()) +
                      " surface edges are missing from the tet mesh (" + mesh_summary(p) + ")");
  });
}

Outcome select_low_quality_tets(const SurfaceLayer& layer, const TetSource& source, const FilterParams& params) {
  return run("Select Low-Quality Tetrahedra", layer, [&](Prepared& p, Outcome& out) {
    prepare(layer, source, false, p);
    out.log.push_back(mesh_summary(p));
    out.layers.push_back(low_quality_layer(p.mesh.points, p.mesh.tets, params, out));
  });
}

double default_threshold(FilterKind kind) {
  switch (kind) {
    case FilterKind::recover: return RecoveryOptions{}.threshold;
    case FilterKind::improve: return ImproveOptions{}.threshold;
    default: return 0.1;
  }
}

Outcome recover_boundary_filter(const SurfaceLayer& layer, const TetSource& source, const FilterParams& params) {
  return run("Tetrahedral Boundary Recovery", layer, [&](Prepared& p, Outcome& out) {
    prepare(layer, source, true, p);
    // The improvement's threshold picks its targets, and the tets shown as low quality.
    FilterParams improve = params;
    improve.threshold = params.improve_threshold;
    RecoveryOptions options;
    options.threshold = params.threshold;
    options.measure = params.measure;
    options.time_budget_seconds = params.time_budget;
    // In the recovery's call: the recovered mesh is not checked again.
    options.improve = params.improve_after;
    options.improvement = improve_options(improve);
    RecoveryResult r = recover_boundary(view(p.mesh.points), p.mesh.tets, p.surface, p.mesh.materials, options);
    out.log.push_back(mesh_summary(p));
    std::vector<Index> unrecovered;
    std::map<std::string, Index> reasons;
    for (const UnrecoveredFace& u : r.unrecovered) {
      unrecovered.push_back(u.face);
      unrecovered.insert(unrecovered.end(), u.intersecting_faces.begin(), u.intersecting_faces.end());
      ++reasons[to_string(u.reason)];
    }
    select_faces(layer, unrecovered, out);
    std::string line = "path " + std::string(to_string(r.path_used)) + ": " +
                       std::to_string(r.missing_faces_before) + " faces missing before, " +
                       std::to_string(r.missing_faces_after) + " after (" + std::to_string(r.recovered_faces) +
                       " recovered, " + std::to_string(r.flips) + " flips, " + std::to_string(r.cavities) +
                       " cavities, " + std::to_string(r.nodes) +
                       " search nodes, " + std::to_string(r.steiner_points) + " Steiner points); " +
                       std::to_string(r.tets.size()) + " tets; " + (r.valid ? "valid" : "NOT valid");
    for (const auto& [reason, n] : reasons) line += "; " + std::to_string(n) + " unrecovered: " + reason;
    out.log.push_back(line);
    const QualityStats& qb = r.quality_before;
    const QualityStats& qa = r.improved ? r.improvement.quality_before : r.quality_after;  // recovered
    out.log.push_back("quality (" + std::string(to_string(qb.measure)) + ") min " + format("%.4g", qb.min) +
                      " -> " + format("%.4g", qa.min) + ", mean " + format("%.4g", qb.mean) + " -> " +
                      format("%.4g", qa.mean) + ", slivers " + std::to_string(qb.slivers) + " -> " +
                      std::to_string(qa.slivers));
    if (r.improved) log_improvement(r.improvement, r.tets.size(), improve, out);
    std::string times = "time " + format("%.3f", r.timings.total) + " s:";
    for (const auto& [phase, seconds] : r.timings.named())
      if (seconds > 0 && std::string(phase) != "total") times += std::string(" ") + phase + " " + format("%.3f", seconds);
    out.log.push_back(times);
    out.layers.push_back(boundary_layer("boundary before", p.mesh.points, p.mesh.tets));
    out.layers.push_back(boundary_layer("boundary after", r.points, r.tets));
    out.layers.push_back(low_quality_layer(r.points, r.tets, improve, out));
    write_output(params, r.points, r.tets, r.materials, p.surface, out);
  });
}

Outcome improve_quality_filter(const SurfaceLayer& layer, const TetSource& source, const FilterParams& params) {
  return run("Tetrahedral Quality Improvement", layer, [&](Prepared& p, Outcome& out) {
    prepare(layer, source, true, p);
    out.log.push_back(mesh_summary(p));
    std::vector<Tet> tets = p.mesh.tets;
    std::vector<Index> materials = p.mesh.materials;
    improve_in_place(p.mesh.points, tets, materials, p.surface, params, out);
    out.layers.push_back(low_quality_layer(p.mesh.points, tets, params, out));
    write_output(params, p.mesh.points, tets, materials, p.surface, out);
  });
}

}  // namespace lastresort::meshlab
