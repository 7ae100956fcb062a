#include <nanobind/stl/string.h>

#include "arrays.h"
#include "reports.h"
#include "lastresort/boundary_recovery.h"

namespace lastresort::python {

namespace {

// RecoveryOptions from the Python layer's dict: path, threshold, measure,
// cavity_budget, max_growth, total_budget, time_budget, allow_steiner,
// optimize, threads, and improve (None, or improve_quality's options: the
// improvement in the same call).
RecoveryOptions recovery_options(const nb::dict& o) {
  RecoveryOptions options;
  options.path = parse_recovery_path(nb::cast<std::string>(o["path"]));
  options.threshold = nb::cast<double>(o["threshold"]);
  options.measure = parse_quality_measure(nb::cast<std::string>(o["measure"]));
  options.cavity_node_budget = nb::cast<std::int64_t>(o["cavity_budget"]);
  options.max_growth = nb::cast<int>(o["max_growth"]);
  options.total_node_budget = nb::cast<std::int64_t>(o["total_budget"]);
  options.time_budget_seconds = nb::cast<double>(o["time_budget"]);
  options.allow_steiner = nb::cast<bool>(o["allow_steiner"]);
  options.optimize = nb::cast<bool>(o["optimize"]);
  options.threads = nb::cast<int>(o["threads"]);
  const nb::handle improve = o["improve"];
  options.improve = !improve.is_none();
  if (options.improve) options.improvement = improve_options(nb::cast<nb::dict>(improve));
  return options;
}

nb::dict recovery_dict(RecoveryResult r) {
  nb::list unrecovered;
  for (const UnrecoveredFace& u : r.unrecovered) {
    nb::dict entry;
    entry["face"] = u.face;
    entry["vertices"] = nb::make_tuple(u.vertices[0], u.vertices[1], u.vertices[2]);
    entry["reason"] = to_string(u.reason);
    nb::list others;
    for (Index f : u.intersecting_faces) others.append(f);
    entry["intersecting_faces"] = others;
    unrecovered.append(entry);
  }
  nb::dict d;
  d["points"] = to_numpy(std::move(r.points));
  d["tets"] = to_numpy(std::move(r.tets));
  d["materials"] = to_numpy(std::move(r.materials));
  d["path"] = to_string(r.path_used);
  d["missing_faces_before"] = r.missing_faces_before;
  d["missing_faces_after"] = r.missing_faces_after;
  d["recovered_faces"] = r.recovered_faces;
  d["steiner_points"] = r.steiner_points;
  d["unrecovered"] = unrecovered;
  d["nodes"] = r.nodes;
  d["cavities"] = r.cavities;
  d["flips"] = r.flips;
  d["valid"] = r.valid;
  d["quality_before"] = stats_dict(r.quality_before);
  d["quality_after"] = stats_dict(r.quality_after);
  d["reversed_faces"] = to_numpy(std::move(r.reversed_faces));
  if (r.improved) d["improvement"] = improve_dict(std::move(r.improvement));
  nb::dict timings;
  for (const auto& [phase, seconds] : r.timings.named()) timings[phase] = seconds;
  d["timings"] = timings;
  return d;
}

}  // namespace

void bind_recovery(nb::module_& m) {
  m.def("recover_boundary", [](const PointsArray& points, const TetsArray& tets,
                               const TrisArray& surface, const IndexArray& materials,
                               const nb::dict& options) {
    const RecoveryOptions o = recovery_options(options);
    RecoveryResult r;
    {
      nb::gil_scoped_release release;  // the surface copy too: large meshes take a while
      const auto surface_rows = rows<3>(surface);
      const auto material_ids = indices(materials);
      r = recover_boundary(points_view(points), tets_view(tets), surface_rows, material_ids, o);
    }
    return recovery_dict(std::move(r));
  });
  m.def("recover_delaunay", [](const PointsArray& points, const TrisArray& surface, unsigned seed,
                               const nb::dict& options) {
    const RecoveryOptions o = recovery_options(options);
    DelaunayOptions delaunay_options;
    delaunay_options.seed = seed;
    RecoveryResult r;
    {
      nb::gil_scoped_release release;
      const auto surface_rows = rows<3>(surface);
      r = recover_delaunay(points_view(points), surface_rows, o, delaunay_options);
    }
    return recovery_dict(std::move(r));
  });
  m.def("carve_by_centroid", [](const PointsArray& points, const TetsArray& tets, const TrisArray& surface) {
    const auto surface_rows = rows<3>(surface);
    std::vector<Tet> kept;
    {
      nb::gil_scoped_release release;
      kept = carve_by_centroid(points_view(points), tets_view(tets), surface_rows);
    }
    return to_numpy(std::move(kept));
  });
}

}  // namespace lastresort::python
