#pragma once
// The pieces of the `valgus` Python module (docs/python.md), one file each,
// and the array checks they share.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

namespace valgus::python {

namespace py = pybind11;

void bind_scene(py::module_& m);   // Scene, load_scene
void bind_render(py::module_& m);  // render, write_png, read_png
void bind_color(py::module_& m);   // the valgus.color submodule

// `value` as a C-contiguous array of exactly dtype T with shape (any, columns):
// TypeError naming `what` if it is not a NumPy array of that dtype,
// ValueError if the shape is wrong.
template <typename T>
py::array_t<T, py::array::c_style> table(const py::handle& value, const char* what, py::ssize_t columns,
                                         const char* dtype_name) {
  if (!py::isinstance<py::array>(value)) {
    throw py::type_error(std::string(what) + " must be a NumPy array of " + dtype_name + ", got " +
                         std::string(py::str(py::type::of(value).attr("__name__"))));
  }
  const py::array array = py::reinterpret_borrow<py::array>(value);
  if (!array.dtype().is(py::dtype::of<T>())) {
    throw py::type_error(std::string(what) + " must have dtype " + dtype_name + ", got " +
                         std::string(py::str(static_cast<const py::handle&>(array.dtype()))));
  }
  if (array.ndim() != 2 || array.shape(1) != columns) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < array.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(array.shape(i));
    throw py::value_error(std::string(what) + " must have shape (N, " + std::to_string(columns) + "), got " +
                          shape + (array.ndim() == 1 ? ",)" : ")"));
  }
  return py::array_t<T, py::array::c_style>::ensure(array);
}

}  // namespace valgus::python
