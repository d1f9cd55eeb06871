#include "grabcut3d/grabcut3d_mesh.h"

#include <chrono>

#include <vtkPolyData.h>

#include "grabcut3d/error.h"
#include "grabcut3d/mesh_conversion.h"

namespace grabcut3d {

namespace {
double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

GrabCut3DMesh::GrabCut3DMesh() = default;
GrabCut3DMesh::~GrabCut3DMesh() = default;

void GrabCut3DMesh::setInputMesh(const pcl::PolygonMesh::ConstPtr& mesh) {
  mesh_ = mesh;
  polydata_ = nullptr;
  graph_.reset();
}

void GrabCut3DMesh::setInputPolyData(const vtkSmartPointer<vtkPolyData>& polydata) {
  polydata_ = polydata;
  mesh_.reset();
  graph_.reset();
}

void GrabCut3DMesh::setInputGraph(const std::shared_ptr<const SurfaceGraph>& graph) {
  graph_ = graph;
  mesh_.reset();
  polydata_ = nullptr;
  topology_ = {};
  graph_timings_.clear();
}

std::shared_ptr<const SurfaceGraph> GrabCut3DMesh::getGraph() {
  if (graph_) return graph_;
  if (!mesh_ && !polydata_) throw Error("GrabCut3DMesh: no input; call setInputMesh first");
  auto start = std::chrono::steady_clock::now();
  const MeshArrays arrays =
      mesh_ ? meshArraysFromPolygonMesh(*mesh_) : meshArraysFromPolyData(polydata_);
  if (arrays.numFaces() == 0) throw Error("GrabCut3DMesh: the input mesh has no faces");
  graph_timings_ = {{"ingestion", secondsSince(start)}};
  start = std::chrono::steady_clock::now();
  graph_ = std::make_shared<const SurfaceGraph>(buildFaceGraph(arrays, &topology_));
  graph_timings_.emplace_back("adjacency", secondsSince(start));
  return graph_;
}

void GrabCut3DMesh::initCompute() {
  if (!graph_ && !mesh_ && !polydata_) {
    throw Error("GrabCut3DMesh: no input; call setInputMesh first");
  }
  if (boxes_.empty()) throw Error("GrabCut3DMesh: no boxes; call setBoxes with at least one box");
  for (std::size_t b = 0; b < boxes_.size(); ++b) validateBoxPrompt(boxes_[b], b);
  validateParameters(parameters_);
  getGraph();
}

void GrabCut3DMesh::run() {
  initCompute();
  GrabCutSolver solver(graph_, parameters_);
  result_ = solver.segment(boxes_);
  // The graph's cost is paid once per input: report it with the first result only.
  result_.timings.insert(result_.timings.begin(), graph_timings_.begin(), graph_timings_.end());
  graph_timings_.clear();
}

void GrabCut3DMesh::segment(pcl::PointIndices& object_faces) {
  run();
  const auto start = std::chrono::steady_clock::now();
  object_faces.indices.clear();
  for (std::size_t f = 0; f < result_.labels.size(); ++f) {
    if (result_.labels[f]) object_faces.indices.push_back(static_cast<int>(f));
  }
  if (mesh_) object_faces.header = mesh_->header;
  result_.timings.emplace_back("output", secondsSince(start));
}

void GrabCut3DMesh::segment(pcl::PolygonMesh& object) {
  if (!mesh_) throw Error("GrabCut3DMesh: segment(PolygonMesh&) needs a PCL mesh input");
  run();
  const auto start = std::chrono::steady_clock::now();
  object = extractFaces(*mesh_, result_.labels);
  result_.timings.emplace_back("output", secondsSince(start));
}

}  // namespace grabcut3d
