#include "grabcut3d/algorithm/normal_filter.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

namespace detail {

// Threads meet here, pass after pass (std::barrier is C++20). A pass over a box region takes
// well under a millisecond, so a thread first spins a few microseconds for its partner (a
// condition variable's wake-up costs tens of microseconds, twice a pass), then sleeps: on a
// shared machine the partner may have lost its core, and spinning would take the core it needs.
class Barrier {
 public:
  explicit Barrier(int parties) : parties_(parties) {}
  void wait() {
    const unsigned generation = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == parties_) {
      arrived_.store(0, std::memory_order_relaxed);
      {
        std::lock_guard<std::mutex> lock(mutex_);             // a sleeper checks under the lock
        generation_.fetch_add(1, std::memory_order_acq_rel);  // publishes every party's writes
      }
      changed_.notify_all();
      return;
    }
    for (int spins = 0; spins < kSpins; ++spins)
      if (generation_.load(std::memory_order_acquire) != generation) return;
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != generation; });
  }

 private:
  static constexpr int kSpins = 4000;
  const int parties_;
  std::atomic<int> arrived_{0};
  std::atomic<unsigned> generation_{0};
  std::mutex mutex_;
  std::condition_variable changed_;
};

}  // namespace detail

std::vector<Eigen::Vector3d> filteredNormals(const SurfaceGraph& graph, int iterations,
                                             double sigma, const NodeMask& box_foreground,
                                             int threads) {
  if (iterations < 0 || !(sigma > 0.0) || !std::isfinite(sigma)) {
    throw Error("normal filter: " + std::to_string(iterations) + " iterations, sigma " +
                std::to_string(sigma) + ": expected iterations >= 0 and a finite sigma > 0");
  }
  const std::int32_t n = graph.numNodes();
  if (!box_foreground.empty() && box_foreground.size() != static_cast<std::size_t>(n))
    throw Error("normal filter: " + std::to_string(box_foreground.size()) +
                " box foreground flags for " + std::to_string(n) + " nodes");
  // F and its one ring: the ends of every link that touches F.
  // Only these take part, as if the graph held nothing else: a box region's graph (F and its
  // ring, box_region.h) then filters exactly as the whole mesh's does.
  std::vector<std::uint8_t> taken(n, box_foreground.empty() ? 1 : 0);
  for (std::int32_t i = 0; !box_foreground.empty() && i < n; ++i) {
    if (!box_foreground[i]) continue;
    taken[i] = 1;
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
      taken[graph.neighbors[k]] = 1;
  }
  std::vector<std::int32_t> active;
  for (std::int32_t i = 0; i < n; ++i)
    if (taken[i]) active.push_back(i);

  // The links between taken nodes, listed per active node in the graph's order (a compact copy
  // of their CSR rows, by place in `active`: the passes read and write contiguous arrays), each
  // with the place of its opposite direction: w(n_i, n_j) is symmetric, so each pass computes
  // one exp per undirected link and both ends read it, where the direct sum spent one per link
  // end. The sums keep their order: the same normals, bit for bit.
  std::vector<std::int32_t> slot(n, -1);  // node -> its place in `active`
  for (std::size_t a = 0; a < active.size(); ++a) slot[active[a]] = static_cast<std::int32_t>(a);
  std::vector<std::int64_t> row(active.size() + 1, 0);
  std::vector<std::int32_t> other;  // places, ascending within a row as the graph's nodes are
  for (std::size_t a = 0; a < active.size(); ++a) {
    const std::int32_t i = active[a];
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
      if (taken[graph.neighbors[k]]) other.push_back(slot[graph.neighbors[k]]);
    row[a + 1] = static_cast<std::int64_t>(other.size());
  }
  std::vector<std::int64_t> opposite(other.size());
  for (std::size_t a = 0; a < active.size(); ++a) {
    const auto self = static_cast<std::int32_t>(a);
    for (std::int64_t c = row[a]; c < row[a + 1]; ++c) {
      const std::int32_t b = other[c];
      if (b < self) continue;  // found from b's side
      const auto at = std::lower_bound(other.begin() + row[b], other.begin() + row[b + 1], self);
      opposite[c] = at - other.begin();
      opposite[opposite[c]] = c;
    }
  }
  std::vector<double> area(active.size());
  std::vector<std::uint8_t> zero(active.size());  // a zero normal stays zero, a unit one unit
  // Two buffers, read and written by turns: every pass reads the last pass's normals only, so
  // the nodes can be split between threads and each still gets the same sums.
  std::vector<Eigen::Vector3d> buffers[2];
  buffers[0].resize(active.size());
  for (std::size_t a = 0; a < active.size(); ++a) {
    area[a] = graph.areas[active[a]];
    buffers[0][a] = graph.normals[active[a]];
    zero[a] = buffers[0][a].isZero();
  }
  buffers[1] = buffers[0];
  std::vector<double> weight(other.size(), 0.0);
  const double scale = -0.5 / (sigma * sigma);
  // Each undirected link's weight is written by its lower end alone, so no two parts write one.
  auto weigh = [&](const std::vector<Eigen::Vector3d>& normals, std::size_t begin,
                   std::size_t end) {
    for (std::size_t a = begin; a < end; ++a) {
      if (zero[a]) continue;
      const Eigen::Vector3d& own = normals[a];
      for (std::int64_t c = row[a]; c < row[a + 1]; ++c) {
        const std::size_t b = other[c];
        if (b < a || zero[b]) continue;
        // |n_i - n_j|^2 = |n_j - n_i|^2 exactly: both ends get the value they would compute.
        weight[c] = weight[opposite[c]] = std::exp(scale * (own - normals[b]).squaredNorm());
      }
    }
  };
  auto average = [&](const std::vector<Eigen::Vector3d>& normals,
                     std::vector<Eigen::Vector3d>& next, std::size_t begin, std::size_t end) {
    for (std::size_t a = begin; a < end; ++a) {
      const Eigen::Vector3d& own = normals[a];
      if (zero[a]) {
        next[a] = own;
        continue;
      }
      Eigen::Vector3d sum = area[a] * own;
      for (std::int64_t c = row[a]; c < row[a + 1]; ++c) {
        const std::size_t b = other[c];
        if (zero[b]) continue;
        sum += area[b] * weight[c] * normals[b];
      }
      const double length = sum.norm();
      next[a] = length > 0.0 && std::isfinite(length) ? Eigen::Vector3d(sum / length) : own;
    }
  };
  auto passes = [&](std::size_t begin, std::size_t end, const std::function<void()>& wait) {
    for (int pass = 0; pass < iterations; ++pass) {
      const std::vector<Eigen::Vector3d>& normals = buffers[pass % 2];
      weigh(normals, begin, end);
      wait();  // every weight of the pass is written before any is read
      average(normals, buffers[(pass + 1) % 2], begin, end);
      wait();  // and every normal before the next pass reads them
    }
  };
  const std::size_t count = active.size();
  if (threads >= 2 && count >= kParallelNormalFilterNodes &&
      std::thread::hardware_concurrency() >= 2) {
    detail::Barrier barrier(2);
    const std::function<void()> wait = [&] { barrier.wait(); };
    std::thread second([&] { passes(count / 2, count, wait); });
    passes(0, count / 2, wait);
    second.join();
  } else {
    passes(0, count, [] {});
  }
  std::vector<Eigen::Vector3d> normals = graph.normals;
  const std::vector<Eigen::Vector3d>& filtered = buffers[iterations % 2];
  for (std::size_t a = 0; a < active.size(); ++a) normals[active[a]] = filtered[a];
  return normals;
}

}  // namespace grabcut3d
