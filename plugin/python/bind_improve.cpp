#include <nanobind/stl/string.h>

#include "arrays.h"
#include "reports.h"
#include "lastresort/improve.h"

namespace lastresort::python {

ImproveOptions improve_options(const nb::dict& o) {
  ImproveOptions options;
  options.threshold = nb::cast<double>(o["threshold"]);
  options.measure = parse_quality_measure(nb::cast<std::string>(o["measure"]));
  options.cavity_node_budget = nb::cast<std::int64_t>(o["cavity_budget"]);
  options.max_passes = nb::cast<int>(o["max_passes"]);
  options.total_node_budget = nb::cast<std::int64_t>(o["total_budget"]);
  options.time_budget_seconds = nb::cast<double>(o["time_budget"]);
  options.grow = nb::cast<int>(o["grow"]);
  options.star_cavity_threshold = nb::cast<double>(o["star_threshold"]);
  options.star_cavity_floor = nb::cast<double>(o["star_floor"]);
  options.threads = nb::cast<int>(o["threads"]);
  return options;
}

nb::dict improve_dict(ImproveResult r) {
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
  d["seconds"] = r.seconds;
  d["quality_before"] = stats_dict(r.quality_before);
  d["quality_after"] = stats_dict(r.quality_after);
  return d;
}

void bind_improve(nb::module_& m) {
  m.def("improve_quality", [](const PointsArray& points, const TetsArray& tets, const TrisArray& surface,
                              const IndexArray& materials, const nb::dict& options) {
    const ImproveOptions o = improve_options(options);
    const auto surface_rows = rows<3>(surface);
    const auto material_ids = indices(materials);
    ImproveResult r;
    {
      nb::gil_scoped_release release;
      r = improve_quality(points_view(points), tets_view(tets), surface_rows, material_ids, o);
    }
    return improve_dict(std::move(r));
  });
}

}  // namespace lastresort::python
