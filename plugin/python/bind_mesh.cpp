#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>

#include "arrays.h"
#include "reports.h"
#include "lastresort/analysis.h"
#include "lastresort/quality.h"
#include "lastresort/surface.h"
#include "lastresort/tet_mesh.h"
#include "lastresort/validate.h"

namespace lastresort::python {

nb::dict stats_dict(const QualityStats& s) {
  nb::dict d;
  d["measure"] = to_string(s.measure);
  d["count"] = s.count;
  d["min"] = s.min;
  d["max"] = s.max;
  d["mean"] = s.mean;
  d["threshold"] = s.threshold;
  d["below_threshold"] = s.below_threshold;
  d["min_dihedral_deg"] = s.min_dihedral_deg;
  d["max_dihedral_deg"] = s.max_dihedral_deg;
  d["slivers"] = s.slivers;
  d["histogram"] = to_numpy(s.histogram);
  return d;
}

void bind_mesh(nb::module_& m) {
  m.def("missing_faces", [](const TetsArray& tets, const TrisArray& surface) {
    return to_numpy(missing_faces(tets_view(tets), rows<3>(surface)));
  });
  m.def("missing_edges", [](const TetsArray& tets, const TrisArray& surface) {
    return to_numpy(missing_edges(tets_view(tets), rows<3>(surface)));
  });
  m.def("tet_qualities", [](const PointsArray& points, const TetsArray& tets, const std::string& measure) {
    return to_numpy(tet_qualities(points_view(points), tets_view(tets), parse_quality_measure(measure)));
  });
  m.def("quality_stats", [](const PointsArray& points, const TetsArray& tets, const std::string& measure,
                            double threshold, int bins) {
    const QualityMeasure m = parse_quality_measure(measure);
    QualityStats stats;
    {
      // Without the GIL: recover_boundary computes the input's statistics on
      // another Python thread while the recovery runs.
      nb::gil_scoped_release release;
      stats = quality_stats(points_view(points), tets_view(tets), m, threshold, bins);
    }
    return stats_dict(stats);
  });
  m.def("face_adjacency", [](const TetsArray& tets) { return to_numpy(face_adjacency(tets_view(tets))); });
  m.def("boundary_faces", [](const TetsArray& tets) {
    std::vector<Tri> faces;
    std::vector<Index> owners;
    for (const BoundaryFace& f : boundary_faces(tets_view(tets))) {
      faces.push_back(f.vertices);
      owners.push_back(f.tet);
    }
    return std::make_pair(to_numpy(std::move(faces)), to_numpy(std::move(owners)));
  });
  m.def("validate", [](const PointsArray& points, const TetsArray& tets, const TrisArray& surface,
                       const IndexArray& materials) {
    const ValidationReport r =
        validate(points_view(points), tets_view(tets), rows<3>(surface), indices(materials));
    nb::dict d;
    d["valid"] = r.valid();
    d["summary"] = r.summary();
    d["out_of_range_tets"] = to_numpy(r.out_of_range_tets);
    d["non_positive_tets"] = to_numpy(r.non_positive_tets);
    d["overshared_faces"] = to_numpy(r.overshared_faces);
    d["misoriented_faces"] = to_numpy(r.misoriented_faces);
    d["overlapping_tets"] = to_numpy(r.overlapping_tets);
    d["extra_boundary_faces"] = to_numpy(r.extra_boundary_faces);
    d["flipped_boundary_faces"] = to_numpy(r.flipped_boundary_faces);
    d["missing_surface_faces"] = to_numpy(r.missing_surface_faces);
    d["missing_vertices"] = to_numpy(r.missing_vertices);
    d["material_mismatch_faces"] = to_numpy(r.material_mismatch_faces);
    return d;
  });
  m.def("check_surface", [](const PointsArray& points, const TrisArray& surface, bool self_intersections,
                            bool allow_interfaces) {
    SurfaceCheckOptions options;
    options.self_intersections = self_intersections;
    options.allow_interfaces = allow_interfaces;
    const SurfaceReport r = check_surface(points_view(points), rows<3>(surface), options);
    nb::dict d;
    d["degenerate_triangles"] = to_numpy(r.degenerate_triangles);
    d["duplicate_triangles"] = to_numpy(r.duplicate_triangles);
    d["out_of_range_triangles"] = to_numpy(r.out_of_range_triangles);
    d["border_edges"] = to_numpy(r.border_edges);
    d["non_manifold_edges"] = to_numpy(r.non_manifold_edges);
    d["misoriented_edges"] = to_numpy(r.misoriented_edges);
    d["intersecting_pairs"] = to_numpy(r.intersecting_pairs);
    d["interface_twins"] = to_numpy(r.interface_twins);
    return d;
  });
}

}  // namespace lastresort::python
