#pragma once

// The command-line flags of grabcut3d::Parameters, written once: `grabcut3d segment`,
// `grabcut3d capture` and grabcut3d_eval add theirs from this table.

#include <functional>
#include <string>
#include <variant>
#include <vector>

#include <boost/program_options/options_description.hpp>

#include "grabcut3d/algorithm/parameter_fields.h"

namespace grabcut3d::apps {

/// One flag and the Parameters field it sets.
struct ParameterOption {
  const char* flag;   ///< the long name, e.g. "gamma" for --gamma
  const char* field;  ///< the field as validateParameters names it, e.g. "energy.gamma"
  /// The field in a given Parameters.
  ParameterAccessor in;
  const char* help;  ///< what it does; the flag's help reads "field: help"

  /// The group of the field ("energy", "clicks", ...; "" for max_iterations).
  std::string group() const;
};

/// Every field of Parameters that has a flag, in the order of parameters.h.
const std::vector<ParameterOption>& parameterOptions();

/// Whether a parsed flag shows and stores the library's default, or stays absent when not given
/// (so that variables_map::count tells whether it was).
enum class ParameterDefaults { kShown, kNone };

/// Adds to `options` the flags of the table that `include` accepts (all when empty), each bound
/// to its field of `parameters`, which must outlive the parsing. With kShown the help shows each
/// field's value in `parameters` as the default.
void addParameterOptions(boost::program_options::options_description& options,
                         Parameters& parameters, ParameterDefaults defaults,
                         const std::function<bool(const ParameterOption&)>& include = {});

/// `include` filters for addParameterOptions: the fields of one group, or of every other group.
std::function<bool(const ParameterOption&)> inGroup(const std::string& group);
std::function<bool(const ParameterOption&)> notInGroup(const std::string& group);

}  // namespace grabcut3d::apps
