// The compiled part of the Python package grabcut3d (grabcut3d/__init__.py wraps it).

#include "bindings.h"
#include "grabcut3d/algorithm/error.h"

PYBIND11_MODULE(_grabcut3d, m) {
  namespace py = pybind11;
  m.doc() = "3D GrabCut: one object out of a 3D scene from a 2D box (compiled part).";
  // The library's one exception, for bad input: a ValueError carrying the library's message.
  py::register_exception<grabcut3d::Error>(m, "Error", PyExc_ValueError);
  grabcut3d::python::bindParameters(m);
  grabcut3d::python::bindPrompts(m);
  grabcut3d::python::bindMesh(m);
  grabcut3d::python::bindCloud(m);
}
