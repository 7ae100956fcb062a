#include <nanobind/stl/pair.h>

#include "arrays.h"
#include "lastresort/delaunay.h"

namespace lastresort::python {

void bind_delaunay(nb::module_& m) {
  m.def(
      "delaunay",
      [](const PointsArray& points, unsigned seed) {
        DelaunayOptions options;
        options.seed = seed;
        DelaunayResult result;
        {
          nb::gil_scoped_release release;
          result = delaunay(points_view(points), options);
        }
        return std::make_pair(to_numpy(std::move(result.tets)), to_numpy(std::move(result.duplicates)));
      },
      nb::arg("points"), nb::arg("seed") = 0);
}

}  // namespace lastresort::python
