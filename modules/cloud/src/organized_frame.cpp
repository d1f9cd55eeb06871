#include "grabcut3d/cloud/organized_frame.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include <pcl/common/angles.h>
#include <Eigen/Geometry>

#include "grabcut3d/algorithm/detail/polygon_geometry.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/stopwatch.h"

namespace grabcut3d {

namespace {

// A window pixel's point may stray this far (pixels, per axis) from its own pixel under the
// camera; the window's margin allows for twice as much. Three quarters of a pixel admit a
// principal point off by half a pixel (PCL's grabber frames against the Kinect default).
constexpr double kReprojectionTolerance = 0.75;

std::string rectText(const PixelRect& r) {
  std::ostringstream out;
  out << std::setprecision(6) << "[" << r.u_min << ", " << r.v_min << ", " << r.u_max << ", "
      << r.v_max << "]";
  return out.str();
}

// pcl::OrganizedFastMesh's shadow test with its defaults (viewpoint 0, angle tolerance 12.5
// degrees, no distance tolerance, no edge length limit): the edge a-b is shadowed when it runs
// within 12.5 degrees of the ray to a. The same float expressions, so the same decisions.
struct ShadowTest {
  float cos_angle_tolerance = std::abs(std::cos(pcl::deg2rad(12.5f)));

  bool shadowed(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const {
    const Eigen::Vector3f dir_a = Eigen::Vector3f::Zero() - a;
    const Eigen::Vector3f dir_b = b - a;
    const float distance_to_points = dir_a.norm();
    const float distance_between_points = dir_b.norm();
    float cos_angle = dir_a.dot(dir_b) / (distance_to_points * distance_between_points);
    if (std::isnan(cos_angle)) cos_angle = 1.0f;
    return std::fabs(cos_angle) >= cos_angle_tolerance;
  }
  bool shadowed(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                const Eigen::Vector3f& c) const {
    return shadowed(a, b) || shadowed(b, c) || shadowed(c, a);
  }
};

}  // namespace

struct OrganizedFrameSegmenter::Buffers {
  GridMesh window;                      // the window's points and all its faces
  std::vector<std::uint8_t> finite;     // per window pixel: finite (OrganizedFastMesh's validity)
  std::vector<std::uint8_t> usable;     // per window pixel: finite and in the mask
  std::vector<std::uint8_t> in_f;       // per window face: centroid in the box's frustum
  std::vector<std::uint8_t> marks;      // per window pixel: a corner of F
  GridMesh region;                      // F and its ring, on the window's grid
  std::vector<std::int32_t> region_of;  // per region face: its window face
  NodeMask foreground;
  std::shared_ptr<SurfaceGraph> graph = std::make_shared<SurfaceGraph>();
  GridFaceGraphBuilder builder;
  std::vector<std::int32_t> object_count, face_count;  // per window pixel
  std::vector<ClickSeed> clicks;                       // the seeds, one region face each
};

OrganizedFrameSegmenter::OrganizedFrameSegmenter() : buffers_(std::make_unique<Buffers>()) {}
OrganizedFrameSegmenter::~OrganizedFrameSegmenter() = default;

GridMesh OrganizedFrameSegmenter::regionMesh() const {
  GridMesh mesh = buffers_->region;
  mesh.points = buffers_->window.points;
  return mesh;
}

void OrganizedFrameSegmenter::setParameters(const Parameters& parameters) {
  validateParameters(parameters);
  parameters_ = parameters;
}

const OrganizedFrameResult& OrganizedFrameSegmenter::segment(
    const FrameView& frame, const BoxPrompt& box, const std::vector<std::uint8_t>& valid,
    const std::vector<std::uint8_t>& seeds) {
  const std::string where = "organized frame: ";
  if (frame.height < 2 || frame.width < 2)
    throw Error(where + "the cloud is not organized (" + std::to_string(frame.width) + " x " +
                std::to_string(std::max(frame.height, 1)) +
                "); expected a depth frame, height > 1");
  const int W = frame.width, H = frame.height;
  const std::size_t n = std::size_t(W) * std::size_t(H);
  if (!valid.empty() && valid.size() != n)
    throw Error(where + "the validity mask has " + std::to_string(valid.size()) + " entries for " +
                std::to_string(n) + " pixels");
  if (!seeds.empty() && seeds.size() != n)
    throw Error(where + "the seed mask has " + std::to_string(seeds.size()) + " entries for " +
                std::to_string(n) + " pixels");
  try {
    validateBoxPrompt(box);
  } catch (const Error& error) {
    std::string message = error.what();
    if (message.rfind("box 0: ", 0) == 0) message = message.substr(7);
    throw Error(where + "the rectangle " + rectText(box.rect) + ": " + message);
  }
  if (box.camera.width != W || box.camera.height != H)
    throw Error(where + "the camera is " + std::to_string(box.camera.width) + " x " +
                std::to_string(box.camera.height) + " but the frame " + std::to_string(W) + " x " +
                std::to_string(H) + ": the box must be drawn in the frame's own camera");

  Buffers& b = *buffers_;
  OrganizedFrameResult& result = result_;
  result.timings.clear();
  result.object_triangles.clear();
  StageTimer timer(result.timings);

  // The rectangle must hold a valid pixel (a centre inside it, bounds included).
  const PixelRect& rect = box.rect;
  const int u_first = std::max(0, int(std::ceil(rect.u_min)));
  const int u_last = std::min(W - 1, int(std::floor(rect.u_max)));
  const int v_first = std::max(0, int(std::ceil(rect.v_min)));
  const int v_last = std::min(H - 1, int(std::floor(rect.v_max)));
  bool any_valid = false;
  for (int v = v_first; v <= v_last && !any_valid; ++v) {
    for (int u = u_first; u <= u_last && !any_valid; ++u) {
      const std::size_t i = std::size_t(v) * W + u;
      any_valid = frame.point(i).allFinite() && (valid.empty() || valid[i]);
    }
  }
  if (!any_valid)
    throw Error(where + "the rectangle " + rectText(rect) + " holds no valid pixel of the " +
                std::to_string(W) + " x " + std::to_string(H) + " frame");

  auto mesh_stage = timer.stage("mesh");
  // The window: quads whose faces may have their centroid in the frustum (a corner within
  // 2 * tolerance of the rectangle), one more quad each side for the ring, clipped.
  const double margin = 2.0 * kReprojectionTolerance;
  auto window_of = [&](bool whole) {
    PixelWindow w;
    if (whole) return PixelWindow{0, 0, W, H};
    const int qu0 = int(std::floor(rect.u_min - margin)) - 2;
    const int qu1 = int(std::floor(rect.u_max + margin)) + 1;
    const int qv0 = int(std::floor(rect.v_min - margin)) - 2;
    const int qv1 = int(std::floor(rect.v_max + margin)) + 1;
    w.u_begin = std::clamp(qu0, 0, W - 2);
    w.v_begin = std::clamp(qv0, 0, H - 2);
    w.u_end = std::clamp(qu1, 0, W - 2) + 2;  // the last quad's right column, exclusive + 1
    w.v_end = std::clamp(qv1, 0, H - 2) + 2;
    return w;
  };
  // Reads the window's points; false when a valid point strays from its pixel (or lies behind
  // the camera), i.e. the camera is not the frame's.
  auto read_window = [&](const PixelWindow& w, bool check) {
    GridMesh& grid = b.window;
    grid.width = w.width();
    grid.height = w.height();
    const std::size_t count = std::size_t(grid.width) * grid.height;
    grid.points.resize(count);
    b.finite.resize(count);
    b.usable.resize(count);
    const Eigen::Matrix3d rotation = box.camera.world_to_camera.topLeftCorner<3, 3>();
    const Eigen::Vector3d translation = box.camera.world_to_camera.topRightCorner<3, 1>();
    const bool identity = box.camera.world_to_camera.isIdentity(0.0);
    bool on_rays = true;
    for (int y = 0; y < grid.height; ++y) {
      for (int x = 0; x < grid.width; ++x) {
        const std::size_t i = std::size_t(w.v_begin + y) * W + std::size_t(w.u_begin + x);
        const std::size_t k = std::size_t(y) * grid.width + x;
        const Eigen::Vector3f p = frame.point(i);
        const bool finite = p.allFinite();
        b.finite[k] = finite;
        b.usable[k] = finite && (valid.empty() || valid[i]);
        // Invalid pixels are never used by a face; (0, 0, 0) keeps the mesh finite.
        grid.points[k] = b.usable[k] ? p : Eigen::Vector3f::Zero();
        if (!check || !b.usable[k] || !on_rays) continue;
        const Eigen::Vector3d c = identity
                                      ? p.cast<double>()
                                      : Eigen::Vector3d(rotation * p.cast<double>() + translation);
        const double u = w.u_begin + x, v = w.v_begin + y;
        on_rays = c.z() > 0.0 &&
                  std::abs(box.camera.fx * c.x() + (box.camera.cx - u) * c.z()) <=
                      kReprojectionTolerance * c.z() &&
                  std::abs(box.camera.fy * c.y() + (box.camera.cy - v) * c.z()) <=
                      kReprojectionTolerance * c.z();
      }
    }
    return on_rays;
  };
  // A finite hard_background_cost lets every face change label: GrabCut3DMesh then cuts the
  // whole mesh's graph, and so does this (the whole frame, every face a node).
  const bool every_face = !std::isinf(parameters_.energy.hard_background_cost);
  result.whole_frame = false;
  result.window = window_of(every_face);
  if (every_face) {
    result.whole_frame = true;
    read_window(result.window, false);
  } else if (!read_window(result.window, true)) {
    result.whole_frame = true;
    result.window = window_of(true);
    read_window(result.window, false);
  }
  const PixelWindow& w = result.window;

  // OrganizedFastMesh's TRIANGLE_ADAPTIVE_CUT over the window's quads, in its order: a quad of
  // four finite corners is split along the diagonal of the smaller depth difference, else its
  // one all-finite triangle is kept; shadowed triangles are left out, then triangles with a
  // corner outside the mask (organizedMeshArrays' filter).
  GridMesh& grid = b.window;
  grid.clearFaces();
  const ShadowTest shadow;
  using T = GridTriangle;
  for (int y = 0; y + 1 < grid.height; ++y) {
    for (int x = 0; x + 1 < grid.width; ++x) {
      const std::int32_t i = y * grid.width + x, r = i + 1, d = i + grid.width, dr = d + 1;
      const bool fi = b.finite[i], fr = b.finite[r], fd = b.finite[d], fdr = b.finite[dr];
      if (int(fi) + fr + fd + fdr < 3) continue;
      auto add = [&](T kind, std::int32_t a, std::int32_t p, std::int32_t q) {
        // Shadowing reads the frame's points: a masked-out pixel is still finite there.
        auto frame_point = [&](std::int32_t k) { return frame.point(w.frameIndex(k, W)); };
        if (shadow.shadowed(frame_point(a), frame_point(p), frame_point(q))) return;
        if (b.usable[a] && b.usable[p] && b.usable[q]) grid.addFace(i, kind);
      };
      if (fi && fr && fd && fdr) {
        auto z = [&](std::int32_t k) { return frame.point(w.frameIndex(k, W)).z(); };
        const float dist_right_cut = std::abs(z(d) - z(r));
        const float dist_left_cut = std::abs(z(i) - z(dr));
        if (dist_right_cut >= dist_left_cut) {
          add(T::kRightCutUpper, i, dr, r);
          add(T::kRightCutLower, i, d, dr);
        } else {
          add(T::kLeftCutUpper, i, d, r);
          add(T::kLeftCutLower, r, d, dr);
        }
      } else {
        if (fi && fdr && fr) add(T::kRightCutUpper, i, dr, r);
        if (fi && fd && fdr) add(T::kRightCutLower, i, d, dr);
        if (fi && fd && fr) add(T::kLeftCutUpper, i, d, r);
        if (fr && fd && fdr) add(T::kLeftCutLower, r, d, dr);
      }
    }
  }
  result.window_faces = grid.numFaces();
  mesh_stage.stop();

  // F: the faces whose centroid lies in the frustum (BoxPrompt::contains, as the mesh path
  // tests it); the region: F and the faces with two corners on F (box_region.h's rule).
  auto region_stage = timer.stage("region");
  const std::int32_t num_window_faces = grid.numFaces();
  b.in_f.assign(std::size_t(num_window_faces), 0);
  b.marks.assign(grid.points.size(), 0);
  for (std::int32_t f = 0; f < num_window_faces; ++f) {
    const Eigen::Vector3d centroid = detail::polygonCentroid(3, [&](std::int64_t k) {
      return Eigen::Vector3d(grid.points[grid.corner(f, int(k))].cast<double>());
    });
    if (!box.contains(centroid)) continue;
    b.in_f[f] = 1;
    for (int k = 0; k < 3; ++k) b.marks[grid.corner(f, k)] = 1;
  }
  GridMesh& region = b.region;
  region.width = grid.width;
  region.height = grid.height;
  region.points.swap(grid.points);  // shared: the region is a subset of the window's faces
  region.clearFaces();
  b.region_of.clear();
  b.foreground.clear();
  for (std::int32_t f = 0; f < num_window_faces; ++f) {
    const int hits =
        b.marks[grid.corner(f, 0)] + b.marks[grid.corner(f, 1)] + b.marks[grid.corner(f, 2)];
    if (!every_face && !b.in_f[f] && hits < 2) continue;
    region.addFace(grid.face_quad[f], grid.face_kind[f]);
    b.region_of.push_back(f);
    b.foreground.push_back(b.in_f[f]);
  }
  result.region_faces = region.numFaces();
  // Each seed pixel: the first region face that has it as a corner (marks reused: 2 = taken).
  b.clicks.clear();
  if (!seeds.empty()) {
    for (std::int32_t f = 0; f < region.numFaces(); ++f) {
      for (int k = 0; k < 3; ++k) {
        const std::int32_t c = region.corner(f, k);
        if (!seeds[w.frameIndex(c, W)] || b.marks[c] == 2) continue;
        b.marks[c] = 2;
        b.clicks.push_back({f, true});
      }
    }
  }
  result.object_seeds = std::int64_t(b.clicks.size());
  region_stage.stop();

  SegmentationResult& segmentation = result.segmentation;
  if (region.numFaces() == 0) {
    // Nothing of the frame in the box: every face keeps the background label.
    segmentation = SegmentationResult{};
  } else {
    auto graph_stage = timer.stage("graph");
    SurfaceGraph& graph = *b.graph;
    b.builder.build(region, graph);
    if (parameters_.colour.weight > 0.0 && frame.bgr) {
      // As faceColours of the mesh path: the mean of the corners' colours in [0, 1].
      graph.colours.resize(std::size_t(region.numFaces()));
      for (std::int32_t f = 0; f < region.numFaces(); ++f) {
        Eigen::Vector3f sum = Eigen::Vector3f::Zero();
        for (int k = 0; k < 3; ++k) {
          const std::uint8_t* bgr = frame.bgr + w.frameIndex(region.corner(f, k), W) * frame.stride;
          sum += Eigen::Vector3f(bgr[2], bgr[1], bgr[0]) / 255.0f;
        }
        graph.colours[f] = sum / 3.0f;
      }
    }
    graph_stage.stop();
    auto cut_stage = timer.stage("cut");
    segmentation =
        GrabCutSolver(b.graph, parameters_)
            .segment(Prompt::ofForeground(b.foreground, std::vector<BoxPrompt>{box}, b.clicks));
    cut_stage.stop();
  }

  // The mask: a pixel is object when at least half of its faces are (vertexMaskFromFaces).
  // Every face of an object pixel lies in the window (the object is in F, F's quads are a
  // quad away from the window's edge), so the window's counts are the whole frame's.
  auto mask_stage = timer.stage("mask");
  result.mask.assign(n, 0);
  b.object_count.assign(region.points.size(), 0);
  b.face_count.assign(region.points.size(), 0);
  for (std::int32_t f = 0; f < num_window_faces; ++f)
    for (int k = 0; k < 3; ++k) ++b.face_count[grid.corner(f, k)];
  for (std::int32_t f = 0; f < region.numFaces(); ++f) {
    if (!segmentation.labels[f]) continue;
    for (int k = 0; k < 3; ++k) {
      const std::int32_t c = region.corner(f, k);
      ++b.object_count[c];
      result.object_triangles.push_back(std::int32_t(w.frameIndex(c, W)));
    }
  }
  for (int y = 0; y < region.height; ++y) {
    for (int x = 0; x < region.width; ++x) {
      const std::size_t k = std::size_t(y) * region.width + x;
      if (b.object_count[k] > 0 && 2 * b.object_count[k] >= b.face_count[k])
        result.mask[std::size_t(w.v_begin + y) * W + std::size_t(w.u_begin + x)] = 1;
    }
  }
  grid.points.swap(region.points);  // back to the window, for the next frame
  mask_stage.stop();
  return result;
}

}  // namespace grabcut3d
