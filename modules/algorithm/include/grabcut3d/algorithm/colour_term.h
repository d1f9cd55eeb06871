#pragma once

#include <cstdint>
#include <vector>

#include "grabcut3d/algorithm/node_mask.h"
#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// The colour term of the refinement, in the spirit of 2D GrabCut (Rother et al. 2004): at
/// each refinement a Gaussian mixture (colour_model.h, Parameters::Colour::components) is fitted
/// to the colours of the current object F and one to the colours of the rest, and each node of
/// F pays, on top of the geometric data term,
///   label 1 (object):  colour_weight * (1 - P(c)),   label 0 (rest):  colour_weight * P(c),
/// with P(c) = p_obj(c) / (p_obj(c) + p_rest(c)) = 1 / (1 + exp(L_obj - L_rest)) and
/// L = -log p the models' negative log-likelihoods (equal priors). Normalised this way the
/// term lies in [0, 1] like the geometric U = 1 - exp(-G / sigma_u), so the weight reads
/// directly against it; a colour both models explain equally costs 1/2 either way, which does
/// not move the cut, and a far outlier of both models cannot outweigh the geometry by more
/// than the weight.
///
/// The rest's samples: the nodes of `rest_samples` that are not in F. The solver passes the
/// initial foreground and its one-ring (the hard-background nodes that share a link with it):
/// in the box-region path (GrabCut3DMesh) the graph holds only those nodes, and the whole-mesh
/// path restricts itself to the same set, so that both paths keep giving the same labels. At
/// the first refinement the rest is the ring alone, the surroundings just outside the box (as
/// 2D GrabCut's background starts as the pixels outside the rectangle); the faces that later
/// leave F join it. With the component filter, a part's weight adds the colour's case for the
/// object, max(excess, 0), to the geometric cost of calling it background.
struct ColourTerm {
  std::vector<double> object_cost;      ///< per node: the cost of label 1 (0 outside F)
  std::vector<double> background_cost;  ///< per node: the cost of label 0 (0 outside F)

  bool active() const { return !object_cost.empty(); }
  /// The cost of label 0 minus that of label 1 (0 when inactive): the colour's case for the
  /// object at `node`.
  double excess(std::int32_t node) const {
    return active() ? background_cost[node] - object_cost[node] : 0.0;
  }
};

/// The term for the current foreground F (one flag per node). Inactive (empty) when
/// colour_weight is 0, the graph has no colours, or F or the rest has no sample. Throws
/// grabcut3d::Error when the masks or the colours do not match the graph.
ColourTerm computeColourTerm(const SurfaceGraph& graph, const NodeMask& foreground,
                             const NodeMask& rest_samples, const Parameters& parameters);

/// The nodes whose colours may stand for the rest: `box_foreground` and every node that
/// shares a link with it (one flag per node).
std::vector<std::uint8_t> colourSampleRegion(const SurfaceGraph& graph,
                                             const NodeMask& box_foreground);

}  // namespace grabcut3d
