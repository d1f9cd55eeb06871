// The memory budget the readers check before they allocate: the system's figure, lowered by
// GRABCUT3D_MEMORY_LIMIT, and requireMemory's message.

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/io/memory_budget.h"

namespace grabcut3d {
namespace {

struct LimitGuard {
  explicit LimitGuard(const char* value) { ::setenv("GRABCUT3D_MEMORY_LIMIT", value, 1); }
  ~LimitGuard() { ::unsetenv("GRABCUT3D_MEMORY_LIMIT"); }
};

TEST(MemoryBudget, TheSystemReportsSomeMemory) {
  ::unsetenv("GRABCUT3D_MEMORY_LIMIT");
  const std::int64_t available = availableMemoryBytes();
  ASSERT_GT(available, 0) << "/proc/meminfo should be readable on Linux";
  EXPECT_NO_THROW(requireMemory("a small array", 1024.0));
}

TEST(MemoryBudget, TheLimitLowersTheBudget) {
  LimitGuard limit("10485760");  // 10 MiB
  EXPECT_EQ(availableMemoryBytes(), 10485760);
  EXPECT_NO_THROW(requireMemory("nine MiB", 9.0 * 1048576));
  try {
    requireMemory("scene.obj: reading it", 20.0 * 1048576);
    FAIL() << "20 MiB fit a budget of 10 MiB";
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what()),
              "scene.obj: reading it needs at least 20 MiB of memory, but only 10 MiB are "
              "available");
  }
}

TEST(MemoryBudget, AMalformedLimitIsAnError) {
  LimitGuard limit("lots");
  EXPECT_THROW(availableMemoryBytes(), Error);
}

}  // namespace
}  // namespace grabcut3d
