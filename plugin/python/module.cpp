// lastresort._core: the nanobind module over the C++ core.
#include <nanobind/nanobind.h>

#include "arrays.h"
#include "lastresort/errors.h"

namespace nb = nanobind;

namespace {

// Turns a core Error into the matching exception class of lastresort.errors,
// carrying the code, the kind of elements and the offending elements.
void translate_core_error(const std::exception_ptr& error, void*) {
  try {
    std::rethrow_exception(error);
  } catch (const lastresort::Error& e) {
    nb::list elements;
    for (const auto& element : e.elements()) {
      nb::list item;
      for (lastresort::Index i : element) item.append(i);
      elements.append(nb::tuple(item));
    }
    nb::object exception = nb::module_::import_("lastresort.errors")
                               .attr("from_core")(lastresort::to_string(e.code()),
                                                  lastresort::to_string(e.element_kind()),
                                                  elements, e.what());
    PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(exception.ptr())), exception.ptr());
  }
}

}  // namespace

NB_MODULE(_core, m) {
  m.doc() = "lastresort C++ core (use the lastresort package, not this module)";
  nb::register_exception_translator(translate_core_error);
  lastresort::python::bind_predicates(m);
  lastresort::python::bind_mesh(m);
  lastresort::python::bind_delaunay(m);
  lastresort::python::bind_cavity(m);
  lastresort::python::bind_recovery(m);
  lastresort::python::bind_improve(m);
}
