#include <map>
#include <memory>
#include <string>

#include <pybind11/stl.h>

#include "bindings.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/mesh/grabcut3d_mesh.h"

namespace grabcut3d::python {

namespace {

py::array_t<std::uint8_t> labelsOf(const SegmentationResult& result) {
  return toNumpy(std::vector<std::uint8_t>(result.labels),
                 {static_cast<py::ssize_t>(result.labels.size())});
}

// The Python class: the C++ one with the arrays it reads in place, refusing a second use from
// another thread while a segmentation runs without the GIL.
class PyGrabCut3DMesh {
 public:
  void setInputMesh(py::handle vertices, py::handle faces) {
    requireIdle();
    viewMesh(vertices, faces, input_);
    grabcut_.setInputView(input_.view);
  }
  void setBoxes(const std::vector<BoxPrompt>& boxes) {
    requireIdle();
    grabcut_.setBoxes(boxes);
  }
  void setClicks(const std::vector<Click>& clicks) {
    requireIdle();
    grabcut_.setClicks(clicks);
  }
  void setParameters(const py::kwargs& kwargs) {
    requireIdle();
    grabcut_.setParameters(parametersFromKwargs(kwargs));
  }
  py::array_t<std::uint8_t> segment() {
    requireIdle();
    busy_ = true;
    try {
      py::gil_scoped_release release;
      pcl::PointIndices faces;
      grabcut_.segment(faces);
    } catch (...) {
      busy_ = false;
      throw;
    }
    busy_ = false;
    return labelsOf(grabcut_.getResult());
  }
  const GrabCut3DMesh& grabcut() const { return grabcut_; }

 private:
  void requireIdle() const {
    if (busy_)
      throw std::runtime_error(
          "GrabCut3DMesh: segment() is running on another thread; use one object per thread");
  }

  MeshInput input_;
  GrabCut3DMesh grabcut_;
  bool busy_ = false;  // read and written with the GIL held
};

py::array_t<std::uint8_t> segmentMesh(py::handle vertices, py::handle faces,
                                      const std::vector<BoxPrompt>& boxes,
                                      const std::vector<Click>& clicks, const py::dict& kwargs) {
  const Parameters parameters = parametersFromKwargs(kwargs);
  MeshInput input;
  viewMesh(vertices, faces, input);
  GrabCut3DMesh grabcut;
  grabcut.setInputView(input.view);
  grabcut.setBoxes(boxes);
  grabcut.setClicks(clicks);
  grabcut.setParameters(parameters);
  {
    py::gil_scoped_release release;
    pcl::PointIndices object_faces;
    grabcut.segment(object_faces);
  }
  if (grabcut.getResult().initial_foreground == 0)
    throw Error("no face of the mesh lies inside the box(es): nothing to segment");
  return labelsOf(grabcut.getResult());
}

py::tuple loadMeshArrays(const std::string& path) {
  MeshArrays arrays;
  {
    py::gil_scoped_release release;
    arrays = toMeshArrays(viewOfPolygonMesh(loadMesh(path)));
  }
  const auto num_points = static_cast<py::ssize_t>(arrays.points.size());
  std::vector<float> coordinates(
      reinterpret_cast<const float*>(arrays.points.data()),
      reinterpret_cast<const float*>(arrays.points.data()) + 3 * arrays.points.size());
  py::array vertices = toNumpy(std::move(coordinates), {num_points, 3});
  // Faces of one size as an (M, k) array, else a list of polygons.
  const std::int32_t num_faces = arrays.numFaces();
  const std::int64_t size = num_faces > 0 ? arrays.face_offsets[1] : 3;
  bool uniform = true;
  for (std::int32_t f = 0; f < num_faces && uniform; ++f)
    uniform = arrays.face_offsets[f + 1] - arrays.face_offsets[f] == size;
  if (uniform)
    return py::make_tuple(vertices, toNumpy(std::move(arrays.face_vertices),
                                            {py::ssize_t(num_faces), py::ssize_t(size)}));
  py::list polygons;
  for (std::int32_t f = 0; f < num_faces; ++f) {
    const std::int32_t* begin = arrays.face_vertices.data() + arrays.face_offsets[f];
    polygons.append(py::array_t<std::int32_t>(
        py::ssize_t(arrays.face_offsets[f + 1] - arrays.face_offsets[f]), begin));
  }
  return py::make_tuple(vertices, polygons);
}

}  // namespace

void bindMesh(py::module_& m) {
  py::class_<SegmentationResult>(m, "Result", "The record of a segmentation.")
      .def_property_readonly("labels", &labelsOf, "Per face: 1 object, 0 the rest (uint8).")
      .def_readonly("iterations", &SegmentationResult::iterations, "Graph-cut solves run.")
      .def_readonly("converged", &SegmentationResult::converged,
                    "The last solve left the labels unchanged (else max_iterations stopped it).")
      .def_readonly("fallback", &SegmentationResult::fallback,
                    "Why the labels are not the last cut's, '' when they are: 'collapse: ...' "
                    "(an iteration was refused) or 'empty: ...' (the box was left nearly "
                    "uncovered and a candidate taken instead).")
      .def_readonly("refused_iteration", &SegmentationResult::refused_iteration,
                    "The iteration the collapse guard refused (0: none).")
      .def_readonly("gamma", &SegmentationResult::gamma,
                    "The smoothness weight the cuts used (energy.gamma, scaled by the box's "
                    "faces when energy.gamma_reference_faces > 0).")
      .def_readonly("energy", &SegmentationResult::energy, "E(L) of the final labels.")
      .def_readonly("energy_per_iteration", &SegmentationResult::energy_per_iteration)
      .def_readonly("initial_foreground", &SegmentationResult::initial_foreground,
                    "Faces inside the box(es).")
      .def_readonly("object_faces", &SegmentationResult::object_nodes, "Faces labelled 1.")
      .def_readonly("colour_active", &SegmentationResult::colour_active)
      .def_property_readonly(
          "timings",
          [](const SegmentationResult& r) {
            std::map<std::string, double> timings;
            for (const auto& [stage, seconds] : r.timings) timings[stage] += seconds;
            return timings;
          },
          "Seconds per stage.");

  py::class_<PyGrabCut3DMesh>(
      m, "GrabCut3DMesh",
      "3D GrabCut of a mesh, as the C++ class: set the mesh, the boxes (and clicks), segment.\n"
      "The mesh's arrays are read in place: keep them unchanged while they are set. With the\n"
      "boxes unchanged, the graph is kept, and a click only runs the cut again (graph_reused).\n"
      "One object is used by one thread at a time; several objects may segment at once.")
      .def(py::init([](const py::kwargs& kwargs) {
             auto grabcut = std::make_unique<PyGrabCut3DMesh>();
             grabcut->setParameters(kwargs);
             return grabcut;
           }),
           "Keyword arguments: the parameters (parameter_defaults()).")
      .def("set_input_mesh", &PyGrabCut3DMesh::setInputMesh, py::arg("vertices"), py::arg("faces"),
           "vertices: (N, 3) float32 or float64; faces: (M, 3) int32 or int64, or a list of "
           "polygons.")
      .def("set_boxes", &PyGrabCut3DMesh::setBoxes, py::arg("boxes"),
           "The Boxes (one or more views); other boxes than the last segment()'s rebuild the "
           "graph.")
      .def("set_clicks", &PyGrabCut3DMesh::setClicks, py::arg("clicks"),
           "Corrective Clicks, in order (a later one overrides an earlier); [] for none.")
      .def("set_parameters", &PyGrabCut3DMesh::setParameters,
           "Replaces every parameter: the ones given, the rest at their defaults.")
      .def("segment", &PyGrabCut3DMesh::segment,
           "Runs the segmentation (without the GIL); returns the labels per face (uint8).")
      .def_property_readonly(
          "result", [](const PyGrabCut3DMesh& g) { return g.grabcut().getResult(); },
          "The last segment()'s Result.")
      .def_property_readonly(
          "graph_reused", [](const PyGrabCut3DMesh& g) { return g.grabcut().getGraphReused(); },
          "Whether the last segment() reused the graph of the one before.")
      .def_property_readonly(
          "clicked_faces", [](const PyGrabCut3DMesh& g) { return g.grabcut().getClickedFaces(); },
          "The face each click hit in the last segment().");

  m.def("_segment", &segmentMesh, py::arg("vertices"), py::arg("faces"), py::arg("boxes"),
        py::arg("clicks"), py::arg("parameters"));
  m.def("_load_mesh", &loadMeshArrays, py::arg("path"));  // grabcut3d.load_mesh
}

}  // namespace grabcut3d::python
