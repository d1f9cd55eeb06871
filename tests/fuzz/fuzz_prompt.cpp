// Fuzz target: the prompt parser. Any byte string must either parse into valid boxes or throw
// grabcut3d::Error; nothing else (a crash, another exception, a sanitizer report) is allowed.
#include <cstddef>
#include <cstdint>
#include <string>

#include "grabcut3d/error.h"
#include "grabcut3d/prompt_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto boxes = grabcut3d::parsePrompt(text, "fuzz.json");
    // What parses must survive a round trip.
    const auto again = grabcut3d::parsePrompt(grabcut3d::promptToJson(boxes), "again.json");
    if (again.size() != boxes.size()) __builtin_trap();
  } catch (const grabcut3d::Error&) {
  }
  return 0;
}
