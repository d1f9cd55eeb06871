#pragma once

#include <stdexcept>
#include <string>

namespace grabcut3d {

/// The one exception type of the library: its message names the input and what was wrong
/// with it (file, line or element, and what was expected), ready to show to a user.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace grabcut3d
