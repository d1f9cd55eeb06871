#include "grabcut3d/synthetic/synthetic_frame.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <Eigen/Geometry>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

namespace {

std::array<std::uint8_t, 3> labelColour(std::int32_t label) {
  static const std::array<std::array<std::uint8_t, 3>, 8> hues{{{220, 60, 50},
                                                                {60, 170, 70},
                                                                {50, 90, 210},
                                                                {230, 190, 40},
                                                                {170, 70, 200},
                                                                {40, 190, 200},
                                                                {240, 130, 40},
                                                                {140, 140, 60}}};
  if (label <= 0) return {180, 180, 175};
  return hues[(label - 1) % hues.size()];
}

}  // namespace

SyntheticFrame renderSyntheticFrame(const SyntheticScene& scene, const PinholeCamera& camera,
                                    double noise, std::uint32_t seed) {
  if (!(noise >= 0.0) || !std::isfinite(noise))
    throw Error("synthetic frame: noise must be finite and >= 0, got " + std::to_string(noise));
  const int width = camera.width, height = camera.height;
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  std::vector<double> z_buffer(pixels, std::numeric_limits<double>::infinity());
  std::vector<std::int32_t> face_of(pixels, -1);
  const MeshArrays& mesh = scene.mesh;
  std::vector<Eigen::Vector3d> in_camera(mesh.points.size());
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    in_camera[i] = camera.toCamera(mesh.points[i].cast<double>());

  constexpr double kNear = 1e-3;
  for (std::int32_t f = 0; f < mesh.numFaces(); ++f) {
    const std::int64_t begin = mesh.face_offsets[f], end = mesh.face_offsets[f + 1];
    // A fan over the polygon: triangles as they are, n-gons split.
    for (std::int64_t k = begin + 1; k + 1 < end; ++k) {
      const Eigen::Vector3d c[3] = {in_camera[mesh.face_vertices[begin]],
                                    in_camera[mesh.face_vertices[k]],
                                    in_camera[mesh.face_vertices[k + 1]]};
      if (c[0].z() < kNear || c[1].z() < kNear || c[2].z() < kNear) continue;
      Eigen::Vector2d p[3];
      for (int j = 0; j < 3; ++j) p[j] = camera.project(c[j]);
      const double area =
          (p[1] - p[0]).x() * (p[2] - p[0]).y() - (p[1] - p[0]).y() * (p[2] - p[0]).x();
      if (std::abs(area) < 1e-12) continue;
      const int u0 = std::max(0, int(std::ceil(std::min({p[0].x(), p[1].x(), p[2].x()}))));
      const int u1 = std::min(width - 1, int(std::floor(std::max({p[0].x(), p[1].x(), p[2].x()}))));
      const int v0 = std::max(0, int(std::ceil(std::min({p[0].y(), p[1].y(), p[2].y()}))));
      const int v1 =
          std::min(height - 1, int(std::floor(std::max({p[0].y(), p[1].y(), p[2].y()}))));
      for (int v = v0; v <= v1; ++v) {
        for (int u = u0; u <= u1; ++u) {
          const Eigen::Vector2d q(u, v);
          auto edge = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
            return ((b - a).x() * (q - a).y() - (b - a).y() * (q - a).x()) / area;
          };
          const double w0 = edge(p[1], p[2]), w1 = edge(p[2], p[0]), w2 = edge(p[0], p[1]);
          if (w0 < 0.0 || w1 < 0.0 || w2 < 0.0) continue;
          // Perspective-correct depth: 1/z is linear in the image.
          const double z = 1.0 / (w0 / c[0].z() + w1 / c[1].z() + w2 / c[2].z());
          const std::size_t pixel = std::size_t(v) * width + u;
          if (z < z_buffer[pixel]) z_buffer[pixel] = z, face_of[pixel] = f;
        }
      }
    }
  }

  SyntheticFrame frame;
  frame.camera = camera;
  frame.depth_mm.assign(pixels, 0);
  frame.rgb.assign(pixels, {0, 0, 0});
  frame.labels.assign(pixels, -1);
  std::mt19937 random(seed);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  for (std::size_t pixel = 0; pixel < pixels; ++pixel) {
    const std::int32_t f = face_of[pixel];
    if (f < 0) continue;
    const double z = z_buffer[pixel];
    const double noisy = z + noise * 1.425e-3 * z * z * gaussian(random);
    const double millimetres = std::round(noisy * 1000.0);
    if (millimetres < 1.0 || millimetres > 65535.0) continue;
    frame.depth_mm[pixel] = std::uint16_t(millimetres);
    frame.labels[pixel] = scene.face_labels[f];
    // Lambert shading by the face normal against the viewing ray, in camera coordinates.
    const std::int64_t b = mesh.face_offsets[f];
    const Eigen::Vector3d a = in_camera[mesh.face_vertices[b]];
    const Eigen::Vector3d n = (in_camera[mesh.face_vertices[b + 1]] - a)
                                  .cross(in_camera[mesh.face_vertices[b + 2]] - a)
                                  .normalized();
    const Eigen::Vector3d ray((int(pixel % width) - camera.cx) / camera.fx,
                              (int(pixel / width) - camera.cy) / camera.fy, 1.0);
    const double shade = 0.35 + 0.65 * std::abs(n.dot(ray.normalized()));
    const auto colour = labelColour(frame.labels[pixel]);
    for (int j = 0; j < 3; ++j) frame.rgb[pixel][j] = std::uint8_t(std::lround(colour[j] * shade));
  }
  return frame;
}

pcl::PointCloud<pcl::PointXYZRGBA> syntheticFrameCloud(const SyntheticFrame& frame) {
  const PinholeCamera& camera = frame.camera;
  pcl::PointCloud<pcl::PointXYZRGBA> cloud(camera.width, camera.height);
  cloud.is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const std::size_t pixel = std::size_t(v) * camera.width + u;
      pcl::PointXYZRGBA& p = cloud[pixel];
      p.r = frame.rgb[pixel][0], p.g = frame.rgb[pixel][1], p.b = frame.rgb[pixel][2], p.a = 255;
      if (frame.depth_mm[pixel] == 0) {
        p.x = p.y = p.z = nan;
        continue;
      }
      const double z = frame.depth_mm[pixel] / 1000.0;
      p.x = float((u - camera.cx) * z / camera.fx);
      p.y = float((v - camera.cy) * z / camera.fy);
      p.z = float(z);
    }
  }
  return cloud;
}

PinholeCamera orbitCamera(const PinholeCamera& camera, const Eigen::Vector3d& centre,
                          double angle) {
  // camera_to_world' = T(centre) R_z(angle) T(-centre) camera_to_world, inverted.
  Eigen::Affine3d motion = Eigen::Translation3d(centre) *
                           Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) *
                           Eigen::Translation3d(-centre);
  PinholeCamera moved = camera;
  moved.world_to_camera = camera.world_to_camera * motion.inverse().matrix();
  return moved;
}

}  // namespace grabcut3d
