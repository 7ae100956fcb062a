#include <nanobind/stl/string.h>

#include "arrays.h"
#include "lastresort/improve.h"

namespace lastresort::python {

void bind_improve(nb::module_& m) {
  m.def("improve_quality", [](const PointsArray& points, const TetsArray& tets, const TrisArray& surface,
                              const IndexArray& materials, double threshold, const std::string& measure,
                              std::int64_t cavity_node_budget, int max_passes, std::int64_t total_node_budget,
                              double time_budget_seconds, int grow, double star_cavity_threshold, int threads) {
    ImproveOptions options;
    options.threshold = threshold;
    options.measure = parse_quality_measure(measure);
    options.cavity_node_budget = cavity_node_budget;
    options.max_passes = max_passes;
    options.total_node_budget = total_node_budget;
    options.time_budget_seconds = time_budget_seconds;
    options.grow = grow;
    options.star_cavity_threshold = star_cavity_threshold;
    options.threads = threads;
    const auto tet_rows = rows<4>(tets);
    const auto surface_rows = rows<3>(surface);
    const auto material_ids = indices(materials);
    ImproveResult r;
    {
      nb::gil_scoped_release release;
      r = improve_quality(points_view(points), tet_rows, surface_rows, material_ids, options);
    }
    nb::list unimproved;
    for (const UnimprovedElement& u : r.unimproved) {
      nb::dict entry;
      entry["tet"] = nb::make_tuple(u.vertices[0], u.vertices[1], u.vertices[2], u.vertices[3]);
      entry["quality"] = u.quality;
      entry["reason"] = to_string(u.reason);
      unimproved.append(entry);
    }
    nb::dict d;
    d["tets"] = to_numpy(std::move(r.tets));
    d["materials"] = to_numpy(std::move(r.materials));
    d["improved_elements"] = r.improved_elements;
    d["unimproved"] = unimproved;
    d["nodes"] = r.nodes;
    d["cavities"] = r.cavities;
    d["valid"] = r.valid;
    return d;
  });
}

}  // namespace lastresort::python
