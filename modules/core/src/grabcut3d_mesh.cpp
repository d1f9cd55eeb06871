#include "grabcut3d/grabcut3d_mesh.h"

#include <cmath>

#include <vtkPolyData.h>

#include "grabcut3d/box_region.h"
#include "grabcut3d/error.h"
#include "grabcut3d/mesh_colours.h"
#include "grabcut3d/mesh_conversion.h"
#include "grabcut3d/mesh_view.h"
#include "grabcut3d/stopwatch.h"

namespace grabcut3d {

GrabCut3DMesh::GrabCut3DMesh() = default;
GrabCut3DMesh::~GrabCut3DMesh() = default;

void GrabCut3DMesh::setInputMesh(const pcl::PolygonMesh::ConstPtr& mesh) {
  mesh_ = mesh;
  polydata_ = nullptr;
  view_.reset();
  vertex_scan_ = {};
  vertex_colours_.reset();
  graph_.reset();
  graph_from_user_ = false;
  input_timings_.clear();
}

void GrabCut3DMesh::setInputPolyData(const vtkSmartPointer<vtkPolyData>& polydata) {
  setInputMesh(nullptr);
  polydata_ = polydata;
}

void GrabCut3DMesh::setInputGraph(const std::shared_ptr<const SurfaceGraph>& graph) {
  setInputMesh(nullptr);
  graph_ = graph;
  graph_from_user_ = true;
  topology_ = {};
}

void GrabCut3DMesh::prepareInput() {
  if (view_) return;
  Stopwatch watch;
  MeshView view = mesh_ ? viewOfPolygonMesh(*mesh_) : viewOfPolyData(polydata_);
  if (view.num_faces == 0) throw Error("GrabCut3DMesh: the input mesh has no faces");
  vertex_scan_ = scanVertices(view);
  view_ = std::move(view);
  input_timings_.emplace_back("ingestion", watch.lap());
}

std::shared_ptr<const SurfaceGraph> GrabCut3DMesh::getGraph() {
  if (graph_) return graph_;
  if (!mesh_ && !polydata_) throw Error("GrabCut3DMesh: no input; call setInputMesh first");
  prepareInput();
  Stopwatch watch;
  // The whole graph needs the whole mesh as flat arrays: one copy, counted with the adjacency.
  const MeshArrays arrays = toMeshArrays(*view_);
  // A non-finite vertex fails even when no face uses it, after any bad face, as in the box
  // region path (faceCentroids checks in that order).
  if (vertex_scan_.first_non_finite >= 0) faceCentroids(arrays);
  SurfaceGraph graph = buildFaceGraph(arrays, &topology_);
  input_timings_.emplace_back("adjacency", watch.lap());
  // Kept with the graph: a later prompt may turn the colour term on.
  graph.colours = faceColours(*view_, vertexColours());
  if (!graph.colours.empty()) input_timings_.emplace_back("colours", watch.lap());
  graph_ = std::make_shared<const SurfaceGraph>(std::move(graph));
  return graph_;
}

const std::vector<Eigen::Vector3f>& GrabCut3DMesh::vertexColours() {
  if (!vertex_colours_) {
    vertex_colours_ =
        mesh_ ? grabcut3d::vertexColours(mesh_->cloud) : grabcut3d::vertexColours(polydata_.Get());
  }
  return *vertex_colours_;
}

void GrabCut3DMesh::initCompute() {
  if (!graph_ && !mesh_ && !polydata_) {
    throw Error("GrabCut3DMesh: no input; call setInputMesh first");
  }
  if (boxes_.empty()) throw Error("GrabCut3DMesh: no boxes; call setBoxes with at least one box");
  for (std::size_t b = 0; b < boxes_.size(); ++b) validateBoxPrompt(boxes_[b], b);
  validateParameters(parameters_);
  if (!graph_from_user_) prepareInput();
}

void GrabCut3DMesh::run() {
  initCompute();
  const bool whole_graph =
      graph_from_user_ || !restrict_to_box_region_ || !std::isinf(parameters_.hard_background_cost);
  if (whole_graph) {
    GrabCutSolver solver(getGraph(), parameters_);
    result_ = solver.segment(boxes_);
  } else {
    runOnBoxRegion();
  }
  // The input's one-off costs are reported with the first result after it was set.
  result_.timings.insert(result_.timings.begin(), input_timings_.begin(), input_timings_.end());
  input_timings_.clear();
}

void GrabCut3DMesh::runOnBoxRegion() {
  Stopwatch watch;
  StageTimings region_timings;
  const BoxRegion region = findBoxRegion(*view_, vertex_scan_, boxes_, &region_timings);
  watch.lap();
  SurfaceGraph region_graph = buildFaceGraph(region.mesh, &topology_);
  region_timings.emplace_back("adjacency", watch.lap());
  if (parameters_.colour_weight > 0.0) {
    region_graph.colours = faceColours(*view_, vertexColours(), region.faces);
    region_timings.emplace_back("colours", watch.lap());
  }
  auto graph = std::make_shared<const SurfaceGraph>(std::move(region_graph));
  result_ = GrabCutSolver(graph, parameters_).segment(region.foreground, boxes_);
  result_.timings.insert(result_.timings.begin(), region_timings.begin(), region_timings.end());
  watch.lap();
  std::vector<std::uint8_t> labels(static_cast<std::size_t>(view_->num_faces), 0);
  for (std::size_t k = 0; k < region.faces.size(); ++k) labels[region.faces[k]] = result_.labels[k];
  result_.labels = std::move(labels);
  result_.timings.emplace_back("labels", watch.lap());
}

void GrabCut3DMesh::segment(pcl::PointIndices& object_faces) {
  run();
  Stopwatch watch;
  object_faces.indices.clear();
  for (std::size_t f = 0; f < result_.labels.size(); ++f) {
    if (result_.labels[f]) object_faces.indices.push_back(static_cast<int>(f));
  }
  if (mesh_) object_faces.header = mesh_->header;
  result_.timings.emplace_back("output", watch.lap());
}

void GrabCut3DMesh::segment(pcl::PolygonMesh& object) {
  if (!mesh_) throw Error("GrabCut3DMesh: segment(PolygonMesh&) needs a PCL mesh input");
  run();
  Stopwatch watch;
  object = extractFaces(*mesh_, result_.labels);
  result_.timings.emplace_back("output", watch.lap());
}

}  // namespace grabcut3d
