#include "oni_playback.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

#include <pcl/io/openni2_grabber.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/stopwatch.h"
#include "grabcut3d/cloud/oni_recording.h"
#include "grabcut3d/io/mesh_io.h"
#include "report.h"

namespace grabcut3d::bench {

namespace {

/// The points of a frame, summed in order: equal sums for equal clouds (the same floats added
/// in the same order), a different sum for any frame of a moving camera.
template <typename Cloud>
double pointSum(const Cloud& cloud) {
  double sum = 0.0;
  for (const auto& p : cloud.points)
    if (std::isfinite(p.z)) sum += double(p.x) + 3.0 * double(p.y) + 7.0 * double(p.z);
  return sum;
}

std::vector<double> playWithOurs(const std::string& path) {
  std::vector<double> sums;
  playOpenNI2(path, [&](std::size_t, const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                        const PinholeCamera&) {
    sums.push_back(pointSum(cloud));
    return true;
  });
  return sums;
}

/// Frame ids from 1, as the recording numbers them; empty if not all came within a minute. The
/// grabber is stopped but not destroyed (playDevice in oni_recording.cpp says why).
std::vector<double> playWithPclGrabber(const std::string& path, std::size_t frames) {
  struct Shared {
    std::mutex mutex;
    std::condition_variable arrived;
    std::map<std::uint32_t, double> sums;
  };
  auto shared = std::make_shared<Shared>();
  auto* grabber = new pcl::io::OpenNI2Grabber(path);
  std::function<void(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr&)> on_depth =
      [shared](const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud) {
        const double sum = pointSum(*cloud);
        std::lock_guard<std::mutex> lock(shared->mutex);
        shared->sums.emplace(cloud->header.seq, sum);
        shared->arrived.notify_all();
      };
  grabber->registerCallback(on_depth);
  grabber->start();
  bool complete = false;
  {
    std::unique_lock<std::mutex> lock(shared->mutex);
    complete = shared->arrived.wait_for(lock, std::chrono::seconds(60), [&] {
      for (std::uint32_t id = 1; id <= frames; ++id)
        if (!shared->sums.count(id)) return false;
      return true;
    });
  }
  grabber->stop();
  std::vector<double> sums;
  std::lock_guard<std::mutex> lock(shared->mutex);
  for (std::uint32_t id = 1; complete && id <= frames; ++id) sums.push_back(shared->sums[id]);
  return sums;
}

}  // namespace

bool benchOniPlayback(const std::string& path, int repeat, const std::string& out) {
  requireReadableFile(path);
  // Ours first: a recording the grabber has opened stays open in this process, and OpenNI hands
  // the same device, mid-loop, to a later open of the same file.
  const std::vector<double> ours_sums = playWithOurs(path);
  const std::size_t frames = ours_sums.size();
  double ours = 1e300, pcl_seconds = 1e300;
  bool ours_stable = true;
  for (int r = 0; r < repeat; ++r) {
    Stopwatch watch;
    ours_stable = ours_stable && playWithOurs(path) == ours_sums;
    ours = std::min(ours, watch.lap());
  }
  const std::vector<double> pcl_sums = playWithPclGrabber(path, frames);
  const bool complete = pcl_sums.size() == frames;
  const bool same = complete && ours_stable && pcl_sums == ours_sums;
  for (int r = 0; r < repeat && complete; ++r) {
    Stopwatch watch;
    playWithPclGrabber(path, frames);
    pcl_seconds = std::min(pcl_seconds, watch.lap());
  }
  std::ostringstream md;
  md << "| frames | recorded s (30 fps) | playOpenNI2 ms | ms / frame | OpenNI2Grabber ms | ms / "
        "frame | grabber / ours | same points |\n| ---: | ---: | ---: | ---: | ---: | ---: | ---: "
        "| :---: |\n";
  md << "| " << frames << " | " << fixed(frames / 30.0, 2) << " | ";
  if (complete) {
    md << fixed(ours * 1e3, 1) << " | " << fixed(ours * 1e3 / frames, 2) << " | "
       << fixed(pcl_seconds * 1e3, 1) << " | " << fixed(pcl_seconds * 1e3 / frames, 2) << " | "
       << fixed(pcl_seconds / ours, 1) << "× | " << (same ? "yes" : "**no**") << " |\n";
  } else {
    md << "– | – | **the grabber did not deliver every frame within 60 s** | – | – | – |\n";
  }
  md << "\n`" << path << "`, minimum of " << repeat
     << " repetitions in this process, the file in the page cache (read just before). Each play "
        "converts every depth frame to an organized cloud (the grabber: its PointXYZ callback, "
        "until every frame id has come once, on whatever pass of its loop).\n";
  writeTextFileAtomically(out + "/oni_playback.md", md.str());
  std::cout << "\n" << md.str() << std::flush;
  return same;
}

}  // namespace grabcut3d::bench
