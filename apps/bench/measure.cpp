#include "measure.h"

#include <fcntl.h>
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace grabcut3d::bench {

void Buffer::putStages(const StageTimings& stages) {
  put<std::uint64_t>(stages.size());
  for (const auto& [name, seconds] : stages) {
    putString(name);
    put<double>(seconds);
  }
}

std::string Buffer::getString() {
  const auto size = get<std::uint64_t>();
  need(size);
  std::string text = data_.substr(read_, size);
  read_ += size;
  return text;
}

StageTimings Buffer::getStages() {
  StageTimings stages(get<std::uint64_t>());
  for (auto& [name, seconds] : stages) {
    name = getString();
    seconds = get<double>();
  }
  return stages;
}

void Buffer::need(std::size_t bytes) const {
  if (read_ + bytes > data_.size()) throw std::runtime_error("bench: truncated child result");
}

std::int64_t statusBytes(const char* key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  const std::string prefix = std::string(key) + ":";
  while (std::getline(status, line)) {
    if (line.compare(0, prefix.size(), prefix) == 0) {
      std::istringstream fields(line.substr(prefix.size()));
      std::int64_t kib = -1;
      fields >> kib;
      return kib < 0 ? -1 : kib * 1024;
    }
  }
  return -1;
}

namespace {
double cpuSeconds() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

std::int64_t minorFaults() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

bool resetPeak() {
  const int fd = ::open("/proc/self/clear_refs", O_WRONLY);
  if (fd < 0) return false;
  const bool ok = ::write(fd, "5", 1) == 1;
  ::close(fd);
  return ok;
}

void writeAll(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}
}  // namespace

bool peakResetWorks() {
  // Touch 64 MiB, free it, reset: the peak must fall back to about the current RSS.
  const std::size_t size = 64u << 20;
  char* block = static_cast<char*>(::malloc(size));
  for (std::size_t i = 0; i < size; i += 4096) block[i] = 1;
  const std::int64_t high = statusBytes("VmHWM");
  ::free(block);
  releaseFreeMemory();
  if (!resetPeak()) return false;
  const std::int64_t after = statusBytes("VmHWM");
  const std::int64_t rss = statusBytes("VmRSS");
  return high > 0 && after > 0 && after < high - std::int64_t(size / 2) && after <= rss + (1 << 20);
}

void configureAllocator() {
  // A fixed threshold turns off glibc's dynamic one, which would move large blocks into the
  // heap after the first big free and keep them resident.
  ::mallopt(M_MMAP_THRESHOLD, 256 * 1024);
  ::mallopt(M_TRIM_THRESHOLD, 256 * 1024);
}

void releaseFreeMemory() {
  ::malloc_trim(0);
}

void touchPages(const void* data, std::size_t bytes) {
  const auto* bytes_begin = static_cast<const volatile unsigned char*>(data);
  unsigned char sum = 0;
  for (std::size_t offset = 0; offset < bytes; offset += 4096) sum += bytes_begin[offset];
  if (bytes > 0) sum += bytes_begin[bytes - 1];
  (void)sum;
}

ChildRun runInChild(const std::function<void(Buffer&)>& work,
                    const std::function<void()>& prepare) {
  releaseFreeMemory();
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("bench: pipe() failed");
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("bench: fork() failed");
  if (pid == 0) {
    ::close(fds[0]);
    Buffer out;
    try {
      if (prepare) prepare();
      if (!resetPeak()) throw std::runtime_error("cannot write /proc/self/clear_refs");
      const std::int64_t before = statusBytes("VmRSS");
      Buffer payload;
      const std::int64_t faults_start = minorFaults();
      const double cpu_start = cpuSeconds();
      work(payload);
      const double cpu = cpuSeconds() - cpu_start;
      const std::int64_t faults = minorFaults() - faults_start;
      const std::int64_t peak = statusBytes("VmHWM");
      out.put<std::uint8_t>(1);
      out.put<std::int64_t>(before);
      out.put<std::int64_t>(peak - before);
      out.put<double>(cpu);
      out.put<std::int64_t>(faults);
      out.bytes() += payload.bytes();
    } catch (const std::exception& error) {
      out = Buffer();
      out.put<std::uint8_t>(0);
      out.putString(error.what());
    }
    writeAll(fds[1], out.bytes());
    ::close(fds[1]);
    ::_exit(0);  // no destructors or atexit handlers of the parent's state
  }
  ::close(fds[1]);
  ChildRun run;
  std::string& bytes = run.payload.bytes();
  char chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fds[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    bytes.append(chunk, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (bytes.empty()) {
    throw std::runtime_error("bench: the measuring child died (status " + std::to_string(status) +
                             ")");
  }
  if (run.payload.get<std::uint8_t>() == 0) {
    throw std::runtime_error("bench: measuring child: " + run.payload.getString());
  }
  run.rss_before = run.payload.get<std::int64_t>();
  run.peak_working = run.payload.get<std::int64_t>();
  run.cpu_seconds = run.payload.get<double>();
  run.page_faults = run.payload.get<std::int64_t>();
  return run;
}

}  // namespace grabcut3d::bench
