#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <pcl/PointIndices.h>
#include <pcl/PolygonMesh.h>
#include <vtkSmartPointer.h>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/cancel_token.h"
#include "grabcut3d/algorithm/click_prompt.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/algorithm/segmentation.h"
#include "grabcut3d/algorithm/surface_graph.h"
#include "grabcut3d/mesh/box_region.h"
#include "grabcut3d/mesh/mesh_view.h"

class vtkPolyData;

namespace grabcut3d {

/// 3D GrabCut (Meyer and Do) in the manner of PCL's segmentation classes: give it a mesh and
/// one or more boxes, call segment(), get the object's faces.
///
///   auto grabcut = std::make_shared<grabcut3d::GrabCut3DMesh>();
///   grabcut->setInputMesh(mesh);          // pcl::PolygonMesh::ConstPtr
///   grabcut->setBoxes({box});             // grabcut3d::BoxPrompt, OpenCV camera convention
///   pcl::PointIndices object_faces;
///   grabcut->segment(object_faces);       // indices into mesh->polygons
///
/// Colour: when the input has vertex colours (a PCL mesh's rgb / rgba field, VTK's unsigned
/// char point scalars), each face gets the mean of its vertices' colours, and
/// Parameters::Colour::weight > 0 turns the colour term on (colour_term.h).
///
/// Only the faces inside the boxes' frusta and the faces sharing an edge with them take part
/// (the rest is hard background), so the cost follows the box, not the scene: the mesh is read
/// in place (mesh_view.h; the input must stay unchanged while it is set), and each segment()
/// finds the box region (box_region.h) and builds the graph of that region only.
/// The labels are those of the whole-mesh graph (setRestrictToBoxRegion(false)); see
/// the README ("Only the box region is computed") for why, and for the one exception (orientation
/// repair of inconsistently wound meshes is decided within the region). Errors (no input, no boxes,
/// bad parameters, a malformed mesh) throw grabcut3d::Error with a message naming the problem.
class GrabCut3DMesh {
 public:
  using Ptr = std::shared_ptr<GrabCut3DMesh>;
  using ConstPtr = std::shared_ptr<const GrabCut3DMesh>;

  GrabCut3DMesh();
  virtual ~GrabCut3DMesh();

  /// The scene as a PCL mesh: one graph node per polygon (any polygon size).
  void setInputMesh(const pcl::PolygonMesh::ConstPtr& mesh);
  pcl::PolygonMesh::ConstPtr getInputMesh() const { return mesh_; }
  /// The scene as VTK polydata (its Polys are the faces).
  void setInputPolyData(const vtkSmartPointer<vtkPolyData>& polydata);
  /// The scene as a view of arrays the caller owns (mesh_view.h: numpy arrays, MeshArrays),
  /// read in place; they must outlive this object, or the next setInput*, unchanged. Such an
  /// input has no colours, and segment(pcl::PolygonMesh&) needs a PCL mesh instead.
  void setInputView(const MeshView& view);
  /// Any prebuilt surface graph (a mesh's face graph, or a point cloud's neighbour graph):
  /// every later stage reads only this.
  void setInputGraph(const std::shared_ptr<const SurfaceGraph>& graph);

  /// One or more boxes; the foreground starts as the intersection of their frusta.
  void setBoxes(const std::vector<BoxPrompt>& boxes) { boxes_ = boxes; }
  const std::vector<BoxPrompt>& getBoxes() const { return boxes_; }

  /// Corrective clicks after the boxes (click_prompt.h): each picks the face its pixel's ray
  /// hits first, and that face with its geodesic disc (Parameters::Clicks::radius_links) takes the
  /// click's label in the next segment() (GrabCutSolver::segment with clicks). A click whose ray
  /// hits no face makes segment() throw Error naming the click ("click 2: ..."). Clicks need a
  /// mesh input (setInputMesh, setInputPolyData, setInputView): a user's graph has no faces to
  /// pick.
  ///
  /// The graph is kept between segment() calls: with the boxes unchanged, adding a click reuses
  /// the box region's graph (or the whole graph) and only runs the cut again. A click whose disc
  /// reaches beyond F (an object click outside every frustum, say) still gets its label: the
  /// faces within the disc's radius of it (facesNear) join the region with their one-ring, so
  /// the region's graph is rebuilt once for it; those faces stay outside F but for the disc,
  /// which joins F (object) or stays fixed background. The labels are those of the whole graph.
  void setClicks(const std::vector<Click>& clicks) { clicks_ = clicks; }
  const std::vector<Click>& getClicks() const { return clicks_; }
  /// The face each click hit in the last segment(), in click order.
  const std::vector<std::int64_t>& getClickedFaces() const { return clicked_faces_; }
  /// true when the last segment() reused the graph the one before it built.
  bool getGraphReused() const { return graph_reused_; }

  void setParameters(const Parameters& parameters) { parameters_ = parameters; }
  const Parameters& getParameters() const { return parameters_; }

  /// true (default): build the graph of the box region for each segmentation; false: build the
  /// whole mesh's graph once and keep it. A finite hard_background_cost always uses the whole
  /// graph, since then every face can change label.
  void setRestrictToBoxRegion(bool restrict) { restrict_to_box_region_ = restrict; }
  bool getRestrictToBoxRegion() const { return restrict_to_box_region_; }

  /// Hears each stage of segment() as it starts ("region", "adjacency", then the solver's:
  /// the names of getResult().timings), e.g. to show progress on a big box.
  void setStageListener(StageListener listener) { listener_ = std::move(listener); }

  /// Lets another thread stop segment() (cancel_token.h): the token is checked as each stage
  /// starts and polled inside the long ones (the data term's search, max-flow), and a set token
  /// makes segment() throw Cancelled. The object stays usable: the graph it keeps is only ever
  /// replaced whole, getResult() keeps the last finished result, and the next segment() (with a
  /// fresh token) gives the labels it would have given had the cancelled call never run.
  void setCancelToken(CancelToken token) { cancel_ = std::move(token); }

  /// Runs the segmentation; `object_faces` gets the indices of the object's faces.
  void segment(pcl::PointIndices& object_faces);
  /// Runs the segmentation; `object` gets the object's faces and the vertices they use (with
  /// every vertex field of the input). Needs a PCL mesh input.
  void segment(pcl::PolygonMesh& object);

  /// The record of the last segment(): per-face labels, iterations, energy, stage timings.
  const SegmentationResult& getResult() const { return result_; }
  /// What the graph builder found in the last graph it built (the box region's, or the whole
  /// mesh's): boundary and non-manifold edges, flipped faces, components.
  const MeshTopologyReport& getTopologyReport() const { return topology_; }
  /// The whole mesh's face graph (built on first use and kept).
  std::shared_ptr<const SurfaceGraph> getGraph();

 protected:
  /// Checks inputs and parameters and builds the graph when needed; throws Error.
  void initCompute();

 private:
  void run();
  void runOnBoxRegion();
  void prepareInput();
  /// The input's per-vertex colours (mesh_colours.h; empty without colour), read once.
  const std::vector<Eigen::Vector3f>& vertexColours();
  void pickClicks();
  void announce(const std::string& stage) const;

  // The last box region and its graph, kept while the boxes stay the same.
  struct RegionCache {
    bool valid = false;
    std::vector<BoxPrompt> boxes;
    std::vector<std::int32_t> frustum_faces;  // F, increasing
    std::vector<std::int32_t> extra_faces;    // faces around clicks beyond F, increasing
    BoxRegion region;                         // of F and the extra faces; foreground = F
    std::vector<std::uint8_t> covered;        // per region face: in F or the extra faces
    std::shared_ptr<const SurfaceGraph> graph;
    double link_length = 0.0;   // medianLinkLength over F
    bool with_colours = false;  // the graph carries the faces' colours
  };

  bool hasMeshInput() const;  // a PCL, VTK or user's mesh (not a graph)

  pcl::PolygonMesh::ConstPtr mesh_;
  vtkSmartPointer<vtkPolyData> polydata_;
  std::optional<MeshView> user_view_;  // setInputView's
  std::optional<MeshView> view_;       // the mesh input, read in place
  VertexScan vertex_scan_;             // of view_, for the frustum test
  std::optional<std::vector<Eigen::Vector3f>> vertex_colours_;
  std::shared_ptr<const SurfaceGraph> graph_;  // the whole graph, or the user's
  bool graph_from_user_ = false;
  bool restrict_to_box_region_ = true;
  std::vector<BoxPrompt> boxes_;
  std::vector<Click> clicks_;
  std::vector<std::int64_t> clicked_faces_;
  std::vector<Click> picked_;  // the clicks clicked_faces_ was picked for
  bool graph_reused_ = false;
  RegionCache region_cache_;
  Parameters parameters_;
  StageListener listener_;
  CancelToken cancel_;
  MeshTopologyReport topology_;
  StageTimings input_timings_;  // ingestion (and a whole graph), reported with the next result
  SegmentationResult result_;
};

}  // namespace grabcut3d
