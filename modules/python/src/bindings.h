#pragma once

// What the binding's units share: numpy conversions, parameters from keyword arguments, the
// prompt types, and one bind function per unit (module.cpp calls them).

#include <cstdint>
#include <optional>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/io/prompt_io.h"
#include "grabcut3d/mesh/mesh_view.h"

namespace grabcut3d::python {

namespace py = pybind11;

/// A mesh given as numpy arrays, viewed in place where the layout allows (mesh_view.h). It keeps
/// the arrays alive (references, or the contiguous copies made of arrays that could not be
/// read in place) and the face offsets of fixed-size faces; `view` points into them.
struct MeshInput {
  py::object vertices;  // an (N, 3) float32 or float64 array
  py::object faces;     // an (M, k) int32 or int64 array, or none for a list of polygons
  std::vector<std::int64_t> offsets;
  std::vector<std::int64_t> polygon_corners;  // a list of polygons, flattened
  MeshView view;
};

/// Checks and views the arrays; throws Error (ValueError) naming the argument and what was
/// expected: `vertices` (N, 3) float32/float64, `faces` (M, k >= 3) int32/int64 or a sequence of
/// polygons (sequences of at least 3 vertex indices). Indices are checked by the library.
void viewMesh(py::handle vertices, py::handle faces, MeshInput& input);

/// An (N, 3) float array of `name` as float64 values (a copy: point clouds are copied into PCL's
/// point layout anyway). Throws Error naming it for another shape or dtype.
py::array_t<double> points3(py::handle array, const char* name);

/// A vector moved into a numpy array of the given shape, without a copy.
template <typename T>
py::array_t<T> toNumpy(std::vector<T>&& values, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule free(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owned->data(), free);
}

/// Parameters from a dict of keyword arguments named as the README's Python section says
/// (energy.gamma is `gamma`, normal_filter.iterations is `normal_filter_iterations`, ...);
/// TypeError naming an unknown name or a value of the wrong type, then Error (ValueError) for a
/// value out of range.
Parameters parametersFromKwargs(const py::dict& kwargs, Parameters parameters = {});
/// The keyword names with their default values, in the order of parameters.h.
py::dict parameterDefaults();

void bindPrompts(py::module_& m);
void bindParameters(py::module_& m);
void bindMesh(py::module_& m);
void bindCloud(py::module_& m);

}  // namespace grabcut3d::python
