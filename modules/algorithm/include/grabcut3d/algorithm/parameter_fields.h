#pragma once

#include <string>
#include <variant>
#include <vector>

#include "grabcut3d/algorithm/parameters.h"

namespace grabcut3d {

/// A field of Parameters in the field itself of a given Parameters.
using ParameterAccessor =
    std::variant<double& (*)(Parameters&), int& (*)(Parameters&), bool& (*)(Parameters&)>;

/// One field of Parameters by the name validateParameters gives it ("energy.gamma",
/// "max_iterations"): what the tools' flags and the Python keyword arguments set, by name.
struct ParameterField {
  const char* name;
  ParameterAccessor in;
};

/// Every field of Parameters, in the order of parameters.h.
const std::vector<ParameterField>& parameterFields();

/// The field of that name; throws Error naming it when Parameters has no such field.
const ParameterField& parameterField(const std::string& name);

}  // namespace grabcut3d
