#include <nanobind/stl/string.h>

#include "arrays.h"
#include "lastresort/cavity_search.h"

namespace lastresort::python {

void bind_cavity(nb::module_& m) {
  m.def("fill_cavity", [](const PointsArray& points, const TrisArray& shell, const TrisArray& constraints,
                          const IndexArray& free_points, double threshold, const std::string& measure,
                          std::int64_t node_budget, double time_budget_seconds, bool optimize,
                          bool fail_first, bool transposition_table, bool probes,
                          bool top_probes, std::uint64_t order_seed) {
    CavityOptions options;
    options.threshold = threshold;
    options.measure = parse_quality_measure(measure);
    options.node_budget = node_budget;
    options.time_budget_seconds = time_budget_seconds;
    options.optimize = optimize;
    options.fail_first = fail_first;
    options.transposition_table = transposition_table;
    options.probes = probes;
    options.top_probes = top_probes;
    options.order_seed = order_seed;
    const auto shell_rows = rows<3>(shell);
    const auto constraint_rows = rows<3>(constraints);
    const auto free = indices(free_points);
    CavityResult result;
    {
      nb::gil_scoped_release release;
      result = fill_cavity(points_view(points), shell_rows, constraint_rows, free, options);
    }
    nb::dict d;
    d["status"] = to_string(result.status);
    d["tets"] = to_numpy(std::move(result.tets));
    d["min_quality"] = result.min_quality;
    d["mean_quality"] = result.mean_quality;
    d["nodes"] = result.nodes;
    d["dead_faces"] = to_numpy(std::move(result.dead_faces));
    return d;
  });
}

}  // namespace lastresort::python
