#pragma once

#include <string>
#include <vector>

#include "command_line.h"

namespace grabcut3d::cli {

// Unknown or missing options throw program_options errors, which main() reports with exit
// status 2 (apps::runCommands).
using apps::parseArguments;

/// Each command takes its own arguments (after the command word) and returns the exit status:
/// 0 done, 2 bad input (the message names the file and the problem). Errors reach main()
/// as grabcut3d::Error.
int runSegment(const std::vector<std::string>& arguments);
int runGenerate(const std::vector<std::string>& arguments);
int runRender(const std::vector<std::string>& arguments);
int runCapture(const std::vector<std::string>& arguments);

}  // namespace grabcut3d::cli
