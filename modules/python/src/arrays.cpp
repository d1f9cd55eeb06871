#include <limits>
#include <string>

#include "bindings.h"
#include "grabcut3d/algorithm/error.h"

namespace grabcut3d::python {

namespace {

std::string describe(py::handle object) {
  if (py::isinstance<py::array>(object)) {
    const auto array = py::reinterpret_borrow<py::array>(object);
    std::string shape = "(";
    for (py::ssize_t d = 0; d < array.ndim(); ++d)
      shape += (d ? ", " : "") + std::to_string(array.shape(d));
    if (array.ndim() == 1) shape += ",";
    return "an array of shape " + shape + ") and dtype " +
           py::str(array.dtype()).cast<std::string>();
  }
  return "a " + py::str(py::type::of(object).attr("__name__")).cast<std::string>();
}

py::array asArray(py::handle object) {
  return py::module_::import("numpy").attr("asarray")(object);
}

bool hasNegativeStride(const py::array& array) {
  for (py::ssize_t d = 0; d < array.ndim(); ++d)
    if (array.strides(d) < 0) return true;
  return false;
}

void viewVertices(py::handle object, MeshInput& input) {
  // Lists and other sequences become float64 arrays; arrays must already hold floats.
  py::array array = py::isinstance<py::array>(object)
                        ? py::reinterpret_borrow<py::array>(object)
                        : py::array(py::module_::import("numpy").attr("asarray")(
                              object, py::arg("dtype") = "float64"));
  const bool is_float = py::isinstance<py::array_t<float>>(array);
  const bool is_double = py::isinstance<py::array_t<double>>(array);
  if (array.ndim() != 2 || array.shape(1) != 3 || !(is_float || is_double))
    throw Error("vertices: expected an (N, 3) array of float32 or float64, got " + describe(array));
  if (hasNegativeStride(array))  // the view reads forward from the first vertex
    array = py::module_::import("numpy").attr("ascontiguousarray")(array);
  MeshView& view = input.view;
  if (array.shape(0) > std::numeric_limits<std::int32_t>::max())
    throw Error("vertices: at most 2^31 - 1 are supported");
  view.num_points = static_cast<std::int32_t>(array.shape(0));
  view.point_data = static_cast<const std::uint8_t*>(array.data());
  view.point_stride = static_cast<std::size_t>(array.strides(0));
  const auto axis = static_cast<std::size_t>(array.strides(1));
  view.axis_offsets = {0, axis, 2 * axis};
  view.point_type = is_float ? MeshView::Scalar::Float32 : MeshView::Scalar::Float64;
  input.vertices = array;
}

void viewFaceArray(py::array array, MeshInput& input) {
  const bool is_int32 = py::isinstance<py::array_t<std::int32_t>>(array);
  const bool is_int64 = py::isinstance<py::array_t<std::int64_t>>(array);
  if (array.ndim() != 2 || array.shape(1) < 3 || !(is_int32 || is_int64))
    throw Error("faces: expected an (M, 3) array of int32 or int64 (or (M, k), k >= 3), got " +
                describe(array));
  // The corners are read as one run: rows must follow one another.
  array = py::module_::import("numpy").attr("ascontiguousarray")(array);
  const py::ssize_t corners = array.shape(1);
  input.offsets.resize(static_cast<std::size_t>(array.shape(0)) + 1);
  for (std::size_t f = 0; f < input.offsets.size(); ++f)
    input.offsets[f] = static_cast<std::int64_t>(f) * corners;
  MeshView& view = input.view;
  view.face_layout = MeshView::FaceLayout::Csr;
  view.num_faces = array.shape(0);
  view.offsets = input.offsets.data();
  view.offset_type = MeshView::Integer::Int64;
  view.indices = array.data();
  view.index_type = is_int32 ? MeshView::Integer::Int32 : MeshView::Integer::Int64;
  input.faces = array;
}

void viewPolygonList(py::handle object, MeshInput& input) {
  if (!py::isinstance<py::sequence>(object) || py::isinstance<py::str>(object))
    throw Error("faces: expected an (M, 3) int array or a list of polygons, got " +
                describe(object));
  input.offsets.assign(1, 0);
  input.polygon_corners.clear();
  std::size_t f = 0;
  for (py::handle polygon : py::reinterpret_borrow<py::sequence>(object)) {
    const py::array corners = asArray(polygon);
    if (corners.ndim() != 1 || corners.shape(0) < 3 ||
        !(py::isinstance<py::array_t<std::int64_t>>(corners) ||
          py::isinstance<py::array_t<std::int32_t>>(corners)))
      throw Error("faces: polygon " + std::to_string(f) +
                  ": expected a sequence of at least 3 integer vertex indices, got " +
                  describe(corners));
    const auto values =
        py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(corners);
    input.polygon_corners.insert(input.polygon_corners.end(), values.data(),
                                 values.data() + values.size());
    input.offsets.push_back(static_cast<std::int64_t>(input.polygon_corners.size()));
    ++f;
  }
  MeshView& view = input.view;
  view.face_layout = MeshView::FaceLayout::Csr;
  view.num_faces = static_cast<std::int64_t>(f);
  view.offsets = input.offsets.data();
  view.offset_type = MeshView::Integer::Int64;
  view.indices = input.polygon_corners.data();
  view.index_type = MeshView::Integer::Int64;
  input.faces = py::none();
}

}  // namespace

void viewMesh(py::handle vertices, py::handle faces, MeshInput& input) {
  input = MeshInput{};
  viewVertices(vertices, input);
  if (py::isinstance<py::array>(faces))
    viewFaceArray(py::reinterpret_borrow<py::array>(faces), input);
  else
    viewPolygonList(faces, input);
}

py::array_t<double> points3(py::handle object, const char* name) {
  const py::array array = asArray(object);
  const char kind = array.dtype().kind();
  if (array.ndim() != 2 || array.shape(1) != 3 || !(kind == 'f' || kind == 'i' || kind == 'u'))
    throw Error(std::string(name) + ": expected an (N, 3) array of numbers, got " +
                describe(array));
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
}

}  // namespace grabcut3d::python
