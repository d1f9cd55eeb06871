#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/data_term.h"
#include "grabcut3d/algorithm/edge_weights.h"
#include "grabcut3d/algorithm/node_mask.h"
#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// A corrective click after the box: a pixel of a camera (the same pinhole model as the boxes')
/// on the object (object = true) or on the background. The face hit first by the ray through the
/// pixel, and the faces within a small geodesic disc around it, become hard constraints:
/// label 1 for an object click, label 0 for a background click.
struct Click {
  PinholeCamera camera;
  Eigen::Vector2d pixel{0.0, 0.0};
  bool object = true;
};

/// Throws grabcut3d::Error naming the click (by index) and the field that is invalid: the camera
/// (as validateBoxPrompt checks it) or a pixel that is not finite or lies outside the image
/// [0, width] x [0, height].
void validateClick(const Click& click, std::size_t index = 0);

/// A click resolved to a node of a SurfaceGraph (a face of a mesh's face graph).
struct ClickSeed {
  std::int32_t node = 0;
  bool object = true;
};

/// Label constraints per node, from clicks (Constraint::Free where no disc reaches).
/// Each seed's geodesic disc of `radius` (over the `crossable` links) takes the seed's label, in
/// order (a later click's disc overrides an earlier one's); then every clicked node itself takes
/// its click's label (the later of two clicks on one node wins), so a clicked node always has its
/// own label. Throws Error naming the seed when its node is out of range.
NodeConstraints clickConstraints(const SurfaceGraph& graph, const std::vector<ClickSeed>& seeds,
                                 double radius, const std::vector<std::uint8_t>& crossable = {});

/// The corrective clicks as the refinement uses them (a stage of GrabCutSolver::segment): each
/// seed's geodesic disc of Parameters::Clicks::radius_links median link lengths takes the
/// seed's label (clickConstraints; discs do not cross links of D above disc_max_distance).
/// The discs of object clicks join F, those of background clicks leave it; in every iteration
/// the constrained nodes are tied to their terminal, and after the filters they get their label.
class ClickConstraints {
 public:
  ClickConstraints() = default;  ///< no clicks: every node free
  ClickConstraints(const SurfaceGraph& graph, const EdgeWeights& weights,
                   const std::vector<ClickSeed>& seeds, double link_length,
                   const Parameters::Clicks& parameters);

  bool empty() const { return per_node_.empty(); }
  const NodeConstraints& perNode() const { return per_node_; }
  /// The object-clicked nodes themselves, whose parts the filters keep.
  const std::vector<std::int32_t>& objectNodes() const { return object_nodes_; }
  /// `mask` with the constrained nodes set to their label.
  NodeMask constrain(NodeMask mask) const;
  /// `mask` with the object discs added (the background discs left as they are).
  NodeMask withObjectDiscs(NodeMask mask) const;
  /// Gives each constrained node its label: the cut gives them theirs (infinite capacities) and
  /// the filter keeps the clicked nodes' parts, but a disc node in a part the filter dropped
  /// gets it here.
  void apply(NodeMask& labels) const;
  /// Background clicks as evidence (Parameters::Clicks::background_reach): a node of F at
  /// shortest path c (link lengths D, through F and the background discs) from a
  /// background-clicked disc costs exp(-c / (reach <g>)) to call object (DataTerm::object_cost).
  void addBackgroundEvidence(const SurfaceGraph& graph, const EdgeWeights& weights,
                             const NodeMask& foreground, DataTerm& data) const;

 private:
  NodeConstraints per_node_;
  std::vector<std::int32_t> object_nodes_;
  double background_reach_ = 0.0;
};

}  // namespace grabcut3d
