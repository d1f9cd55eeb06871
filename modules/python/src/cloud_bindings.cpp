#include <cmath>
#include <limits>

#include <pybind11/stl.h>

#include "bindings.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/cloud/cloud_io.h"
#include "grabcut3d/cloud/frame_camera.h"
#include "grabcut3d/cloud/grabcut3d_cloud.h"
#include "grabcut3d/cloud/impl/grabcut3d_cloud.hpp"  // PointXYZRGBNormal: colours and normals
#include "grabcut3d/cloud/organized_mesh.h"
#include "grabcut3d/evaluation/label_transfer.h"
#include "grabcut3d/mesh/grabcut3d_mesh.h"

namespace grabcut3d::python {

namespace {

// Colours as 0..255 bytes: uint8 arrays as they are, float ones (Open3D's) in [0, 1] scaled.
py::array_t<std::uint8_t> colourBytes(py::handle colours, py::ssize_t n) {
  const py::array array = py::module_::import("numpy").attr("asarray")(colours);
  if (array.ndim() != 2 || array.shape(0) != n || array.shape(1) != 3)
    throw Error("colours: expected an (N, 3) array, one row per point");
  if (py::isinstance<py::array_t<std::uint8_t>>(array))
    return py::array_t<std::uint8_t, py::array::c_style>::ensure(array);
  if (array.dtype().kind() != 'f')
    throw Error("colours: expected uint8 (0 to 255) or floats (0 to 1)");
  const py::array_t<double> values = points3(array, "colours");
  py::array_t<std::uint8_t> bytes({n, py::ssize_t(3)});
  for (py::ssize_t i = 0; i < 3 * n; ++i) {
    const double value = values.data()[i];
    if (!(value >= 0.0 && value <= 1.0))
      throw Error("colours: float colours must lie in [0, 1]; point " + std::to_string(i / 3) +
                  " has " + std::to_string(value));
    bytes.mutable_data()[i] = static_cast<std::uint8_t>(std::lround(value * 255.0));
  }
  return bytes;
}

template <typename PointT>
py::array_t<std::int64_t> segmentCloudOf(const py::array_t<double>& points,
                                         const py::array_t<std::uint8_t>* colours,
                                         const py::array_t<double>* normals,
                                         const std::vector<BoxPrompt>& boxes,
                                         const Parameters& parameters) {
  auto cloud = std::make_shared<pcl::PointCloud<PointT>>();
  cloud->resize(static_cast<std::size_t>(points.shape(0)));
  cloud->is_dense = false;
  for (py::ssize_t i = 0; i < points.shape(0); ++i) {
    PointT& p = (*cloud)[i];
    p.x = float(points.at(i, 0)), p.y = float(points.at(i, 1)), p.z = float(points.at(i, 2));
    if constexpr (pcl::traits::has_color_v<PointT>) {
      p.r = colours->at(i, 0), p.g = colours->at(i, 1), p.b = colours->at(i, 2);
    }
    if constexpr (pcl::traits::has_normal_v<PointT>) {
      p.normal_x = float(normals->at(i, 0)), p.normal_y = float(normals->at(i, 1));
      p.normal_z = float(normals->at(i, 2));
    }
  }
  pcl::PointIndices object;
  {
    py::gil_scoped_release release;
    GrabCut3DCloud<PointT> grabcut;
    grabcut.setInputCloud(cloud);
    if constexpr (!pcl::traits::has_normal_v<PointT>) {
      if (!boxes.empty()) {  // none: segment() says so
        // Estimated normals turned towards the first box's camera: the side the user saw.
        CloudGraphOptions options;
        options.viewpoint = boxes.front().camera.centre();
        grabcut.setGraphOptions(options);
      }
    }
    grabcut.setBoxes(boxes);
    grabcut.setParameters(parameters);
    grabcut.segment(object);
  }
  std::vector<std::int64_t> indices(object.indices.begin(), object.indices.end());
  const auto size = static_cast<py::ssize_t>(indices.size());
  return toNumpy(std::move(indices), {size});
}

py::array_t<std::int64_t> segmentCloud(py::handle points, const std::vector<BoxPrompt>& boxes,
                                       py::handle colours, py::handle normals,
                                       const py::dict& kwargs) {
  const Parameters parameters = parametersFromKwargs(kwargs);
  const py::array_t<double> xyz = points3(points, "points");
  std::optional<py::array_t<std::uint8_t>> rgb;
  std::optional<py::array_t<double>> normal;
  if (!colours.is_none()) rgb = colourBytes(colours, xyz.shape(0));
  if (!normals.is_none()) {
    normal = points3(normals, "normals");
    if (normal->shape(0) != xyz.shape(0))
      throw Error("normals: expected one row per point (" + std::to_string(xyz.shape(0)) + ")");
  }
  const auto* c = rgb ? &*rgb : nullptr;
  const auto* n = normal ? &*normal : nullptr;
  if (rgb && normal) return segmentCloudOf<pcl::PointXYZRGBNormal>(xyz, c, n, boxes, parameters);
  if (rgb) return segmentCloudOf<pcl::PointXYZRGB>(xyz, c, n, boxes, parameters);
  if (normal) return segmentCloudOf<pcl::PointNormal>(xyz, c, n, boxes, parameters);
  return segmentCloudOf<pcl::PointXYZ>(xyz, c, n, boxes, parameters);
}

// An organized frame from (H, W, 3) points, or from (H, W) depths (metres, camera z; 0 or NaN:
// no return) seen through `camera`. Pixels without a point are NaN.
pcl::PointCloud<pcl::PointXYZ> frameCloud(py::handle frame, const PinholeCamera& camera) {
  const py::array array = py::module_::import("numpy").attr("asarray")(frame);
  const bool is_points = array.ndim() == 3 && array.shape(2) == 3;
  if (!(is_points || array.ndim() == 2) || array.dtype().kind() != 'f')
    throw Error("frame: expected (H, W, 3) float points or (H, W) float depths, got an array of " +
                std::to_string(array.ndim()) + " dimensions and dtype " +
                py::str(array.dtype()).cast<std::string>());
  const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  const auto height = static_cast<std::uint32_t>(array.shape(0));
  const auto width = static_cast<std::uint32_t>(array.shape(1));
  if (camera.width != int(width) || camera.height != int(height))
    throw Error("frame: " + std::to_string(width) + " x " + std::to_string(height) +
                " pixels, but the camera's image is " + std::to_string(camera.width) + " x " +
                std::to_string(camera.height));
  pcl::PointCloud<pcl::PointXYZ> cloud(width, height);
  cloud.is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double* v = values.data();
  for (std::uint32_t row = 0, i = 0; row < height; ++row) {
    for (std::uint32_t column = 0; column < width; ++column, ++i) {
      pcl::PointXYZ& p = cloud[i];
      if (is_points) {
        p.x = float(v[3 * i]), p.y = float(v[3 * i + 1]), p.z = float(v[3 * i + 2]);
        continue;
      }
      const double z = v[i];
      if (!(std::isfinite(z) && z > 0.0)) {
        p.x = p.y = p.z = nan;
        continue;
      }
      // Back-projected through the pinhole: the point that projects to the pixel's centre.
      p.x = float((column - camera.cx) * z / camera.fx);
      p.y = float((row - camera.cy) * z / camera.fy);
      p.z = float(z);
    }
  }
  return cloud;
}

// As `grabcut3d capture` segments one frame: OrganizedFastMesh, the box in the frame's pixels
// (clipped to the image), GrabCut3DMesh, and a pixel is object where most of its faces are.
py::array_t<std::uint8_t> segmentFrame(py::handle frame, const std::array<double, 4>& rect,
                                       std::optional<PinholeCamera> camera,
                                       const py::dict& kwargs) {
  const Parameters parameters = parametersFromKwargs(kwargs);
  const py::array array = py::module_::import("numpy").attr("asarray")(frame);
  if (array.ndim() < 2) throw Error("frame: expected (H, W, 3) points or (H, W) depths");
  const PinholeCamera frame_camera =
      camera ? *camera : kinectCamera(int(array.shape(1)), int(array.shape(0)));
  const pcl::PointCloud<pcl::PointXYZ> cloud = frameCloud(array, frame_camera);
  const BoxPrompt box =
      clippedPixelBox(frame_camera, PixelRect{rect[0], rect[1], rect[2], rect[3]});
  std::vector<std::uint8_t> mask;
  {
    py::gil_scoped_release release;
    const MeshArrays mesh = organizedMeshArrays(cloud);
    GrabCut3DMesh grabcut;
    grabcut.setInputView(viewOfMeshArrays(mesh));
    grabcut.setBoxes({box});
    grabcut.setParameters(parameters);
    pcl::PointIndices object_faces;
    grabcut.segment(object_faces);
    if (grabcut.getResult().initial_foreground == 0)
      throw Error("no surface of the frame lies inside the box: nothing to segment");
    mask = vertexMaskFromFaces(mesh, grabcut.getResult().labels);
  }
  return toNumpy(std::move(mask), {array.shape(0), array.shape(1)});
}

py::tuple loadFrame(const std::string& path) {
  pcl::PointCloud<pcl::PointXYZRGBA> frame;
  {
    py::gil_scoped_release release;
    frame = loadOrganizedPCD(path);
  }
  const py::ssize_t h = frame.height, w = frame.width;
  py::array_t<float> points({h, w, py::ssize_t(3)});
  py::array_t<std::uint8_t> colours({h, w, py::ssize_t(3)});
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const auto& p = frame[i];
    const float xyz[3] = {p.x, p.y, p.z};
    const std::uint8_t rgb[3] = {p.r, p.g, p.b};
    for (int a = 0; a < 3; ++a) {
      points.mutable_data()[3 * i + a] = xyz[a];
      colours.mutable_data()[3 * i + a] = rgb[a];
    }
  }
  return py::make_tuple(points, colours);
}

}  // namespace

void bindCloud(py::module_& m) {
  m.def("_segment_cloud", &segmentCloud, py::arg("points"), py::arg("boxes"), py::arg("colours"),
        py::arg("normals"), py::arg("parameters"));
  m.def("_segment_frame", &segmentFrame, py::arg("frame"), py::arg("rect"), py::arg("camera"),
        py::arg("parameters"));
  m.def("_load_frame", &loadFrame, py::arg("path"));  // grabcut3d.load_frame
}

}  // namespace grabcut3d::python
