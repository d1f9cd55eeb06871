#include "grabcut3d/algorithm/parameter_fields.h"

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

namespace {

// The field's name and the field itself, from one spelling of its path.
#define GRABCUT3D_FIELD(path)            \
  {                                      \
#path, [](Parameters & p) -> auto& { \
      return p.path;                     \
    }                                    \
  }

}  // namespace

const std::vector<ParameterField>& parameterFields() {
  static const std::vector<ParameterField> fields = {
      GRABCUT3D_FIELD(energy.gamma),
      GRABCUT3D_FIELD(energy.gamma_reference_faces),
      GRABCUT3D_FIELD(energy.alpha),
      GRABCUT3D_FIELD(energy.mu_convex),
      GRABCUT3D_FIELD(energy.mu_concave),
      GRABCUT3D_FIELD(energy.sigma_v),
      GRABCUT3D_FIELD(energy.sigma_u),
      GRABCUT3D_FIELD(energy.filtered_sigma_u_factor),
      GRABCUT3D_FIELD(energy.hard_background_cost),
      GRABCUT3D_FIELD(frustum.depth_reach),
      GRABCUT3D_FIELD(frustum.hidden_reach),
      GRABCUT3D_FIELD(normal_filter.iterations),
      GRABCUT3D_FIELD(normal_filter.sigma),
      GRABCUT3D_FIELD(box_edge.max_distance),
      GRABCUT3D_FIELD(box_edge.min_span),
      GRABCUT3D_FIELD(component_filter.enabled),
      GRABCUT3D_FIELD(component_filter.hole_bridge_links),
      GRABCUT3D_FIELD(component_filter.hidden_part_weight),
      GRABCUT3D_FIELD(component_filter.occlusion_margin_links),
      GRABCUT3D_FIELD(component_filter.occlusion_continuity_links),
      GRABCUT3D_FIELD(component_filter.after_refinement),
      GRABCUT3D_FIELD(colour.weight),
      GRABCUT3D_FIELD(colour.components),
      GRABCUT3D_FIELD(clicks.radius_links),
      GRABCUT3D_FIELD(clicks.disc_max_distance),
      GRABCUT3D_FIELD(clicks.background_reach),
      GRABCUT3D_FIELD(guard.collapse_ratio),
      GRABCUT3D_FIELD(guard.fallback_span),
      GRABCUT3D_FIELD(guard.visible_span),
      GRABCUT3D_FIELD(max_flow.hpf_from_nodes),
      GRABCUT3D_FIELD(max_flow.ibfs_from_nodes),
      GRABCUT3D_FIELD(max_iterations),
  };
  return fields;
}

#undef GRABCUT3D_FIELD

const ParameterField& parameterField(const std::string& name) {
  for (const ParameterField& field : parameterFields())
    if (name == field.name) return field;
  throw Error("parameter " + name + ": Parameters has no such field");
}

}  // namespace grabcut3d
