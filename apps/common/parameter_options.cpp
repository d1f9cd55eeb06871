#include "parameter_options.h"

#include <sstream>

#include <boost/program_options/value_semantic.hpp>

#include "grabcut3d/algorithm/parameter_fields.h"

namespace grabcut3d::apps {

namespace po = boost::program_options;

namespace {

// The field's name and the field itself (the library's table, parameter_fields.h).
#define GRABCUT3D_FIELD(path) #path, parameterField(#path).in

const std::vector<ParameterOption> kOptions = {
    {"gamma", GRABCUT3D_FIELD(energy.gamma), "smoothness weight (against the data term)"},
    {"gamma-reference-faces", GRABCUT3D_FIELD(energy.gamma_reference_faces),
     "gamma holds for a box of this many faces and scales with the square root of the faces "
     "in the box over this (0: gamma for every box)"},
    {"alpha", GRABCUT3D_FIELD(energy.alpha),
     "share of the geodesic part in the link distance D (the rest: the angular part)"},
    {"mu-convex", GRABCUT3D_FIELD(energy.mu_convex),
     "angular distance mu (1 - cos theta) on convex edges"},
    {"mu-concave", GRABCUT3D_FIELD(energy.mu_concave),
     "angular distance mu (1 - cos theta) on concave edges"},
    {"sigma-v", GRABCUT3D_FIELD(energy.sigma_v), "smoothness scale (V = exp(-D / sigma_v))"},
    {"sigma-u", GRABCUT3D_FIELD(energy.sigma_u), "data term scale (U = 1 - exp(-G / sigma_u))"},
    {"filtered-sigma-u", GRABCUT3D_FIELD(energy.filtered_sigma_u_factor),
     "sigma_u is multiplied by this where the normal filter ran (1: sigma_u everywhere)"},
    {"hard-background-cost", GRABCUT3D_FIELD(energy.hard_background_cost),
     "K, the cost of the object label outside the boxes (inf: hard background)"},
    {"depth-reach", GRABCUT3D_FIELD(frustum.depth_reach),
     "the box's frustum keeps what lies at most this times the box's size behind the median "
     "depth of the surface its camera sees (0: the whole frustum)"},
    {"hidden-reach", GRABCUT3D_FIELD(frustum.hidden_reach),
     "the box's frustum drops what its camera cannot see that lies more than this times the "
     "box's size behind the median depth of the surface it sees (0: off)"},
    {"normal-filter", GRABCUT3D_FIELD(normal_filter.iterations),
     "passes of the bilateral normal filter (0: off, the raw normals)"},
    {"normal-filter-sigma", GRABCUT3D_FIELD(normal_filter.sigma),
     "normal difference beyond which the filter keeps normals apart"},
    {"box-edge", GRABCUT3D_FIELD(box_edge.max_distance),
     "the box-edge prior's flood crosses links of D at most this (0: off)"},
    {"box-edge-span", GRABCUT3D_FIELD(box_edge.min_span),
     "the box-edge prior is refused where the rest spans less of the box's rectangle"},
    {"component-filter", GRABCUT3D_FIELD(component_filter.enabled),
     "keep one connected part of the object (false: the paper's method)"},
    {"hole-bridge", GRABCUT3D_FIELD(component_filter.hole_bridge_links),
     "pieces this close (in median link lengths) count as one (0: off)"},
    {"hidden-weight", GRABCUT3D_FIELD(component_filter.hidden_part_weight),
     "weight of the faces the box cameras cannot see (1: like the others)"},
    {"occlusion-margin", GRABCUT3D_FIELD(component_filter.occlusion_margin_links),
     "parts whose gap in the box's view is covered by surface nearer by this (median link "
     "lengths) are one object behind an occluder (0: off)"},
    {"occlusion-continuity", GRABCUT3D_FIELD(component_filter.occlusion_continuity_links),
     "and only when their depths where they disappear differ by at most this (median links)"},
    {"filter-after-refinement", GRABCUT3D_FIELD(component_filter.after_refinement),
     "keep one part once, on the refinement's final labels (false: after every cut)"},
    {"colour-weight", GRABCUT3D_FIELD(colour.weight),
     "weight of the colour term (0: off; needs vertex colours)"},
    {"colour-components", GRABCUT3D_FIELD(colour.components), "Gaussians per colour model"},
    {"click-radius", GRABCUT3D_FIELD(clicks.radius_links),
     "radius of a click's disc, in median link lengths (0: the face alone)"},
    {"click-crease", GRABCUT3D_FIELD(clicks.disc_max_distance),
     "a click's disc crosses no link of D above this (inf: plain geodesic discs)"},
    {"click-background-reach", GRABCUT3D_FIELD(clicks.background_reach),
     "reach of a background click's evidence (0: constraints only)"},
    {"collapse-ratio", GRABCUT3D_FIELD(guard.collapse_ratio),
     "refuse an iteration whose object spans less than this times the previous one's box span "
     "(0: off)"},
    {"fallback-span", GRABCUT3D_FIELD(guard.fallback_span),
     "final labels spanning less of the box fall back to the best candidate (0: off)"},
    {"visible-span", GRABCUT3D_FIELD(guard.visible_span),
     "the guard's spans count only what the box cameras see of the object"},
    {"hpf-from-nodes", GRABCUT3D_FIELD(max_flow.hpf_from_nodes),
     "cut flow networks of at least this many nodes with Hochbaum's pseudoflow (HPF) instead of "
     "Boykov-Kolmogorov (the same labels; only the time differs)"},
    {"ibfs-from-nodes", GRABCUT3D_FIELD(max_flow.ibfs_from_nodes),
     "cut flow networks of at least this many nodes, but fewer than --hpf-from-nodes, with IBFS "
     "instead of Boykov-Kolmogorov (the same labels; only the time differs)"},
    {"max-iterations", GRABCUT3D_FIELD(max_iterations), "cap on the refinement's graph-cut solves"},
};

#undef GRABCUT3D_FIELD

template <typename T>
std::string defaultText(const T& value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string defaultText(bool value) {
  return value ? "true" : "false";
}

}  // namespace

std::string ParameterOption::group() const {
  const std::string name = field;
  const std::size_t dot = name.find('.');
  return dot == std::string::npos ? std::string() : name.substr(0, dot);
}

const std::vector<ParameterOption>& parameterOptions() {
  return kOptions;
}

void addParameterOptions(po::options_description& options, Parameters& parameters,
                         ParameterDefaults defaults,
                         const std::function<bool(const ParameterOption&)>& include) {
  for (const ParameterOption& option : kOptions) {
    if (include && !include(option)) continue;
    const std::string help = std::string(option.field) + ": " + option.help;
    std::visit(
        [&](auto field_in) {
          auto& field = field_in(parameters);
          auto* value = po::value(&field);
          if (defaults == ParameterDefaults::kShown)
            value->default_value(field, defaultText(field));
          options.add_options()(option.flag, value, help.c_str());
        },
        option.in);
  }
}

std::function<bool(const ParameterOption&)> inGroup(const std::string& group) {
  return [group](const ParameterOption& option) { return option.group() == group; };
}

std::function<bool(const ParameterOption&)> notInGroup(const std::string& group) {
  return [group](const ParameterOption& option) { return option.group() != group; };
}

}  // namespace grabcut3d::apps
