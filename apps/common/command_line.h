#pragma once

// The command-line step every grabcut3d program shares (boost::program_options).

#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

namespace grabcut3d::apps {

/// Parses `arguments` (without the program's name, or the command's for a subcommand) into
/// the variables bound to `options`, with `positional` naming the bare arguments. Returns the
/// parsed values (e.g. to ask which options were given), or nothing after printing `options`
/// when --help is given (the caller then exits 0). Throws boost::program_options::error for an
/// unknown option or a malformed value.
inline std::optional<boost::program_options::variables_map> parseArguments(
    const boost::program_options::options_description& options,
    const std::vector<std::string>& arguments,
    const boost::program_options::positional_options_description& positional = {}) {
  namespace po = boost::program_options;
  po::variables_map values;
  po::store(po::command_line_parser(arguments).options(options).positional(positional).run(),
            values);
  if (values.count("help")) {
    std::cout << options << "\n";
    return std::nullopt;
  }
  po::notify(values);
  return values;
}

/// The same for main's own arguments.
inline std::optional<boost::program_options::variables_map> parseArguments(
    const boost::program_options::options_description& options, int argc, char** argv,
    const boost::program_options::positional_options_description& positional = {}) {
  return parseArguments(options, std::vector<std::string>(argv + 1, argv + argc), positional);
}

}  // namespace grabcut3d::apps
