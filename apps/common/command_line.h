#pragma once

// The command-line step every grabcut3d program shares (boost::program_options), and the
// dispatch of the programs made of subcommands (grabcut3d, grabcut3d_bench).

#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

namespace grabcut3d::apps {

/// Parses `arguments` (without the program's name, or the command's for a subcommand) into
/// the variables bound to `options`, with `positional` naming the bare arguments. Returns the
/// parsed values (e.g. to ask which options were given), or nothing after printing `options`
/// when --help is given (the caller then exits 0). `hidden` options are parsed but left out of
/// the help (switches for tests). Throws boost::program_options::error for an unknown option or
/// a malformed value.
inline std::optional<boost::program_options::variables_map> parseArguments(
    const boost::program_options::options_description& options,
    const std::vector<std::string>& arguments,
    const boost::program_options::positional_options_description& positional = {},
    const boost::program_options::options_description& hidden = {}) {
  namespace po = boost::program_options;
  po::options_description all;
  all.add(options).add(hidden);
  po::variables_map values;
  po::store(po::command_line_parser(arguments).options(all).positional(positional).run(), values);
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
    const boost::program_options::positional_options_description& positional = {},
    const boost::program_options::options_description& hidden = {}) {
  return parseArguments(options, std::vector<std::string>(argv + 1, argv + argc), positional,
                        hidden);
}

/// A subcommand: its name, a line for the usage, and what runs it (given the arguments after
/// its name; returns the exit status).
struct Command {
  std::string name;
  std::string summary;
  std::function<int(const std::vector<std::string>& arguments)> run;
};

/// `program COMMAND [OPTIONS]`: runs the command argv[1] names with the arguments after it and
/// returns its status. The usage is "usage: program COMMAND [OPTIONS]", `description`, the
/// commands with their summaries and how to get a command's options: on stdout with status 0
/// for --help, -h or help, on stderr with status 2 for no command or an unknown one. What a
/// command throws is reported on stderr as "program command: message": grabcut3d::Error and
/// program_options errors (with "(see --help)") and any other std::exception give status 2,
/// std::bad_alloc "out of memory" and 3.
int runCommands(const std::string& program, const std::string& description,
                const std::vector<Command>& commands, int argc, char** argv);

}  // namespace grabcut3d::apps
