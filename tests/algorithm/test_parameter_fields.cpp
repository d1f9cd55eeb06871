// The fields of Parameters by name (parameter_fields.h): each name sets its own field, and an
// unknown name is an error that names it.

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <variant>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/parameter_fields.h"

namespace grabcut3d {
namespace {

TEST(ParameterFields, EachNameHasItsOwnField) {
  Parameters parameters;
  std::set<std::string> names;
  std::set<const void*> fields;
  for (const ParameterField& field : parameterFields()) {
    EXPECT_TRUE(names.insert(field.name).second) << field.name;
    fields.insert(std::visit([&](auto in) -> const void* { return &in(parameters); }, field.in));
  }
  EXPECT_EQ(fields.size(), names.size());
  EXPECT_EQ(names.size(), 32u);  // every field of parameters.h
}

TEST(ParameterFields, ANameSetsThatField) {
  Parameters parameters;
  std::get<double& (*)(Parameters&)>(parameterField("energy.sigma_u").in)(parameters) = 3.0;
  std::get<int& (*)(Parameters&)>(parameterField("normal_filter.iterations").in)(parameters) = 7;
  std::get<bool& (*)(Parameters&)>(parameterField("component_filter.enabled").in)(parameters) =
      false;
  EXPECT_EQ(parameters.energy.sigma_u, 3.0);
  EXPECT_EQ(parameters.normal_filter.iterations, 7);
  EXPECT_FALSE(parameters.component_filter.enabled);
  EXPECT_EQ(parameters.energy.gamma, Parameters{}.energy.gamma);
}

TEST(ParameterFields, AnUnknownNameIsAnErrorNamingIt) {
  try {
    parameterField("energy.gama");
    FAIL();
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("energy.gama"), std::string::npos);
  }
}

}  // namespace
}  // namespace grabcut3d
