#pragma once

#include <cstdint>
#include <limits>

namespace grabcut3d {

/// The parameters of 3D GrabCut (Meyer and Do) and of the ideas beyond the paper, by stage.
/// Defaults are the paper's where it gives them; docs/parameters.md tells how each of ours was
/// chosen and on which data.
struct Parameters {
  /// The energy E = sum U + gamma * sum V of the paper (section 2.2).
  struct Energy {
    double gamma = 150.0;  ///< weight of the smoothness term against the data term
    /// > 0: gamma holds for a box of this many faces, and scales with sqrt(faces in F / this)
    /// (effectiveGamma): data sums over faces, smoothness over boundary links, so a surface
    /// sampled k times finer needs k times gamma for the same cut. 0: gamma everywhere, as in
    /// the paper. 20,000: about the faces of a box around a cup in a scene like the paper's
    /// (362k faces), where its gamma was set (docs/parameters.md).
    double gamma_reference_faces = 20000.0;
    double alpha = 0.25;      ///< D = alpha dDelta/<dDelta> + (1 - alpha) dTheta/<dTheta>
    double mu_convex = 0.1;   ///< dTheta = mu (1 - cos theta) on convex edges
    double mu_concave = 1.0;  ///< and on concave edges (the minima rule)
    double sigma_v = 1.0;     ///< smoothness V = exp(-D / sigma_v)
    double sigma_u = 1.0;     ///< data term 1 - exp(-G / sigma_u), G = g / <g>
    /// sigma_u is multiplied by this where the normal filter ran (1: sigma_u everywhere).
    double filtered_sigma_u_factor = 2.0;
    /// K, the cost of the label 1 outside the boxes; infinity: hard background, outside the
    /// flow network.
    double hard_background_cost = std::numeric_limits<double>::infinity();
  };
  /// Bilateral filtering of the face normals before dTheta (normal_filter.h), on terraced
  /// (depth-camera) surfaces only.
  struct NormalFilter {
    int iterations = 64;  ///< passes over the links; 0: the raw normals, as in the paper
    double sigma = 0.35;  ///< normal difference |n_i - n_j| beyond which normals stay apart
  };
  /// The box-edge prior (box_edge_prior.h): object surface running on past the box without a
  /// crease is dropped after each cut.
  struct BoxEdge {
    double max_distance = 1.5;  ///< the flood crosses links of D at most this; 0: off
    double min_span = 0.6;      ///< refused where the rest spans less of the box's rectangle
  };
  /// The component filter (component_filter.h): one connected part of the object is kept.
  struct ComponentFilter {
    bool enabled = true;               ///< false: the paper's method exactly
    double hole_bridge_links = 32.0;   ///< pieces this close (median links) count as one; 0: off
    double hidden_part_weight = 0.25;  ///< weight of faces the box cameras cannot see (1: alike)
    /// Parts whose gap in a box's view is covered by surface nearer by this (median links) are
    /// one object behind an occluder (occlusion_join.h); 0: off.
    double occlusion_margin_links = 8.0;
    /// and only when the depths where they disappear differ by at most this (median links).
    double occlusion_continuity_links = 32.0;
    /// true: once, on the refinement's final labels; false: after every cut.
    bool after_refinement = false;
  };
  /// The colour term (colour_term.h), where the graph has per-node colours.
  struct Colour {
    double weight = 0.0;  ///< 0: off
    int components = 5;   ///< Gaussians per colour model
  };
  /// Corrective clicks (click_prompt.h).
  struct Clicks {
    double radius_links = 1.0;  ///< disc radius in median link lengths of F; 0: the face alone
    /// A disc crosses no link of D above this; infinity: plain geodesic discs.
    double disc_max_distance = std::numeric_limits<double>::infinity();
    double background_reach = 0.0;  ///< reach of a background click's evidence; 0: none
  };

  /// The box's frustum, the initial F (visibility.h).
  struct Frustum {
    /// F keeps the frustum's nodes at most this times the box's size behind the median depth
    /// of the surface a box's camera sees (withinDepthReach); 0: the whole frustum, as in the
    /// paper. Off by default: it cuts an object deeper than the box is wide, such as one seen
    /// end on behind a nearer one (docs/parameters.md).
    double depth_reach = 0.0;
    /// F drops the frustum's nodes the boxes' cameras cannot see (more than 4 median links
    /// behind the surface around them) that lie more than this times the box's size behind
    /// the median depth of the surface seen (withinHiddenReach): the far side of a model framed
    /// from one side; 0: off, as in the paper (docs/parameters.md).
    double hidden_reach = 1.0;
  };

  /// The box as a constraint on the refinement (refinement_guard.h).
  struct Guard {
    /// An iteration whose object spans less than this times the previous one's is refused; 0: off.
    double collapse_ratio = 0.7;
    /// Final labels spanning less of the box are replaced by the best candidate; 0: off.
    double fallback_span = 0.2;
    /// Spans count only what the box's camera sees of the labels: an object hidden behind the
    /// surface the user framed (the far side of a model) is not what they framed.
    bool visible_span = true;
  };

  /// Which max-flow solver cuts a network: HpfMaxFlow (Hochbaum's pseudoflow) for networks of
  /// at least hpf_from_nodes flow nodes, else IbfsMaxFlow for at least ibfs_from_nodes, else
  /// MaxFlow (Boykov–Kolmogorov); all with the data term's warm start. All give the smallest
  /// minimum cut, so the labels are the same (to rounding on ties); only the time differs. The
  /// default is the bench's measured rule (docs/benchmarks.md, "Max-flow solvers"): on the
  /// 3.0M-node network of the 10M-face scene's huge box HPF solves in about 5 s against IBFS's
  /// 17 s and BK's 27 s (the box end to end: 8 s against 20 s and 29 s); at 1.0M nodes HPF and
  /// BK tie, and below BK with the warm start is as fast or faster (IBFS is ahead of it only on a
  /// 20k-node box, by 0.1 ms), so IBFS is off by default.
  struct MaxFlowSolver {
    int hpf_from_nodes = 1500000;      ///< 0: always HPF; above any network: never
    int ibfs_from_nodes = 2147483647;  ///< below hpf_from_nodes; 0: always IBFS there
  };

  Energy energy;
  Frustum frustum;
  NormalFilter normal_filter;
  BoxEdge box_edge;
  ComponentFilter component_filter;
  Colour colour;
  Clicks clicks;
  Guard guard;
  MaxFlowSolver max_flow;
  /// Cap on the graph-cut solves of the iterative refinement (it stops sooner when the labels
  /// no longer change).
  int max_iterations = 10;
};

/// Throws grabcut3d::Error naming the first parameter out of its range (as group.field).
void validateParameters(const Parameters& parameters);

/// The smoothness weight for a box of `box_faces` faces in F: energy.gamma, times
/// sqrt(box_faces / energy.gamma_reference_faces) when that is > 0 (and box_faces > 0).
double effectiveGamma(const Parameters::Energy& energy, std::int64_t box_faces);

}  // namespace grabcut3d
