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
  require(std::isfinite(p.gamma) && p.gamma >= 0.0, "gamma", p.gamma, "a finite value >= 0");
  require(p.alpha >= 0.0 && p.alpha <= 1.0, "alpha", p.alpha, "a value in [0, 1]");
  require(std::isfinite(p.mu_convex) && p.mu_convex >= 0.0, "mu_convex", p.mu_convex,
          "a finite value >= 0");
  require(std::isfinite(p.mu_concave) && p.mu_concave >= 0.0, "mu_concave", p.mu_concave,
          "a finite value >= 0");
  require(std::isfinite(p.sigma_v) && p.sigma_v > 0.0, "sigma_v", p.sigma_v, "a finite value > 0");
  require(std::isfinite(p.sigma_u) && p.sigma_u > 0.0, "sigma_u", p.sigma_u, "a finite value > 0");
  require(std::isfinite(p.filtered_sigma_u_factor) && p.filtered_sigma_u_factor > 0.0,
          "filtered_sigma_u_factor", p.filtered_sigma_u_factor, "a finite value > 0");
  require(p.hard_background_cost > 0.0, "hard_background_cost", p.hard_background_cost,
          "a value > 0 (infinity for hard constraints)");
  require(std::isfinite(p.hole_bridge_links) && p.hole_bridge_links >= 0.0, "hole_bridge_links",
          p.hole_bridge_links, "a finite value >= 0");
  require(p.hidden_part_weight >= 0.0 && p.hidden_part_weight <= 1.0, "hidden_part_weight",
          p.hidden_part_weight, "a value in [0, 1]");
  require(std::isfinite(p.colour_weight) && p.colour_weight >= 0.0, "colour_weight",
          p.colour_weight, "a finite value >= 0 (0 turns the colour term off)");
  require(p.colour_components >= 1 && p.colour_components <= 16, "colour_components",
          p.colour_components, "an integer in [1, 16]");
  require(std::isfinite(p.click_radius_links) && p.click_radius_links >= 0.0, "click_radius_links",
          p.click_radius_links, "a finite value >= 0");
  require(p.click_disc_max_distance > 0.0, "click_disc_max_distance", p.click_disc_max_distance,
          "a value > 0 (infinity for plain geodesic discs)");
  require(std::isfinite(p.click_background_reach) && p.click_background_reach >= 0.0,
          "click_background_reach", p.click_background_reach, "a finite value >= 0");
  require(std::isfinite(p.box_edge_max_distance) && p.box_edge_max_distance >= 0.0,
          "box_edge_max_distance", p.box_edge_max_distance,
          "a finite value >= 0 (0 turns the box-edge prior off)");
  require(p.box_edge_min_span > 0.0 && p.box_edge_min_span <= 1.0, "box_edge_min_span",
          p.box_edge_min_span, "a value in (0, 1] (0 would let the prior drop everything)");
  require(p.normal_filter_iterations >= 0 && p.normal_filter_iterations <= 100,
          "normal_filter_iterations", p.normal_filter_iterations, "an integer in [0, 100]");
  require(std::isfinite(p.normal_filter_sigma) && p.normal_filter_sigma > 0.0,
          "normal_filter_sigma", p.normal_filter_sigma, "a finite value > 0");
  require(p.max_iterations >= 1 && p.max_iterations <= 1000, "max_iterations", p.max_iterations,
          "an integer in [1, 1000]");
}

}  // namespace grabcut3d
