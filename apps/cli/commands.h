#pragma once

#include <string>
#include <vector>

#include <boost/program_options/options_description.hpp>
#include <boost/program_options/variables_map.hpp>

namespace grabcut3d::cli {

/// Parses a command's arguments into `options`' targets. Returns false after printing the
/// help when --help was given; unknown or missing options throw program_options errors, which
/// main() reports with exit status 2.
bool parseArguments(const boost::program_options::options_description& options,
                    const std::vector<std::string>& arguments);

/// Each command takes its own arguments (after the command word) and returns the exit status:
/// 0 done, 2 bad input (the message names the file and the problem). Errors reach main()
/// as grabcut3d::Error.
int runSegment(const std::vector<std::string>& arguments);
int runGenerate(const std::vector<std::string>& arguments);
int runRender(const std::vector<std::string>& arguments);
int runCapture(const std::vector<std::string>& arguments);

}  // namespace grabcut3d::cli
