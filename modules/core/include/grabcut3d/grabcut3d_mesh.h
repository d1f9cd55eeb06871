#pragma once

#include <memory>
#include <vector>

#include <pcl/PointIndices.h>
#include <pcl/PolygonMesh.h>
#include <vtkSmartPointer.h>

#include "grabcut3d/box_prompt.h"
#include "grabcut3d/mesh_graph.h"
#include "grabcut3d/parameters.h"
#include "grabcut3d/segmentation.h"
#include "grabcut3d/surface_graph.h"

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
/// The face graph is built once per input and kept, so calling setBoxes() and segment() again
/// (a second box, a new view) costs only the cut. Errors (no input, no boxes, bad parameters,
/// a malformed mesh) throw grabcut3d::Error with a message naming the problem.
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
  /// Any prebuilt surface graph (a mesh's face graph, or a point cloud's neighbour graph):
  /// every later stage reads only this.
  void setInputGraph(const std::shared_ptr<const SurfaceGraph>& graph);

  /// One or more boxes; the foreground starts as the intersection of their frusta.
  void setBoxes(const std::vector<BoxPrompt>& boxes) { boxes_ = boxes; }
  const std::vector<BoxPrompt>& getBoxes() const { return boxes_; }

  void setParameters(const Parameters& parameters) { parameters_ = parameters; }
  const Parameters& getParameters() const { return parameters_; }

  /// Runs the segmentation; `object_faces` gets the indices of the object's faces.
  void segment(pcl::PointIndices& object_faces);
  /// Runs the segmentation; `object` gets the object's faces and the vertices they use (with
  /// every vertex field of the input). Needs a PCL mesh input.
  void segment(pcl::PolygonMesh& object);

  /// The record of the last segment(): per-face labels, iterations, energy, stage timings.
  const SegmentationResult& getResult() const { return result_; }
  /// What the graph builder found in the mesh (boundary and non-manifold edges, flips).
  const MeshTopologyReport& getTopologyReport() const { return topology_; }
  /// The face graph (built on first use).
  std::shared_ptr<const SurfaceGraph> getGraph();

 protected:
  /// Checks inputs and parameters and builds the graph when needed; throws Error.
  void initCompute();

 private:
  void run();

  pcl::PolygonMesh::ConstPtr mesh_;
  vtkSmartPointer<vtkPolyData> polydata_;
  std::shared_ptr<const SurfaceGraph> graph_;
  std::vector<BoxPrompt> boxes_;
  Parameters parameters_;
  MeshTopologyReport topology_;
  StageTimings graph_timings_;  // ingestion and adjacency, reported with the first result
  SegmentationResult result_;
};

}  // namespace grabcut3d
