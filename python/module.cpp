// `import valgus`: the C++ core of the Python package (python/valgus/ holds
// its Python side). valgus::Error becomes valgus.Error carrying the same one
// line the command prints.
#include "bindings.h"

#include <valgus/error.h>

PYBIND11_MODULE(_valgus, m) {
  m.doc() = "valgus: CPU renderer and colour-science toolkit (docs/python.md)";
  pybind11::register_exception<valgus::Error>(m, "Error", PyExc_Exception);
  valgus::python::bind_scene(m);
  valgus::python::bind_render(m);
  valgus::python::bind_color(m);
}
