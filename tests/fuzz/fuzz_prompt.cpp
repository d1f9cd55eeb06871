// Fuzz target: the prompt parser. Any byte string must either parse into valid boxes (and clicks)
// or throw grabcut3d::Error; nothing else (a crash, another exception, a sanitizer report) is
// allowed.
#include <cstddef>
#include <cstdint>
#include <string>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/io/prompt_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto prompt = grabcut3d::parsePromptWithClicks(text, "fuzz.json");
    // What parses must survive a round trip, the clicks included.
    const auto again = grabcut3d::parsePromptWithClicks(
        grabcut3d::promptToJson(prompt.boxes, prompt.clicks), "again.json");
    if (again.boxes.size() != prompt.boxes.size() || again.clicks.size() != prompt.clicks.size())
      __builtin_trap();
  } catch (const grabcut3d::Error&) {
  }
  return 0;
}
