#include <nanobind/stl/string.h>

#include "arrays.h"
#include "reports.h"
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
    // The unimproved elements as arrays: there can be tens of thousands of them.
    std::vector<Tet> unimproved_tets;
    std::vector<double> unimproved_quality;
    std::vector<std::int32_t> unimproved_reason;  // UnimprovedReason, named by "reasons"
    std::vector<std::uint8_t> unimproved_on_surface;
    for (const UnimprovedElement& u : r.unimproved) {
      unimproved_tets.push_back(u.vertices);
      unimproved_quality.push_back(u.quality);
      unimproved_reason.push_back(static_cast<std::int32_t>(u.reason));
      unimproved_on_surface.push_back(u.on_surface);
    }
    nb::list reasons;
    for (int why = 0; why <= static_cast<int>(UnimprovedReason::budget); ++why)
      reasons.append(to_string(static_cast<UnimprovedReason>(why)));  // index: the enum's value
    nb::dict d;
    d["tets"] = to_numpy(std::move(r.tets));
    d["materials"] = to_numpy(std::move(r.materials));
    d["improved_elements"] = r.improved_elements;
    d["unimproved_tets"] = to_numpy(std::move(unimproved_tets));
    d["unimproved_quality"] = to_numpy(std::move(unimproved_quality));
    d["unimproved_reason"] = to_numpy(std::move(unimproved_reason));
    d["unimproved_on_surface"] = to_numpy(std::move(unimproved_on_surface));
    d["reasons"] = reasons;
    d["nodes"] = r.nodes;
    d["cavities"] = r.cavities;
    d["valid"] = r.valid;
    d["quality_before"] = stats_dict(r.quality_before);
    d["quality_after"] = stats_dict(r.quality_after);
    return d;
  });
}

}  // namespace lastresort::python
