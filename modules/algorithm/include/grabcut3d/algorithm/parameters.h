#pragma once

#include <limits>

namespace grabcut3d {

/// Parameters of the 3D GrabCut energy E = sum U + gamma * sum V (Meyer and Do, section 2.2).
/// The defaults are the paper's values where it gives them; sigma_v and sigma_u are ours
/// (docs/parameters.md explains the choice).
struct Parameters {
  /// Weight of the smoothness term against the data term.
  double gamma = 150.0;
  /// D = alpha * d_delta / <d_delta> + (1 - alpha) * d_theta / <d_theta>.
  double alpha = 0.25;
  /// d_theta = mu * (1 - cos theta): mu on convex and on concave edges (minima rule).
  double mu_convex = 0.1;
  double mu_concave = 1.0;
  /// Bilateral filtering of the node normals before d_theta (normal_filter.h): passes over the
  /// links, and the normal difference |n_i - n_j| across which normals are no longer averaged.
  /// 0 passes: the raw face normals, as in the paper. 64 passes at 0.35 were fixed on the OSD
  /// learn frames (mean IoU 0.699 -> 0.838; the generated scenes unchanged): a depth camera's
  /// noise makes every link of a flat table look like a small crease and hides the shallow
  /// crease around a low object (docs/parameters.md). Applied only to terraced surfaces, the
  /// mark of quantised depth: more than a quarter of F's links join identical normals and more
  /// than a quarter bend by over normal_filter_sigma (a clean mesh has few such steps, a coarse
  /// model or per-vertex noise no terraces, and filtering only rounds their creases off: the
  /// PSB parts lost 0.05 with it); and with at most |F| / 64 passes (the filter reaches about
  /// sqrt(passes) links: an eighth of F's extent at most).
  int normal_filter_iterations = 64;
  double normal_filter_sigma = 0.35;
  /// Smoothness V = exp(-D / sigma_v). D has a mean near 1 by construction: sigma_v = 1 keeps a
  /// typical link strong (gamma * e^-1 ~ 55, far above one face's data cost) and lets the cut
  /// through where D is several times the mean: creases. Larger values fail on noisy meshes,
  /// whose creases stand only a few means above the noise; docs/parameters.md has the sweep.
  double sigma_v = 1.0;
  /// Data term 1 - exp(-G / sigma_u) with G = g / <g> of mean 1: sigma_u = 1 gives a face at
  /// the mean path distance from the background a cost of 0.63.
  double sigma_u = 1.0;
  /// sigma_u is multiplied by this where the normal filter ran (a terraced surface: a depth
  /// camera's, normal_filter_iterations above): the filtered normals make D nearly 0 on flat
  /// surface and large at creases, so g grows in steps at the creases a path crosses, and a
  /// softer data term lets the creases, not the distance to the box, decide. 2 was fixed on the
  /// OSD learn frames (mean IoU 0.967 -> 0.981, jittered boxes 0.931 -> 0.944; flat from 1.5 to
  /// 3, lost at 4); the generated scenes and PSB, never filtered, keep sigma_u (at 2 they lost
  /// 0.066 and 0.049: docs/parameters.md). 1 = sigma_u everywhere.
  double filtered_sigma_u_factor = 2.0;
  /// Cost K of labelling a face outside the box(es) foreground. Infinity (the default) makes
  /// those faces hard background, so they never enter the flow graph; a finite K builds the
  /// graph over every face.
  double hard_background_cost = std::numeric_limits<double>::infinity();
  /// Cap on graph-cut solves in the iterative refinement (the loop also stops as soon as the
  /// labels no longer change).
  int max_iterations = 10;
  /// After each cut, keep only the object's connected part of largest area (see
  /// component_filter.h). Not in the paper: false gives the paper's method exactly.
  bool keep_largest_component = true;
  /// With the filter: object parts on separate pieces of the surface (no path of links at all,
  /// e.g. split by a depth camera's mesher at silhouettes) count as one part when they come
  /// within this many median link lengths of each other; 0 turns the bridging off
  /// (component_filter.h). 32 was fixed on the OSD learn frames (docs/parameters.md): about
  /// 3 cm on a Kinect frame at 1 m, a few faces' width on the generated scenes.
  double hole_bridge_links = 32.0;
  /// With the filter: the weight of a part's faces that the box camera cannot see (behind a
  /// nearer surface of the box, visibility.h) against the faces it sees, when the parts are
  /// compared: the user drew the box around what they saw, not around a neighbour hidden
  /// behind it. 1 weighs all alike; 0.25 was fixed on the synthetic learn scenes' jittered
  /// boxes (docs/parameters.md).
  double hidden_part_weight = 0.25;
  /// The box-edge prior (box_edge_prior.h): after each cut, object surface that goes on without
  /// a crease past the box's frustum (a neighbour or the support the box edge cuts through) is
  /// dropped, flooding from the frustum's boundary through links of distance D at most this (D
  /// has a mean near 1 over F's links; a crease stands several means above it). 0 turns it off.
  /// 1.5 was fixed on the OSD learn frames with the normal filter on (0.838 -> 0.967; flat
  /// from 1 to 2, lost from 2.5 on: the flood crosses real creases; docs/parameters.md).
  double box_edge_max_distance = 1.5;
  /// The box-edge prior is refused where what remains spans less than this fraction of a box's
  /// rectangle along u or v (boxSpan): the user's box is drawn around the target, so a removal
  /// that leaves less ate the target itself (as a tight box does, which cuts its surface).
  double box_edge_min_span = 0.6;
  /// Weight of the colour term (colour_term.h), 0 = off: where the graph has per-node colours
  /// (SurfaceGraph::colours), Gaussian mixtures of the object's and the rest's colours are
  /// re-fitted at each refinement and add colour_weight times a cost in [0, 1] to the data
  /// term of F. Off by default: on the OSD learn frames the best weight tried, 1, raised the
  /// mean IoU from 0.699 to 0.724 but lost on 4 of the 11 objects, which is no clear gain
  /// (docs/parameters.md, "Colour term"). Scenes without colour leave it inactive.
  double colour_weight = 0.0;
  /// Gaussians per colour model (2D GrabCut's 5).
  int colour_components = 5;
  /// Corrective clicks (click_prompt.h): the radius of the geodesic disc around a clicked face
  /// that takes the click's label, in median link lengths of the box's F (the sampling distance
  /// of the surface; medianLinkLength). 1: the clicked face and the faces around it, small enough
  /// to stay on the clicked object near its edge (3 spills across it; docs/evaluation.md has
  /// the measurements). 0: the clicked face alone.
  double click_radius_links = 1.0;
  /// Corrective clicks: a disc does not cross a link whose distance D (mean about 1 over F's
  /// links, see alpha) exceeds this, so that a click near the object's edge does not force the
  /// neighbouring surface across a crease. Infinity (the default): plain geodesic discs; 2
  /// helps the generated scenes and hurts the Kinect frames more (docs/evaluation.md).
  double click_disc_max_distance = std::numeric_limits<double>::infinity();
  /// Corrective clicks: a background click is evidence against the surface around it, not only
  /// a constraint on its disc: a face of F at shortest path c (link lengths D, through F and the
  /// background discs) from a background-clicked disc costs exp(-c / (reach * <g>)) to call
  /// object (<g>: the data term's mean path length), so one click can clear a wide region that
  /// the smoothness ties to the object. 0 (the default): the constraints alone. 1 paid before
  /// the normal filter; with it, the links of a Kinect frame's flat surfaces are short in D and
  /// the evidence of one click spreads over the whole object: on the OSD learn frames, after 5
  /// clicks, 0.986 at 0 against 0.895 at 1 and 0.599 at 2 (one click could take an object from
  /// 0.99 to 0); the generated scenes tie (0.993 / 0.994; docs/evaluation.md).
  double click_background_reach = 0.0;
};

/// Throws grabcut3d::Error naming the first parameter out of its range.
void validateParameters(const Parameters& parameters);

}  // namespace grabcut3d
