#include "grabcut3d/io/memory_budget.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

namespace {

// A /proc/meminfo field in bytes, -1 if absent.
std::int64_t meminfoBytes(const std::string& key) {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, key.size() + 1, key + ":") != 0) continue;
    std::istringstream fields(line.substr(key.size() + 1));
    std::int64_t kib = -1;
    fields >> kib;
    return kib >= 0 ? kib * 1024 : -1;
  }
  return -1;
}

// The first number in a file ("max" or unreadable: -1).
std::int64_t fileNumber(const std::string& path) {
  std::ifstream in(path);
  std::int64_t value = -1;
  if (!(in >> value)) return -1;
  return value;
}

void lower(std::int64_t& bound, std::int64_t candidate) {
  if (candidate >= 0 && (bound < 0 || candidate < bound)) bound = candidate;
}

// Bytes, KiB or MiB, whichever reads best; rounded up, since the figures are bounds.
std::string readableBytes(double bytes) {
  std::ostringstream out;
  if (bytes < 10240.0) {
    out << static_cast<long long>(std::ceil(bytes)) << " bytes";
  } else if (bytes < 10485760.0) {
    out << static_cast<long long>(std::ceil(bytes / 1024.0)) << " KiB";
  } else {
    out << static_cast<long long>(std::ceil(bytes / 1048576.0)) << " MiB";
  }
  return out.str();
}

}  // namespace

std::int64_t availableMemoryBytes() {
  std::int64_t available = -1;
  const std::int64_t memory = meminfoBytes("MemAvailable");
  if (memory >= 0) available = memory + std::max<std::int64_t>(meminfoBytes("SwapFree"), 0);
  const std::int64_t cgroup_max = fileNumber("/sys/fs/cgroup/memory.max");
  const std::int64_t cgroup_used = fileNumber("/sys/fs/cgroup/memory.current");
  if (cgroup_max >= 0 && cgroup_used >= 0)
    lower(available, std::max<std::int64_t>(cgroup_max - cgroup_used, 0));
  if (const char* limit = std::getenv("GRABCUT3D_MEMORY_LIMIT")) {
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(limit, &end, 10);
    if (errno != 0 || end == limit || *end != '\0' || value < 0)
      throw Error(std::string("GRABCUT3D_MEMORY_LIMIT: expected a number of bytes, got '") + limit +
                  "'");
    lower(available, value);
  }
  return available;
}

void requireMemory(const std::string& what, double bytes) {
  const std::int64_t available = availableMemoryBytes();
  if (available >= 0 && bytes > double(available)) {
    throw Error(what + " needs at least " + readableBytes(bytes) + " of memory, but only " +
                readableBytes(double(available)) + " are available");
  }
}

}  // namespace grabcut3d
