#include "grabcut3d/mesh/grabcut3d_mesh.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <vtkPolyData.h>

#include "grabcut3d/algorithm/component_filter.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/geodesic.h"
#include "grabcut3d/algorithm/stopwatch.h"
#include "grabcut3d/mesh/box_region.h"
#include "grabcut3d/mesh/mesh_colours.h"
#include "grabcut3d/mesh/mesh_conversion.h"
#include "grabcut3d/mesh/mesh_view.h"
#include "grabcut3d/mesh/picking.h"

namespace grabcut3d {

namespace {

bool sameCamera(const PinholeCamera& p, const PinholeCamera& q) {
  return p.width == q.width && p.height == q.height && p.fx == q.fx && p.fy == q.fy &&
         p.cx == q.cx && p.cy == q.cy && p.world_to_camera == q.world_to_camera;
}

bool sameBoxes(const std::vector<BoxPrompt>& a, const std::vector<BoxPrompt>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const PixelRect &r = a[k].rect, &s = b[k].rect;
    if (!sameCamera(a[k].camera, b[k].camera) || r.u_min != s.u_min || r.v_min != s.v_min ||
        r.u_max != s.u_max || r.v_max != s.v_max || a[k].depth != b[k].depth)
      return false;
  }
  return true;
}

std::vector<std::int32_t> sortedUnion(const std::vector<std::int32_t>& a,
                                      const std::vector<std::int32_t>& b) {
  std::vector<std::int32_t> out;
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

}  // namespace

GrabCut3DMesh::GrabCut3DMesh() = default;
GrabCut3DMesh::~GrabCut3DMesh() = default;

void GrabCut3DMesh::setInputMesh(const pcl::PolygonMesh::ConstPtr& mesh) {
  mesh_ = mesh;
  polydata_ = nullptr;
  user_view_.reset();
  view_.reset();
  vertex_scan_ = {};
  vertex_colours_.reset();
  graph_.reset();
  graph_from_user_ = false;
  input_timings_.clear();
  region_cache_ = {};
  picked_.clear();
  clicked_faces_.clear();
}

void GrabCut3DMesh::setInputPolyData(const vtkSmartPointer<vtkPolyData>& polydata) {
  setInputMesh(nullptr);
  polydata_ = polydata;
}

void GrabCut3DMesh::setInputView(const MeshView& view) {
  setInputMesh(nullptr);
  user_view_ = view;
}

bool GrabCut3DMesh::hasMeshInput() const {
  return mesh_ || polydata_ || user_view_;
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
  MeshView view = mesh_        ? viewOfPolygonMesh(*mesh_)
                  : user_view_ ? *user_view_
                               : viewOfPolyData(polydata_);
  if (view.num_faces == 0) throw Error("GrabCut3DMesh: the input mesh has no faces");
  vertex_scan_ = scanVertices(view);
  view_ = std::move(view);
  input_timings_.emplace_back("ingestion", watch.lap());
}

std::shared_ptr<const SurfaceGraph> GrabCut3DMesh::getGraph() {
  if (graph_) return graph_;
  if (!hasMeshInput()) throw Error("GrabCut3DMesh: no input; call setInputMesh first");
  prepareInput();
  Stopwatch watch;
  announce("adjacency");
  // The whole graph needs the whole mesh as flat arrays: one copy, counted with the adjacency.
  const MeshArrays arrays = toMeshArrays(*view_);
  // A non-finite vertex fails even when no face uses it, after any bad face, as in the box
  // region path (faceCentroids checks in that order).
  if (vertex_scan_.first_non_finite >= 0) faceCentroids(arrays);
  SurfaceGraph graph = buildFaceGraph(arrays, &topology_, cancel_);
  input_timings_.emplace_back("adjacency", watch.lap());
  // Kept with the graph: a later prompt may turn the colour term on.
  graph.colours = faceColours(*view_, vertexColours());
  if (!graph.colours.empty()) input_timings_.emplace_back("colours", watch.lap());
  graph_ = std::make_shared<const SurfaceGraph>(std::move(graph));
  return graph_;
}

const std::vector<Eigen::Vector3f>& GrabCut3DMesh::vertexColours() {
  if (!vertex_colours_) {
    vertex_colours_ = mesh_       ? grabcut3d::vertexColours(mesh_->cloud)
                      : polydata_ ? grabcut3d::vertexColours(polydata_.Get())
                                  : std::vector<Eigen::Vector3f>();
  }
  return *vertex_colours_;
}

void GrabCut3DMesh::initCompute() {
  if (!graph_ && !hasMeshInput()) {
    throw Error("GrabCut3DMesh: no input; call setInputMesh first");
  }
  if (boxes_.empty()) throw Error("GrabCut3DMesh: no boxes; call setBoxes with at least one box");
  for (std::size_t b = 0; b < boxes_.size(); ++b) validateBoxPrompt(boxes_[b], b);
  for (std::size_t c = 0; c < clicks_.size(); ++c) validateClick(clicks_[c], c);
  validateParameters(parameters_);
  if (!clicks_.empty() && graph_from_user_) {
    throw Error(
        "GrabCut3DMesh: clicks need a mesh input (setInputMesh or setInputPolyData): a "
        "graph has no faces for the click's ray to hit");
  }
  if (!graph_from_user_) prepareInput();
}

void GrabCut3DMesh::pickClicks() {
  // The clicks picked last time keep their faces (one pass over the mesh per new click).
  const std::vector<std::int64_t> previous = std::move(clicked_faces_);
  const std::vector<Click> picked = std::move(picked_);
  clicked_faces_.clear();
  picked_.clear();  // until every click is picked (a click that hits nothing throws)
  for (std::size_t c = 0; c < clicks_.size(); ++c) {
    const bool known = c < previous.size() && c < picked.size() &&
                       sameCamera(picked[c].camera, clicks_[c].camera) &&
                       picked[c].pixel == clicks_[c].pixel;
    const std::int64_t face = known ? previous[c] : pickFace(*view_, clicks_[c]);
    if (face < 0) {
      throw Error("click " + std::to_string(c) + ": the ray through pixel (" +
                  std::to_string(clicks_[c].pixel.x()) + ", " +
                  std::to_string(clicks_[c].pixel.y()) + ") hits no face of the mesh");
    }
    clicked_faces_.push_back(face);
  }
  picked_ = clicks_;
}

void GrabCut3DMesh::run() {
  initCompute();
  Stopwatch watch;
  pickClicks();
  const double pick_seconds = watch.lap();
  const bool whole_graph = graph_from_user_ || !restrict_to_box_region_ ||
                           !std::isinf(parameters_.energy.hard_background_cost);
  if (whole_graph) {
    graph_reused_ = graph_ != nullptr;
    GrabCutSolver solver(getGraph(), parameters_);
    solver.setStageListener(listener_);
    solver.setCancelToken(cancel_);
    std::vector<ClickSeed> seeds;
    for (std::size_t c = 0; c < clicks_.size(); ++c)
      seeds.push_back({static_cast<std::int32_t>(clicked_faces_[c]), clicks_[c].object});
    result_ = solver.segment(Prompt::ofBoxes(boxes_, seeds));
  } else {
    runOnBoxRegion();
  }
  // The input's one-off costs are reported with the first result after it was set.
  if (!clicks_.empty()) result_.timings.insert(result_.timings.begin(), {"pick", pick_seconds});
  result_.timings.insert(result_.timings.begin(), input_timings_.begin(), input_timings_.end());
  input_timings_.clear();
}

void GrabCut3DMesh::runOnBoxRegion() {
  Stopwatch watch;
  StageTimings region_timings;
  RegionCache& cache = region_cache_;
  // The region's graph, with the faces' colours when the colour term wants them.
  const bool with_colours = parameters_.colour.weight > 0.0;
  auto build_graph = [&](const BoxRegion& region) {
    SurfaceGraph graph = buildFaceGraph(region.mesh, &topology_, cancel_);
    if (with_colours) graph.colours = faceColours(*view_, vertexColours(), region.faces);
    return std::make_shared<const SurfaceGraph>(std::move(graph));
  };
  graph_reused_ =
      cache.valid && sameBoxes(cache.boxes, boxes_) && cache.with_colours == with_colours;
  if (!graph_reused_) {
    cache = {};
    announce("region");
    cache.region = findBoxRegion(*view_, vertex_scan_, boxes_, &region_timings);
    watch.lap();
    announce("adjacency");
    cache.graph = build_graph(cache.region);
    cache.with_colours = with_colours;
    region_timings.emplace_back("adjacency", watch.lap());
    for (std::size_t k = 0; k < cache.region.faces.size(); ++k)
      if (cache.region.foreground[k]) cache.frustum_faces.push_back(cache.region.faces[k]);
    cache.covered = cache.region.foreground;
    cache.link_length = medianLinkLength(*cache.graph, cache.region.foreground);
    cache.boxes = boxes_;
    cache.valid = true;
  }
  // Every face a click's disc reaches must be in the region with its one-ring. A disc grown on
  // the region's graph that stays within the covered faces (F and the extra ones) is the whole
  // graph's disc (a path leaving them would first meet a face of the one-ring); otherwise the
  // faces within the radius (facesNear; a hair wider, for rounding) and the face itself join.
  if (!clicks_.empty()) {
    const double radius = parameters_.clicks.radius_links * cache.link_length;
    std::vector<std::int32_t> needed;
    for (std::int64_t face : clicked_faces_) {
      const auto& faces = cache.region.faces;
      const auto at = std::lower_bound(faces.begin(), faces.end(), face);
      if (at != faces.end() && *at == face && cache.covered[at - faces.begin()]) {
        bool inside = true;
        for (std::int32_t k :
             geodesicDisc(*cache.graph, static_cast<std::int32_t>(at - faces.begin()), radius))
          inside = inside && cache.covered[k];
        if (inside) continue;
      }
      std::vector<std::int32_t> near =
          facesNear(*view_, faceCentroid(*view_, face), radius * (1.0 + 1e-6) + 1e-12);
      near.push_back(static_cast<std::int32_t>(face));
      std::sort(near.begin(), near.end());
      near.erase(std::unique(near.begin(), near.end()), near.end());
      needed = sortedUnion(needed, near);
    }
    std::vector<std::int32_t> missing;
    const std::vector<std::int32_t> covered = sortedUnion(cache.frustum_faces, cache.extra_faces);
    std::set_difference(needed.begin(), needed.end(), covered.begin(), covered.end(),
                        std::back_inserter(missing));
    if (!missing.empty()) {
      watch.lap();
      BoxRegion region = boxRegion(*view_, sortedUnion(covered, missing));
      // boxRegion marks every face it was given as foreground: F is the frustum's alone.
      std::vector<std::uint8_t> region_covered = region.foreground;
      for (std::size_t k = 0; k < region.faces.size(); ++k)
        region.foreground[k] = std::binary_search(cache.frustum_faces.begin(),
                                                  cache.frustum_faces.end(), region.faces[k]);
      region_timings.emplace_back("region", watch.lap());
      // Built before the cache changes: a cancelled build leaves the cache as it was.
      std::shared_ptr<const SurfaceGraph> graph = build_graph(region);
      region_timings.emplace_back("adjacency", watch.lap());
      cache.extra_faces = sortedUnion(cache.extra_faces, missing);
      cache.region = std::move(region);
      cache.covered = std::move(region_covered);
      cache.graph = std::move(graph);
      cache.with_colours = with_colours;
      graph_reused_ = false;
    }
  }
  const BoxRegion& region = cache.region;
  std::vector<ClickSeed> seeds;
  for (std::size_t c = 0; c < clicks_.size(); ++c) {
    const auto at = std::lower_bound(region.faces.begin(), region.faces.end(), clicked_faces_[c]);
    seeds.push_back({static_cast<std::int32_t>(at - region.faces.begin()), clicks_[c].object});
  }
  GrabCutSolver solver(cache.graph, parameters_);
  solver.setStageListener(listener_);
  solver.setCancelToken(cancel_);
  result_ = solver.segment(Prompt::ofForeground(region.foreground, boxes_, seeds));
  result_.timings.insert(result_.timings.begin(), region_timings.begin(), region_timings.end());
  watch.lap();
  std::vector<std::uint8_t> labels(static_cast<std::size_t>(view_->num_faces), 0);
  for (std::size_t k = 0; k < region.faces.size(); ++k) labels[region.faces[k]] = result_.labels[k];
  result_.labels = std::move(labels);
  result_.timings.emplace_back("labels", watch.lap());
}

void GrabCut3DMesh::announce(const std::string& stage) const {
  if (listener_) listener_(stage);
  cancel_.throwIfCancelled();  // a stage boundary, as in StageTimer::stage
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
