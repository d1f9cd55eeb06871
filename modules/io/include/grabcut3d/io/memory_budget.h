#pragma once

#include <cstdint>
#include <string>

namespace grabcut3d {

/// Bytes this process may still allocate, as far as the system says: the smallest of
/// MemAvailable + SwapFree (/proc/meminfo), the cgroup's memory.max minus memory.current
/// (containers), and GRABCUT3D_MEMORY_LIMIT (bytes; for users who want a lower cap, and for
/// tests). -1 when none of them can be read.
std::int64_t availableMemoryBytes();

/// Throws Error "<what> needs at least N MiB of memory, but only M MiB are available" when
/// `bytes` exceeds availableMemoryBytes(). Readers call it with a lower bound of what a file
/// will take in memory, before the parser allocates: a file that fits on the disk but not in
/// memory then fails at once with a message, instead of with std::bad_alloc half-way or the
/// kernel's OOM killer after the machine has been paging for minutes.
void requireMemory(const std::string& what, double bytes);

}  // namespace grabcut3d
