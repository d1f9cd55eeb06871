// The flags of Parameters (apps/common/parameter_options.h): each sets its own field, under the
// name validateParameters gives it, and the flags the tools and docs use keep their meaning.

#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "command_line.h"
#include "grabcut3d/algorithm/error.h"
#include "parameter_options.h"

namespace grabcut3d::apps {
namespace {

namespace po = boost::program_options;

// The address of the option's field in `parameters`.
const void* fieldAddress(const ParameterOption& option, Parameters& parameters) {
  return std::visit([&](auto in) -> const void* { return &in(parameters); }, option.in);
}

TEST(ParameterOptions, EachFlagHasItsOwnField) {
  Parameters parameters;
  std::set<std::string> flags;
  std::set<const void*> fields;
  for (const ParameterOption& option : parameterOptions()) {
    EXPECT_TRUE(flags.insert(option.flag).second) << option.flag;
    EXPECT_TRUE(fields.insert(fieldAddress(option, parameters)).second) << option.field;
  }
}

TEST(ParameterOptions, FieldNamesAreTheValidatorsNames) {
  // Each field made invalid through the table: the validator names the table's field.
  for (const ParameterOption& option : parameterOptions()) {
    Parameters parameters;
    bool made_invalid = true;
    std::visit(
        [&](auto in) {
          auto& field = in(parameters);
          using Field = std::decay_t<decltype(field)>;
          if constexpr (std::is_same_v<Field, double>)
            field = std::numeric_limits<double>::quiet_NaN();
          else if constexpr (std::is_same_v<Field, int>)
            field = -1;
          else
            made_invalid = false;  // a bool has no invalid value
        },
        option.in);
    if (!made_invalid) continue;
    try {
      validateParameters(parameters);
      ADD_FAILURE() << option.field << " made invalid passes";
    } catch (const Error& error) {
      EXPECT_NE(std::string(error.what()).find(std::string("parameter ") + option.field + " ="),
                std::string::npos)
          << option.field << ": " << error.what();
    }
  }
}

TEST(ParameterOptions, HelpNamesTheField) {
  Parameters parameters;
  po::options_description options;
  addParameterOptions(options, parameters, ParameterDefaults::kShown);
  for (const ParameterOption& option : parameterOptions()) {
    const po::option_description& description = options.find(option.flag, false);
    EXPECT_EQ(description.description().rfind(std::string(option.field) + ": ", 0), 0u)
        << description.description();
  }
}

// The flags the tests and docs use, with the fields they have always set.
TEST(ParameterOptions, ExistingFlagsKeepTheirMeaning) {
  Parameters parameters;
  po::options_description options;
  addParameterOptions(options, parameters, ParameterDefaults::kShown);
  std::istringstream command_line(
      "--gamma 3 --sigma-v 4 --sigma-u 5 --max-iterations 6 --colour-weight 7 --click-radius 8 "
      "--filtered-sigma-u 9 --hole-bridge 10 --hidden-weight 0.5 --normal-filter 11 "
      "--normal-filter-sigma 12 --box-edge 13 --box-edge-span 0.75 --click-crease 14 "
      "--click-background-reach 15 --component-filter false");
  const std::vector<std::string> arguments{std::istream_iterator<std::string>(command_line), {}};
  ASSERT_TRUE(parseArguments(options, arguments));
  EXPECT_EQ(parameters.energy.gamma, 3.0);
  EXPECT_EQ(parameters.energy.sigma_v, 4.0);
  EXPECT_EQ(parameters.energy.sigma_u, 5.0);
  EXPECT_EQ(parameters.max_iterations, 6);
  EXPECT_EQ(parameters.colour.weight, 7.0);
  EXPECT_EQ(parameters.clicks.radius_links, 8.0);
  EXPECT_EQ(parameters.energy.filtered_sigma_u_factor, 9.0);
  EXPECT_EQ(parameters.component_filter.hole_bridge_links, 10.0);
  EXPECT_EQ(parameters.component_filter.hidden_part_weight, 0.5);
  EXPECT_EQ(parameters.normal_filter.iterations, 11);
  EXPECT_EQ(parameters.normal_filter.sigma, 12.0);
  EXPECT_EQ(parameters.box_edge.max_distance, 13.0);
  EXPECT_EQ(parameters.box_edge.min_span, 0.75);
  EXPECT_EQ(parameters.clicks.disc_max_distance, 14.0);
  EXPECT_EQ(parameters.clicks.background_reach, 15.0);
  EXPECT_FALSE(parameters.component_filter.enabled);
  // Untouched fields keep the library's defaults.
  EXPECT_EQ(parameters.energy.alpha, Parameters().energy.alpha);
  EXPECT_EQ(parameters.colour.components, Parameters().colour.components);
}

TEST(ParameterOptions, WithoutDefaultsOnlyGivenFlagsCount) {
  Parameters parameters;
  po::options_description options;
  addParameterOptions(options, parameters, ParameterDefaults::kNone, notInGroup("clicks"));
  const auto values = parseArguments(options, std::vector<std::string>{"--sigma-u", "2"});
  ASSERT_TRUE(values);
  EXPECT_EQ(values->count("sigma-u"), 1u);
  EXPECT_EQ(values->count("gamma"), 0u);
  EXPECT_EQ(parameters.energy.sigma_u, 2.0);
  EXPECT_EQ(parameters.energy.gamma, Parameters().energy.gamma);
  EXPECT_EQ(options.find_nothrow("click-radius", false), nullptr);
}

TEST(ParameterOptions, GroupsSelectTheirFlags) {
  Parameters parameters;
  po::options_description clicks;
  addParameterOptions(clicks, parameters, ParameterDefaults::kShown, inGroup("clicks"));
  std::set<std::string> flags;
  for (const auto& option : clicks.options()) flags.insert(option->long_name());
  EXPECT_EQ(flags,
            (std::set<std::string>{"click-radius", "click-crease", "click-background-reach"}));
  const auto values = parseArguments(clicks, std::vector<std::string>{"--click-crease", "inf"});
  ASSERT_TRUE(values);
  EXPECT_TRUE(std::isinf(parameters.clicks.disc_max_distance));
  EXPECT_EQ(values->count("click-radius"), 1u);  // shown defaults are stored
}

}  // namespace
}  // namespace grabcut3d::apps
