#include <string>
#include <utility>

#include "bindings.h"
#include "grabcut3d/algorithm/parameter_fields.h"

namespace grabcut3d::python {

namespace {

// The keyword of a field: the energy's fields by their own name (gamma, sigma_u: the paper's
// symbols), the other groups' as group_field, max_iterations as it is.
std::string keywordOf(const std::string& field) {
  const std::string energy = "energy.";
  if (field.rfind(energy, 0) == 0) return field.substr(energy.size());
  std::string keyword = field;
  for (char& c : keyword)
    if (c == '.') c = '_';
  return keyword;
}

const ParameterField* fieldOfKeyword(const std::string& keyword) {
  for (const ParameterField& field : parameterFields())
    if (keywordOf(field.name) == keyword) return &field;
  return nullptr;
}

std::string keywordList() {
  std::string list;
  for (const ParameterField& field : parameterFields())
    list += (list.empty() ? "" : ", ") + keywordOf(field.name);
  return list;
}

[[noreturn]] void wrongType(const std::string& keyword, const char* expected, py::handle value) {
  throw py::type_error("parameter " + keyword + ": expected " + expected + ", got " +
                       py::repr(value).cast<std::string>());
}

void assign(double& field, const std::string& keyword, py::handle value) {
  // Numbers (Python's and numpy's), not bools nor strings.
  if (PyBool_Check(value.ptr()) || py::isinstance<py::str>(value) ||
      !(PyFloat_Check(value.ptr()) || PyIndex_Check(value.ptr()) ||
        py::hasattr(value, "__float__")))
    wrongType(keyword, "a number", value);
  field = py::float_(value.cast<py::object>());
}

void assign(int& field, const std::string& keyword, py::handle value) {
  if (PyBool_Check(value.ptr()) || !PyIndex_Check(value.ptr()))
    wrongType(keyword, "an integer", value);
  const long long number = py::int_(value.cast<py::object>()).cast<long long>();
  if (number < std::numeric_limits<int>::min() || number > std::numeric_limits<int>::max())
    wrongType(keyword, "an integer of 32 bits", value);
  field = static_cast<int>(number);
}

void assign(bool& field, const std::string& keyword, py::handle value) {
  const std::string type = py::type::of(value).attr("__name__").cast<std::string>();
  if (!PyBool_Check(value.ptr()) && type != "bool_") wrongType(keyword, "True or False", value);
  field = value.cast<py::object>().attr("__bool__")().cast<bool>();
}

}  // namespace

Parameters parametersFromKwargs(const py::dict& kwargs, Parameters parameters) {
  for (const auto& [key, value] : kwargs) {
    const std::string keyword = py::str(key);
    const ParameterField* field = fieldOfKeyword(keyword);
    if (!field)
      throw py::type_error("unexpected keyword argument '" + keyword + "': the parameters are " +
                           keywordList());
    std::visit([&](auto in) { assign(in(parameters), keyword, value); }, field->in);
  }
  validateParameters(parameters);
  return parameters;
}

py::dict parameterDefaults() {
  Parameters defaults;
  py::dict out;
  for (const ParameterField& field : parameterFields())
    std::visit([&](auto in) { out[py::str(keywordOf(field.name))] = in(defaults); }, field.in);
  return out;
}

void bindParameters(py::module_& m) {
  m.def("parameter_defaults", &parameterDefaults,
        "The keyword arguments of the segmentations with their defaults, in the order of\n"
        "grabcut3d::Parameters: the energy's fields by their own name (gamma, sigma_u), the other\n"
        "groups' as group_field (normal_filter_iterations, box_edge_max_distance), and\n"
        "max_iterations.");
  m.def(
      "parameter_fields",
      [] {
        py::dict out;
        for (const ParameterField& field : parameterFields())
          out[py::str(keywordOf(field.name))] = field.name;
        return out;
      },
      "Each keyword argument and the field of grabcut3d::Parameters it sets (as the\n"
      "library's messages name it: 'energy.gamma').");
}

}  // namespace grabcut3d::python
