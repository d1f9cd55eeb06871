#include <string>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/click_prompt.h"
#include "grabcut3d/cloud/frame_camera.h"
#include "grabcut3d/io/prompt_io.h"

namespace grabcut3d::python {

namespace {

PixelRect rectOf(const std::array<double, 4>& rect) {
  return {rect[0], rect[1], rect[2], rect[3]};
}

std::string cameraRepr(const PinholeCamera& c) {
  return "Camera(width=" + std::to_string(c.width) + ", height=" + std::to_string(c.height) +
         ", fx=" + std::to_string(c.fx) + ", fy=" + std::to_string(c.fy) +
         ", cx=" + std::to_string(c.cx) + ", cy=" + std::to_string(c.cy) + ")";
}

// Each row of an (N, 3) array through f, into an (N, D) array of doubles.
template <int D, typename F>
py::array_t<double> mapRows(py::handle points, const char* name, F f) {
  const py::array_t<double> in = points3(points, name);
  const py::ssize_t n = in.shape(0);
  py::array_t<double> out({n, py::ssize_t(D)});
  const double* p = in.data();
  double* q = out.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) {
    const Eigen::Matrix<double, D, 1> row =
        f(Eigen::Vector3d(p[3 * i], p[3 * i + 1], p[3 * i + 2]));
    for (int d = 0; d < D; ++d) q[D * i + d] = row[d];
  }
  return out;
}

}  // namespace

void bindPrompts(py::module_& m) {
  py::class_<PinholeCamera>(m, "Camera",
                            "A pinhole camera in the OpenCV convention (x right, y down, z "
                            "forward): a world point p\n"
                            "maps to c = world_to_camera @ p and to the pixel u = fx c.x / c.z + "
                            "cx, v = fy c.y / c.z + cy.")
      .def(py::init([](int width, int height, double fx, double fy, double cx, double cy,
                       const Eigen::Matrix4d& world_to_camera) {
             PinholeCamera camera{width, height, fx, fy, cx, cy, world_to_camera};
             validateCamera(camera, "camera: ");
             return camera;
           }),
           py::arg("width") = 640, py::arg("height") = 480, py::arg("fx") = 525.0,
           py::arg("fy") = 525.0, py::arg("cx") = 319.5, py::arg("cy") = 239.5,
           py::arg("world_to_camera") = Eigen::Matrix4d::Identity().eval(),
           "Intrinsics in pixels and the 4 x 4 world-to-camera transform (extrinsics); "
           "ValueError for an invalid one.")
      .def_static("kinect", &kinectCamera, py::arg("width") = 640, py::arg("height") = 480,
                  "The camera of a depth frame without calibration: fx = fy = 525 at 640 x 480, "
                  "scaled with the width, principal point at the centre, identity pose.")
      .def_readwrite("width", &PinholeCamera::width)
      .def_readwrite("height", &PinholeCamera::height)
      .def_readwrite("fx", &PinholeCamera::fx)
      .def_readwrite("fy", &PinholeCamera::fy)
      .def_readwrite("cx", &PinholeCamera::cx)
      .def_readwrite("cy", &PinholeCamera::cy)
      .def_readwrite("world_to_camera", &PinholeCamera::world_to_camera)
      .def_property_readonly(
          "intrinsic_matrix",
          [](const PinholeCamera& c) {
            Eigen::Matrix3d k;
            k << c.fx, 0.0, c.cx, 0.0, c.fy, c.cy, 0.0, 0.0, 1.0;
            return k;
          },
          "K = [[fx, 0, cx], [0, fy, cy], [0, 0, 1]].")
      .def(
          "to_camera",
          [](const PinholeCamera& c, py::handle points) {
            return mapRows<3>(points, "points",
                              [&](const Eigen::Vector3d& p) { return c.toCamera(p); });
          },
          py::arg("points"), "World points (N, 3) in camera coordinates (N, 3).")
      .def(
          "project",
          [](const PinholeCamera& c, py::handle points) {
            return mapRows<2>(points, "points",
                              [&](const Eigen::Vector3d& p) { return c.project(c.toCamera(p)); });
          },
          py::arg("points"),
          "The pixels (N, 2) of world points (N, 3); meaningless for points behind the camera.")
      .def("__repr__", &cameraRepr);

  py::class_<BoxPrompt>(
      m, "Box",
      "A box drawn by the user: the camera it was drawn in, the pixel "
      "rectangle (u_min, v_min,\n"
      "u_max, v_max; bounds included) and an optional camera-z range (near, far).")
      .def(py::init([](const PinholeCamera& camera, const std::array<double, 4>& rect,
                       std::optional<std::pair<double, double>> depth) {
             BoxPrompt box{camera, rectOf(rect), depth};
             validateBoxPrompt(box);
             return box;
           }),
           py::arg("camera"), py::arg("rect"), py::arg("depth") = py::none(),
           "ValueError for a rectangle that is inverted, empty or outside the image, or a depth "
           "range that is not 0 <= near < far.")
      .def_readonly("camera", &BoxPrompt::camera)
      .def_property_readonly("rect",
                             [](const BoxPrompt& b) {
                               return py::make_tuple(b.rect.u_min, b.rect.v_min, b.rect.u_max,
                                                     b.rect.v_max);
                             })
      .def_readonly("depth", &BoxPrompt::depth)
      .def(
          "contains",
          [](const BoxPrompt& box, py::handle points) {
            const py::array_t<double> in = points3(points, "points");
            py::array_t<bool> out(in.shape(0));
            for (py::ssize_t i = 0; i < in.shape(0); ++i)
              out.mutable_at(i) = box.contains(Eigen::Map<const Eigen::Vector3d>(in.data(i, 0)));
            return out;
          },
          py::arg("points"), "Whether each world point (N, 3) lies in the box's frustum.")
      .def("__repr__", [](const BoxPrompt& b) {
        return "Box(" + cameraRepr(b.camera) + ", rect=(" + std::to_string(b.rect.u_min) + ", " +
               std::to_string(b.rect.v_min) + ", " + std::to_string(b.rect.u_max) + ", " +
               std::to_string(b.rect.v_max) + "))";
      });

  py::class_<Click>(m, "Click",
                    "A corrective click: the pixel (u, v) of a camera, on the object (True) or the "
                    "background.")
      .def(py::init(
               [](const PinholeCamera& camera, const std::array<double, 2>& pixel, bool object) {
                 Click click{camera, Eigen::Vector2d(pixel[0], pixel[1]), object};
                 validateClick(click);
                 return click;
               }),
           py::arg("camera"), py::arg("pixel"), py::arg("object") = true)
      .def_readonly("camera", &Click::camera)
      .def_property_readonly(
          "pixel", [](const Click& c) { return py::make_tuple(c.pixel.x(), c.pixel.y()); })
      .def_readonly("object", &Click::object);

  py::class_<PromptFile>(m, "Prompt", "The boxes and clicks of a prompt file.")
      .def(py::init([](std::vector<BoxPrompt> boxes, std::vector<Click> clicks) {
             return PromptFile{std::move(boxes), std::move(clicks)};
           }),
           py::arg("boxes"), py::arg("clicks") = std::vector<Click>{})
      .def_readonly("boxes", &PromptFile::boxes)
      .def_readonly("clicks", &PromptFile::clicks)
      .def(
          "to_json", [](const PromptFile& p) { return promptToJson(p.boxes, p.clicks); },
          "The prompt file's JSON text.");

  m.def("_parse_prompt", &parsePromptWithClicks, py::arg("text"), py::arg("source"));
  m.def("_read_prompt_file", &readPromptWithClicks, py::arg("path"),
        py::call_guard<py::gil_scoped_release>());
}

}  // namespace grabcut3d::python
