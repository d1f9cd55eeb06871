#pragma once

#include <string>
#include <vector>

namespace grabcut3d::cli {

/// Each command takes its own arguments (after the command word) and returns the exit status:
/// 0 done, 2 bad input (the message names the file and the problem). Errors reach main()
/// as grabcut3d::Error.
int runSegment(const std::vector<std::string>& arguments);
int runGenerate(const std::vector<std::string>& arguments);
int runRender(const std::vector<std::string>& arguments);

}  // namespace grabcut3d::cli
