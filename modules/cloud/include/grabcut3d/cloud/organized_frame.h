#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/grid_face_graph.h"
#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/algorithm/segmentation.h"
#include "grabcut3d/algorithm/stage_timer.h"

namespace grabcut3d {

/// The pixels of an organized frame that were meshed: columns [u_begin, u_end), rows
/// [v_begin, v_end).
struct PixelWindow {
  int u_begin = 0, v_begin = 0, u_end = 0, v_end = 0;
  int width() const { return u_end - u_begin; }
  int height() const { return v_end - v_begin; }
  /// The frame pixel (row-major in a frame `frame_width` wide) of the window's pixel k
  /// (row-major in the window).
  std::size_t frameIndex(std::int32_t k, int frame_width) const {
    return std::size_t(v_begin + k / width()) * std::size_t(frame_width) +
           std::size_t(u_begin + k % width());
  }
};

/// What one organized frame and box gave.
///   mask              per frame pixel (row-major): 1 for the object. A pixel is object when at
///                     least half of the faces using it are (vertexMaskFromFaces' rule)
///   object_triangles  the object's faces, three frame pixels each, in the order (and corner
///                     order) of the whole frame's organizedMeshArrays
///   window            the pixels meshed: the box's rectangle with a margin (below)
///   whole_frame       true when the window check failed and the whole frame was meshed
///   window_faces      faces of the window's mesh
///   region_faces      the graph's nodes: F and its one-ring
///   object_seeds      the seed pixels that became object clicks (a region face each)
///   segmentation      the solver's record; labels per region face, initial_foreground = |F|
///   timings           seconds per stage: "mesh" (the window's triangles), "region" (F and the
///                     ring), "graph", "cut" (the solver), "mask"
struct OrganizedFrameResult {
  std::vector<std::uint8_t> mask;
  std::vector<std::int32_t> object_triangles;
  PixelWindow window;
  bool whole_frame = false;
  std::int64_t window_faces = 0;
  std::int64_t region_faces = 0;
  std::int64_t object_seeds = 0;
  SegmentationResult segmentation;
  StageTimings timings;
};

/// 3D GrabCut of one organized depth frame (point (u, v) at index v * width + u) prompted by a
/// box drawn in the sensor's own camera: the labels of today's path (the whole frame meshed by
/// organizedMeshArrays, then GrabCut3DMesh with the same box), computed from the box's pixels
/// alone.
///
/// Since the camera is the sensor's, every point lies on its pixel's ray, and a face whose
/// centroid lies in the box's frustum has its corners within a pixel of the rectangle. So only
/// the rectangle and a margin of about four pixels (F's quads, their one-ring, and twice the
/// tolerance of the check below) are meshed, with OrganizedFastMesh's rule
/// (TRIANGLE_ADAPTIVE_CUT, shadowed triangles left out, computed as PCL computes it). F is found
/// by the exact frustum test (BoxPrompt::contains of each face's centroid) on those faces, the
/// graph of F and its one-ring is built by index arithmetic (GridFaceGraphBuilder) and
/// GrabCutSolver cuts it; faces outside are hard background.
///
/// Why the labels are equal: the graph is GrabCut3DMesh's box-region graph of the whole frame's
/// mesh bit for bit (the same faces in the same order, the same geometry), and the solver gets
/// the same prompt. Nothing depends on the rest of the frame: ⟨dΔ⟩ and ⟨dθ⟩ are means over the
/// links with an end in F, ⟨g⟩ over F's nodes, the median link length over F's links, and a
/// path from F reaches B first at a ring face. The whole graph's labels are the same
/// (architecture.md: the box region), which the tests check against the eval's whole-graph
/// solve too.
///
/// The window's valid points are checked to project within three quarters of a pixel of their
/// own pixel (which admits a principal point off by half a pixel, as in PCL's grabber frames
/// against the Kinect default); when one does not (the camera is not the frame's), the whole
/// frame is meshed instead (whole_frame), which assumes nothing. So it is, and every face is a
/// node, with a finite energy.hard_background_cost (GrabCut3DMesh's whole-graph case). Points
/// outside the window are not checked: the camera must be the frame's own. Every buffer (the
/// window's mesh, the side tables, the graph, the mask) is kept from one frame to the next.
///
/// Errors (grabcut3d::Error): a cloud that is not organized or not the camera's size, a mask of
/// the wrong size, an invalid camera or box, a rectangle wholly outside the frame, one holding
/// no valid pixel, invalid parameters.
class OrganizedFrameSegmenter {
 public:
  OrganizedFrameSegmenter();
  ~OrganizedFrameSegmenter();

  void setParameters(const Parameters& parameters);
  const Parameters& getParameters() const { return parameters_; }

  /// The object in `rect` (the frame's pixels, bounds included) seen by `camera`; `valid`:
  /// empty, or one entry per pixel (0: not a point, as organizedMeshArrays' mask).
  template <typename PointT>
  const OrganizedFrameResult& segment(const pcl::PointCloud<PointT>& frame, const PixelRect& rect,
                                      const PinholeCamera& camera,
                                      const std::vector<std::uint8_t>& valid = {});
  /// The same with a whole BoxPrompt (its camera and rectangle, and an optional depth range).
  template <typename PointT>
  const OrganizedFrameResult& segment(const pcl::PointCloud<PointT>& frame, const BoxPrompt& box,
                                      const std::vector<std::uint8_t>& valid = {});

  const OrganizedFrameResult& getResult() const { return result_; }
  /// The last frame's graph nodes (F and its ring) as a grid mesh on the window's pixels: a
  /// copy, for tests and benchmarks (buildFaceGraph(toMeshArrays(...)) gives the same graph).
  GridMesh regionMesh() const;

  /// A frame's points as the segmenter reads them: x, y, z floats at the start of each point of
  /// `stride` bytes; `bgr` (optional) the blue, green, red bytes of point 0, same stride.
  struct FrameView {
    const std::uint8_t* xyz = nullptr;
    const std::uint8_t* bgr = nullptr;
    std::size_t stride = 0;
    int width = 0, height = 0;

    /// Pixel i's point (row-major), read unaligned: PCL's points are padded structs.
    Eigen::Vector3f point(std::size_t i) const {
      float p[3];
      std::memcpy(p, xyz + i * stride, sizeof p);
      return {p[0], p[1], p[2]};
    }
  };
  /// `seeds`: empty, or one entry per pixel, 1 where the pixel is known to be the object (an
  /// ObjectFollower's evidence): a region face with that pixel as a corner becomes an object
  /// click (Prompt::clicks: a hard constraint whose disc joins F, and whose part the component
  /// filter keeps). Each seed costs a disc search over the graph, so seeds should be sparse.
  const OrganizedFrameResult& segment(const FrameView& frame, const BoxPrompt& box,
                                      const std::vector<std::uint8_t>& valid,
                                      const std::vector<std::uint8_t>& seeds = {});
  /// The view of a PCL cloud's points (and colours, when PointT has them).
  template <typename PointT>
  static FrameView viewOf(const pcl::PointCloud<PointT>& frame);

 private:
  struct Buffers;
  Parameters parameters_;
  std::unique_ptr<Buffers> buffers_;
  OrganizedFrameResult result_;
};

/// One-shot form of OrganizedFrameSegmenter::segment.
template <typename PointT>
OrganizedFrameResult segmentOrganizedFrame(const pcl::PointCloud<PointT>& frame,
                                           const PixelRect& rect, const PinholeCamera& camera,
                                           const Parameters& parameters = {},
                                           const std::vector<std::uint8_t>& valid = {}) {
  OrganizedFrameSegmenter segmenter;
  segmenter.setParameters(parameters);
  return segmenter.segment(frame, rect, camera, valid);
}

template <typename PointT>
const OrganizedFrameResult& OrganizedFrameSegmenter::segment(
    const pcl::PointCloud<PointT>& frame, const PixelRect& rect, const PinholeCamera& camera,
    const std::vector<std::uint8_t>& valid) {
  BoxPrompt box;
  box.camera = camera;
  box.rect = rect;
  return segment(frame, box, valid);
}

template <typename PointT>
const OrganizedFrameResult& OrganizedFrameSegmenter::segment(
    const pcl::PointCloud<PointT>& frame, const BoxPrompt& box,
    const std::vector<std::uint8_t>& valid) {
  return segment(viewOf(frame), box, valid);
}

template <typename PointT>
OrganizedFrameSegmenter::FrameView OrganizedFrameSegmenter::viewOf(
    const pcl::PointCloud<PointT>& frame) {
  FrameView view;
  view.width = static_cast<int>(frame.width);
  view.height = frame.isOrganized() ? static_cast<int>(frame.height) : 0;
  view.stride = sizeof(PointT);
  if (!frame.empty()) {
    view.xyz = reinterpret_cast<const std::uint8_t*>(&frame[0].x);
    if constexpr (pcl::traits::has_color_v<PointT>)
      view.bgr = reinterpret_cast<const std::uint8_t*>(&frame[0].b);
  }
  return view;
}

}  // namespace grabcut3d
