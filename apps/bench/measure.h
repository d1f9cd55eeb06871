// Timing and memory measurement for grabcut3d_bench.
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "grabcut3d/algorithm/stage_timer.h"
#include "grabcut3d/algorithm/stopwatch.h"

namespace grabcut3d::bench {

/// A flat byte buffer to pass a child's results back through a pipe.
class Buffer {
 public:
  template <typename T>
  void put(const T& value) {
    const char* bytes = reinterpret_cast<const char*>(&value);
    data_.append(bytes, sizeof(T));
  }
  void putString(const std::string& text) {
    put<std::uint64_t>(text.size());
    data_.append(text);
  }
  template <typename T>
  void putVector(const std::vector<T>& values) {
    put<std::uint64_t>(values.size());
    data_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  void putStages(const StageTimings& stages);

  template <typename T>
  T get() {
    T value;
    need(sizeof(T));
    std::memcpy(&value, data_.data() + read_, sizeof(T));
    read_ += sizeof(T);
    return value;
  }
  std::string getString();
  template <typename T>
  std::vector<T> getVector() {
    const auto count = get<std::uint64_t>();
    need(count * sizeof(T));
    std::vector<T> values(count);
    std::memcpy(values.data(), data_.data() + read_, count * sizeof(T));
    read_ += count * sizeof(T);
    return values;
  }
  StageTimings getStages();

  std::string& bytes() { return data_; }

 private:
  void need(std::size_t bytes) const;
  std::string data_;
  std::size_t read_ = 0;
};

/// What a measurement in a child process gives back.
struct ChildRun {
  Buffer payload;                 ///< what the work wrote
  std::int64_t rss_before = 0;    ///< bytes resident in the child when the work started
  std::int64_t peak_working = 0;  ///< VmHWM after the work minus rss_before, bytes
  double cpu_seconds = 0.0;       ///< user + system CPU time of the work (getrusage)
  std::int64_t page_faults = 0;   ///< minor page faults during the work (first touches, COW)
};

/// Runs `work` in a forked child process and returns what it wrote, with its peak working
/// memory: the child resets its peak-RSS counter (`echo 5 > /proc/self/clear_refs`, which sets
/// VmHWM to the current VmRSS), reads VmRSS, runs the work, and reads VmHWM. The parent's pages
/// (the loaded mesh) are resident in the child from the start, so the difference is what the
/// work itself allocated and touched. Throws when the child fails (its message is relayed).
/// `prepare`, when given, runs in the child first, outside the measurement (see touchPages).
ChildRun runInChild(const std::function<void(Buffer&)>& work,
                    const std::function<void()>& prepare = {});

/// Reads one byte of every page of [data, data + bytes). A forked child pays a fault the first
/// time it touches each page it inherited (about 6 us per 4 KiB page on this VM: its page
/// tables are built lazily), which a process that loaded the mesh itself has already paid
/// while loading; touching the input before the timer keeps that harness cost out.
void touchPages(const void* data, std::size_t bytes);

/// Returns the parent's free heap to the system (malloc_trim), so that a child's allocations
/// cannot be served from pages already resident, which would hide them from the peak.
void releaseFreeMemory();

/// Fixes glibc's mmap threshold (large blocks are mapped and unmapped, never kept in the heap).
/// Not the default: with glibc's dynamic threshold, as in any process, a large block freed once
/// raises the threshold and later blocks of its size are served from the heap, pages already
/// touched; the children still start from a trimmed heap (releaseFreeMemory), so the working
/// memory they report stays their own.
void configureAllocator();

/// True when /proc/self/clear_refs resets VmHWM on this kernel (checked once at start).
bool peakResetWorks();

/// VmRSS or VmHWM of this process in bytes (-1 if unreadable).
std::int64_t statusBytes(const char* key);

}  // namespace grabcut3d::bench
