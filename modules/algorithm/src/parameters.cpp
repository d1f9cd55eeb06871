#include "grabcut3d/algorithm/parameters.h"

#include <cmath>
#include <string>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

void validateParameters(const Parameters& p) {
  auto require = [](bool ok, const char* name, double value, const char* expected) {
    if (!ok) {
      throw Error(std::string("parameter ") + name + " = " + std::to_string(value) + ": expected " +
                  expected);
    }
  };
  require(std::isfinite(p.energy.gamma) && p.energy.gamma >= 0.0, "energy.gamma", p.energy.gamma,
          "a finite value >= 0");
  require(p.energy.alpha >= 0.0 && p.energy.alpha <= 1.0, "energy.alpha", p.energy.alpha,
          "a value in [0, 1]");
  require(std::isfinite(p.energy.mu_convex) && p.energy.mu_convex >= 0.0, "energy.mu_convex",
          p.energy.mu_convex, "a finite value >= 0");
  require(std::isfinite(p.energy.mu_concave) && p.energy.mu_concave >= 0.0, "energy.mu_concave",
          p.energy.mu_concave, "a finite value >= 0");
  require(std::isfinite(p.energy.sigma_v) && p.energy.sigma_v > 0.0, "energy.sigma_v",
          p.energy.sigma_v, "a finite value > 0");
  require(std::isfinite(p.energy.sigma_u) && p.energy.sigma_u > 0.0, "energy.sigma_u",
          p.energy.sigma_u, "a finite value > 0");
  require(std::isfinite(p.energy.gamma_reference_faces) && p.energy.gamma_reference_faces >= 0.0,
          "energy.gamma_reference_faces", p.energy.gamma_reference_faces,
          "a finite value >= 0 (0: gamma everywhere)");
  require(std::isfinite(p.energy.filtered_sigma_u_factor) && p.energy.filtered_sigma_u_factor > 0.0,
          "energy.filtered_sigma_u_factor", p.energy.filtered_sigma_u_factor, "a finite value > 0");
  require(p.energy.hard_background_cost > 0.0, "energy.hard_background_cost",
          p.energy.hard_background_cost, "a value > 0 (infinity for hard constraints)");
  require(std::isfinite(p.frustum.depth_reach) && p.frustum.depth_reach >= 0.0,
          "frustum.depth_reach", p.frustum.depth_reach,
          "a finite value >= 0 (0: the whole frustum)");
  require(std::isfinite(p.frustum.hidden_reach) && p.frustum.hidden_reach >= 0.0,
          "frustum.hidden_reach", p.frustum.hidden_reach, "a finite value >= 0 (0: off)");
  require(std::isfinite(p.component_filter.hole_bridge_links) &&
              p.component_filter.hole_bridge_links >= 0.0,
          "component_filter.hole_bridge_links", p.component_filter.hole_bridge_links,
          "a finite value >= 0");
  require(
      p.component_filter.hidden_part_weight >= 0.0 && p.component_filter.hidden_part_weight <= 1.0,
      "component_filter.hidden_part_weight", p.component_filter.hidden_part_weight,
      "a value in [0, 1]");
  require(std::isfinite(p.component_filter.occlusion_margin_links) &&
              p.component_filter.occlusion_margin_links >= 0.0,
          "component_filter.occlusion_margin_links", p.component_filter.occlusion_margin_links,
          "a finite value >= 0 (0 turns the occlusion join off)");
  require(std::isfinite(p.component_filter.occlusion_continuity_links) &&
              p.component_filter.occlusion_continuity_links >= 0.0,
          "component_filter.occlusion_continuity_links",
          p.component_filter.occlusion_continuity_links, "a finite value >= 0");
  require(std::isfinite(p.colour.weight) && p.colour.weight >= 0.0, "colour.weight",
          p.colour.weight, "a finite value >= 0 (0 turns the colour term off)");
  require(p.colour.components >= 1 && p.colour.components <= 16, "colour.components",
          p.colour.components, "an integer in [1, 16]");
  require(std::isfinite(p.clicks.radius_links) && p.clicks.radius_links >= 0.0,
          "clicks.radius_links", p.clicks.radius_links, "a finite value >= 0");
  require(p.clicks.disc_max_distance > 0.0, "clicks.disc_max_distance", p.clicks.disc_max_distance,
          "a value > 0 (infinity for plain geodesic discs)");
  require(std::isfinite(p.clicks.background_reach) && p.clicks.background_reach >= 0.0,
          "clicks.background_reach", p.clicks.background_reach, "a finite value >= 0");
  require(std::isfinite(p.box_edge.max_distance) && p.box_edge.max_distance >= 0.0,
          "box_edge.max_distance", p.box_edge.max_distance,
          "a finite value >= 0 (0 turns the box-edge prior off)");
  require(p.box_edge.min_span > 0.0 && p.box_edge.min_span <= 1.0, "box_edge.min_span",
          p.box_edge.min_span, "a value in (0, 1] (0 would let the prior drop everything)");
  require(p.normal_filter.iterations >= 0 && p.normal_filter.iterations <= 100,
          "normal_filter.iterations", p.normal_filter.iterations, "an integer in [0, 100]");
  require(std::isfinite(p.normal_filter.sigma) && p.normal_filter.sigma > 0.0,
          "normal_filter.sigma", p.normal_filter.sigma, "a finite value > 0");
  require(p.guard.collapse_ratio >= 0.0 && p.guard.collapse_ratio <= 1.0, "guard.collapse_ratio",
          p.guard.collapse_ratio, "a value in [0, 1] (0 turns the collapse guard off)");
  require(p.guard.fallback_span >= 0.0 && p.guard.fallback_span <= 1.0, "guard.fallback_span",
          p.guard.fallback_span, "a value in [0, 1] (0 turns the fallback off)");
  require(p.max_flow.hpf_from_nodes >= 0, "max_flow.hpf_from_nodes", p.max_flow.hpf_from_nodes,
          "an integer >= 0");
  require(p.max_flow.ibfs_from_nodes >= 0, "max_flow.ibfs_from_nodes", p.max_flow.ibfs_from_nodes,
          "an integer >= 0");
  require(p.max_iterations >= 1 && p.max_iterations <= 1000, "max_iterations", p.max_iterations,
          "an integer in [1, 1000]");
}

double effectiveGamma(const Parameters::Energy& energy, std::int64_t box_faces) {
  if (!(energy.gamma_reference_faces > 0.0) || box_faces <= 0) return energy.gamma;
  return energy.gamma * std::sqrt(static_cast<double>(box_faces) / energy.gamma_reference_faces);
}

}  // namespace grabcut3d
