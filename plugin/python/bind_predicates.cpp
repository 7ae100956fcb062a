#include <nanobind/stl/array.h>

#include "arrays.h"
#include "lastresort/intersections.h"
#include "lastresort/predicates.h"

namespace lastresort::python {

namespace {
using P = std::array<double, 3>;
const char* name(Contact c) {
  switch (c) {
    case Contact::disjoint: return "disjoint";
    case Contact::touching: return "touching";
    case Contact::crossing: return "crossing";
  }
  return "?";
}
const char* name(Containment c) {
  switch (c) {
    case Containment::outside: return "outside";
    case Containment::boundary: return "boundary";
    case Containment::interior: return "interior";
  }
  return "?";
}
}  // namespace

void bind_predicates(nb::module_& m) {
  m.def("orient3d", [](const P& a, const P& b, const P& c, const P& d) {
    return orient3d(a.data(), b.data(), c.data(), d.data());
  });
  m.def("insphere", [](const P& a, const P& b, const P& c, const P& d, const P& e) {
    return insphere(a.data(), b.data(), c.data(), d.data(), e.data());
  });
  m.def("orient2d", [](const std::array<double, 2>& a, const std::array<double, 2>& b,
                       const std::array<double, 2>& c) {
    return orient2d(a.data(), b.data(), c.data());
  });
  m.def("point_in_tet", [](const P& p, const P& a, const P& b, const P& c, const P& d) {
    return name(point_in_tet(p.data(), a.data(), b.data(), c.data(), d.data()));
  });
  m.def("segment_triangle", [](const P& p, const P& q, const P& a, const P& b, const P& c) {
    return name(segment_triangle(p.data(), q.data(), a.data(), b.data(), c.data()));
  });
  m.def("triangle_triangle",
        [](const P& a, const P& b, const P& c, const P& d, const P& e, const P& f) {
          return name(triangle_triangle(a.data(), b.data(), c.data(), d.data(), e.data(), f.data()));
        });
}

}  // namespace lastresort::python
