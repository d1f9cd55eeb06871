#include "grabcut3d/mesh/box_region.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "grabcut3d/algorithm/detail/mesh_errors.h"
#include "grabcut3d/algorithm/detail/polygon_geometry.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/stopwatch.h"
#include "mesh_view_access.h"

namespace grabcut3d {

namespace {

// One bounding plane of a frustum in world coordinates: inside satisfies
// normal . w + offset >= 0. A vertex counts as outside only below -margin, a bound far above
// every rounding error of BoxPrompt::contains and of the centroid (1e-9 of the magnitudes
// involved, against errors of a few 1e-16), so "all corners outside" implies
// contains(centroid) == false exactly.
struct Plane {
  Eigen::Vector3d normal;
  double offset;
  double margin;
};

// The frustum of `box` as planes in camera coordinates c (a . c + d >= 0 inside): c.z > 0, the
// depth range, and the rectangle's four sides (u >= u_min is fx c.x + (cx - u_min) c.z >= 0
// for c.z > 0). `max_abs` bounds every vertex coordinate.
std::vector<Plane> frustumPlanes(const BoxPrompt& box, double max_abs) {
  const PinholeCamera& camera = box.camera;
  const Eigen::Matrix3d rotation = camera.world_to_camera.topLeftCorner<3, 3>();
  const Eigen::Vector3d translation = camera.world_to_camera.topRightCorner<3, 1>();
  // Bound on any camera coordinate of a point with |w_j| <= max_abs.
  const double camera_bound =
      rotation.cwiseAbs().rowwise().sum().maxCoeff() * max_abs + translation.cwiseAbs().maxCoeff();
  std::vector<Plane> planes;
  auto add = [&](const Eigen::Vector3d& a, double d, double coefficient_scale) {
    const double margin = 1e-9 * (coefficient_scale * camera_bound + std::abs(d));
    planes.push_back({rotation.transpose() * a, a.dot(translation) + d, margin});
  };
  add({0, 0, 1}, 0.0, 1.0);
  if (box.depth) {
    add({0, 0, 1}, -box.depth->first, 1.0);
    add({0, 0, -1}, box.depth->second, 1.0);
  }
  const PixelRect& r = box.rect;
  add({camera.fx, 0, camera.cx - r.u_min}, 0.0,
      std::abs(camera.fx) + std::abs(camera.cx) + std::abs(r.u_min));
  add({-camera.fx, 0, r.u_max - camera.cx}, 0.0,
      std::abs(camera.fx) + std::abs(camera.cx) + std::abs(r.u_max));
  add({0, camera.fy, camera.cy - r.v_min}, 0.0,
      std::abs(camera.fy) + std::abs(camera.cy) + std::abs(r.v_min));
  add({0, -camera.fy, r.v_max - camera.cy}, 0.0,
      std::abs(camera.fy) + std::abs(camera.cy) + std::abs(r.v_max));
  return planes;
}

// F for `Code`, an unsigned integer holding 8 outside-bits per pretested box (at most 7 planes
// per box): per vertex the planes it lies outside of, per face the AND over its corners.
template <typename Code>
std::vector<std::int32_t> insideAllFrusta(const MeshView& view, const VertexScan& scan,
                                          const std::vector<BoxPrompt>& boxes,
                                          std::vector<Code>& outside) {
  const std::size_t pretested = std::min(boxes.size(), sizeof(Code));
  std::vector<std::vector<Plane>> planes;
  for (std::size_t b = 0; b < pretested; ++b)
    planes.push_back(frustumPlanes(boxes[b], scan.max_abs_coordinate));
  outside.resize(static_cast<std::size_t>(view.num_points));
  std::vector<std::int32_t> inside;
  detail::visitMeshView(view, [&](const auto& points, const auto& faces) {
    for (std::int32_t v = 0; v < view.num_points; ++v) {
      const Eigen::Vector3d w = points[v].template cast<double>();
      Code code = 0;
      for (std::size_t b = 0; b < pretested; ++b) {
        for (std::size_t p = 0; p < planes[b].size(); ++p) {
          const Plane& plane = planes[b][p];
          if (plane.normal.dot(w) + plane.offset < -plane.margin)
            code |= static_cast<Code>(Code(1) << (8 * b + p));
        }
      }
      outside[v] = code;
    }
    for (std::int64_t f = 0; f < view.num_faces; ++f) {
      const std::int64_t size = faces.size(f);
      if (size < 3) detail::throwTooFewCorners(f, size);
      const auto corners = faces.corners(f);
      Code common = static_cast<Code>(~Code(0));
      for (std::int64_t k = 0; k < size; ++k) {
        const std::int64_t v = corners[k];
        if (v < 0 || v >= view.num_points) detail::throwVertexOutOfRange(f, v, view.num_points);
        common &= outside[v];
      }
      if (common != 0) continue;  // every corner outside one plane of one box
      const Eigen::Vector3d centroid =
          detail::polygonCentroid(size, [&](std::int64_t k) -> Eigen::Vector3d {
            return points[corners[k]].template cast<double>();
          });
      bool in_all = true;
      for (const BoxPrompt& box : boxes) {
        if (!box.contains(centroid)) {
          in_all = false;
          break;
        }
      }
      if (in_all) inside.push_back(static_cast<std::int32_t>(f));
    }
  });
  // After the faces, as faceCentroids checks: a bad face is reported before a bad vertex.
  if (scan.first_non_finite >= 0) detail::throwNotFinite(scan.first_non_finite);
  return inside;
}

// F with the narrowest code that holds every box (boxes beyond 8 get only the exact test);
// with one box, `marks` gets the per-vertex codes, for regionOf to reuse.
std::vector<std::int32_t> insideAllFrusta(const MeshView& view, const VertexScan& scan,
                                          const std::vector<BoxPrompt>& boxes,
                                          std::vector<std::uint8_t>& marks) {
  if (boxes.empty()) throw Error("no box given: at least one box prompt is needed");
  for (std::size_t b = 0; b < boxes.size(); ++b) validateBoxPrompt(boxes[b], b);
  if (boxes.size() == 1) return insideAllFrusta<std::uint8_t>(view, scan, boxes, marks);
  if (boxes.size() == 2) {
    std::vector<std::uint16_t> outside;
    return insideAllFrusta(view, scan, boxes, outside);
  }
  if (boxes.size() <= 4) {
    std::vector<std::uint32_t> outside;
    return insideAllFrusta(view, scan, boxes, outside);
  }
  std::vector<std::uint64_t> outside;
  return insideAllFrusta(view, scan, boxes, outside);
}

// Region vertex -> its index in the region's mesh: an open-addressing table sized by the
// region, since an array over the scene's vertices would be memory first touched at every run.
class VertexNumbering {
 public:
  explicit VertexNumbering(std::size_t expected) { resize(expected); }

  /// The index of scene vertex v, assigning `size()` to a vertex not seen before.
  std::int32_t indexOf(std::int32_t v, bool& added) {
    if (2 * (size_ + 1) > slots_.size()) resize(slots_.size());
    std::size_t slot = hash(v);
    for (; slots_[slot].first >= 0; slot = (slot + 1) & mask_) {
      if (slots_[slot].first == v) {
        added = false;
        return slots_[slot].second;
      }
    }
    slots_[slot] = {v, static_cast<std::int32_t>(size_)};
    added = true;
    return static_cast<std::int32_t>(size_++);
  }

 private:
  std::size_t hash(std::int32_t v) const {
    return (static_cast<std::uint32_t>(v) * 2654435761u) & mask_;
  }
  void resize(std::size_t entries) {
    std::size_t capacity = 16;
    while (capacity < 2 * entries) capacity *= 2;
    std::vector<std::pair<std::int32_t, std::int32_t>> old(capacity, {-1, -1});
    old.swap(slots_);
    mask_ = capacity - 1;
    for (const auto& [key, value] : old) {
      if (key < 0) continue;
      std::size_t slot = hash(key);
      while (slots_[slot].first >= 0) slot = (slot + 1) & mask_;
      slots_[slot] = {key, value};
    }
  }

  std::vector<std::pair<std::int32_t, std::int32_t>> slots_;
  std::size_t mask_ = 0, size_ = 0;
};

// boxRegion with `marks` as the per-vertex scratch (any content, resized here).
BoxRegion regionOf(const MeshView& view, const std::vector<std::int32_t>& foreground_faces,
                   std::vector<std::uint8_t>& marks) {
  BoxRegion region;
  // Per vertex: 1 for a corner of F.
  marks.assign(static_cast<std::size_t>(view.num_points), 0);
  std::vector<std::uint8_t>& vertex = marks;
  constexpr std::uint8_t kForeground = 1;
  detail::visitMeshView(view, [&](const auto& points, const auto& faces) {
    auto corner_vertex = [&](std::int64_t f, std::int64_t k) {
      const std::int64_t v = faces.corners(f)[k];
      if (v < 0 || v >= view.num_points) detail::throwVertexOutOfRange(f, v, view.num_points);
      return static_cast<std::int32_t>(v);
    };
    for (std::int32_t f : foreground_faces) {
      if (f < 0 || f >= view.num_faces) throw Error("box region: face index out of range");
      for (std::int64_t k = 0; k < faces.size(f); ++k) vertex[corner_vertex(f, k)] = kForeground;
    }
    // A face sharing an edge with F has two corners on F; faces with two such corners are a
    // superset of the edge ring (faceRegion's rule), which is harmless: they are background.
    std::size_t next = 0;
    for (std::int64_t f = 0; f < view.num_faces; ++f) {
      const bool in_f = next < foreground_faces.size() && foreground_faces[next] == f;
      if (in_f) ++next;
      int hits = 0;
      if (!in_f) {
        const std::int64_t size = faces.size(f);
        const auto corners = faces.corners(f);
        for (std::int64_t k = 0; k < size && hits < 2; ++k) {
          const std::int64_t v = corners[k];
          if (v < 0 || v >= view.num_points) detail::throwVertexOutOfRange(f, v, view.num_points);
          hits += vertex[v] == kForeground;
        }
      }
      if (in_f || hits >= 2) {
        region.faces.push_back(static_cast<std::int32_t>(f));
        region.foreground.push_back(in_f ? 1 : 0);
      }
    }
    if (next != foreground_faces.size())
      throw Error("box region: the foreground faces must be increasing, without repeats");
    MeshArrays& mesh = region.mesh;
    std::size_t corners = 0;
    for (std::int32_t f : region.faces) corners += static_cast<std::size_t>(faces.size(f));
    mesh.face_offsets.reserve(region.faces.size() + 1);
    mesh.face_vertices.reserve(corners);
    // A closed triangle mesh has about one vertex per two faces, six corners per vertex.
    VertexNumbering numbering(corners / 5 + 1);
    for (std::int32_t f : region.faces) {
      for (std::int64_t k = 0; k < faces.size(f); ++k) {
        const std::int32_t v = corner_vertex(f, k);
        bool added = false;
        mesh.face_vertices.push_back(numbering.indexOf(v, added));
        if (added) mesh.points.push_back(points[v]);
      }
      mesh.face_offsets.push_back(static_cast<std::int64_t>(mesh.face_vertices.size()));
    }
  });
  return region;
}

}  // namespace

std::vector<std::int32_t> facesInsideAllFrusta(const MeshView& view, const VertexScan& scan,
                                               const std::vector<BoxPrompt>& boxes) {
  std::vector<std::uint8_t> marks;
  return insideAllFrusta(view, scan, boxes, marks);
}

BoxRegion boxRegion(const MeshView& view, const std::vector<std::int32_t>& foreground_faces) {
  std::vector<std::uint8_t> marks;
  return regionOf(view, foreground_faces, marks);
}

BoxRegion findBoxRegion(const MeshView& view, const VertexScan& scan,
                        const std::vector<BoxPrompt>& boxes, StageTimings* timings) {
  Stopwatch watch;
  std::vector<std::uint8_t> marks;  // the frustum codes, then the marks of F's corners
  const std::vector<std::int32_t> inside = insideAllFrusta(view, scan, boxes, marks);
  if (timings) timings->emplace_back("frustum", watch.lap());
  BoxRegion region = regionOf(view, inside, marks);
  if (timings) timings->emplace_back("region", watch.lap());
  return region;
}

}  // namespace grabcut3d
