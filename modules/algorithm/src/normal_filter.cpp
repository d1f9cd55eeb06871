#include "grabcut3d/algorithm/normal_filter.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

namespace detail {

// Threads meet here, pass after pass (std::barrier is C++20).
class Barrier {
 public:
  explicit Barrier(int parties) : parties_(parties) {}
  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    const long generation = generation_;
    if (++arrived_ == parties_) {
      arrived_ = 0;
      ++generation_;
      changed_.notify_all();
    } else {
      changed_.wait(lock, [&] { return generation_ != generation; });
    }
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  const int parties_;
  int arrived_ = 0;
  long generation_ = 0;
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
  // of their CSR rows), each with the place of its opposite direction: w(n_i, n_j) is symmetric,
  // so each pass computes one exp per undirected link and both ends read it, where the direct
  // sum spent one per link end. The sums keep their order: the same normals, bit for bit.
  std::vector<std::int64_t> row(active.size() + 1, 0);
  std::vector<std::int32_t> other;
  for (std::size_t a = 0; a < active.size(); ++a) {
    const std::int32_t i = active[a];
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
      if (taken[graph.neighbors[k]]) other.push_back(graph.neighbors[k]);
    row[a + 1] = static_cast<std::int64_t>(other.size());
  }
  std::vector<std::int32_t> slot(n, -1);  // node -> its place in `active`
  for (std::size_t a = 0; a < active.size(); ++a) slot[active[a]] = static_cast<std::int32_t>(a);
  std::vector<std::int64_t> opposite(other.size());
  for (std::size_t a = 0; a < active.size(); ++a) {
    const std::int32_t i = active[a];
    for (std::int64_t c = row[a]; c < row[a + 1]; ++c) {
      const std::int32_t j = other[c], b = slot[j];
      if (j < i) continue;  // found from j's side
      // Rows are sorted by neighbour, as the graph's are.
      const auto at = std::lower_bound(other.begin() + row[b], other.begin() + row[b + 1], i);
      opposite[c] = at - other.begin();
      opposite[opposite[c]] = c;
    }
  }

  // Two buffers, read and written by turns: every pass reads the last pass's normals only, so
  // the nodes can be split between threads and each still gets the same sums.
  std::vector<Eigen::Vector3d> buffers[2] = {graph.normals, graph.normals};
  std::vector<double> weight(other.size(), 0.0);
  const double scale = -0.5 / (sigma * sigma);
  // Each undirected link's weight is written by its lower end alone, so no two parts write one.
  auto weigh = [&](const std::vector<Eigen::Vector3d>& normals, std::size_t begin,
                   std::size_t end) {
    for (std::size_t a = begin; a < end; ++a) {
      const std::int32_t i = active[a];
      const Eigen::Vector3d& own = normals[i];
      if (own.isZero()) continue;
      for (std::int64_t c = row[a]; c < row[a + 1]; ++c) {
        const std::int32_t j = other[c];
        if (j < i || normals[j].isZero()) continue;
        // |n_i - n_j|^2 = |n_j - n_i|^2 exactly: both ends get the value they would compute.
        weight[c] = weight[opposite[c]] = std::exp(scale * (own - normals[j]).squaredNorm());
      }
    }
  };
  auto average = [&](const std::vector<Eigen::Vector3d>& normals,
                     std::vector<Eigen::Vector3d>& next, std::size_t begin, std::size_t end) {
    for (std::size_t a = begin; a < end; ++a) {
      const std::int32_t i = active[a];
      const Eigen::Vector3d& own = normals[i];
      if (own.isZero()) {
        next[i] = own;
        continue;
      }
      Eigen::Vector3d sum = graph.areas[i] * own;
      for (std::int64_t c = row[a]; c < row[a + 1]; ++c) {
        const Eigen::Vector3d& neighbour = normals[other[c]];
        if (neighbour.isZero()) continue;
        sum += graph.areas[other[c]] * weight[c] * neighbour;
      }
      const double length = sum.norm();
      next[i] = length > 0.0 && std::isfinite(length) ? Eigen::Vector3d(sum / length) : own;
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
  return buffers[iterations % 2];
}

}  // namespace grabcut3d
