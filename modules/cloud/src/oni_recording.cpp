#include "grabcut3d/oni_recording.h"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>

#include <pcl/common/io.h>
#include <pcl/io/openni2/openni2_device_manager.h>
#include <pcl/io/openni2_grabber.h>

#include "grabcut3d/error.h"
#include "grabcut3d/io.h"

namespace grabcut3d {

namespace {

// The ONI container (OpenNI 2's OniDataRecords): a 24-byte file header, then records of a
// 28-byte header (magic "NIR\0", type, node id, size of header + fields, payload size, undo
// position), all little-endian and packed.
enum RecordType : std::uint32_t {
  kIntProperty = 0x03,
  kGeneralProperty = 0x06,
  kNodeRemoved = 0x07,
  kNodeDataBegin = 0x08,
  kNodeStateReady = 0x09,
  kNewData = 0x0A,
  kEnd = 0x0B,
  kNodeAdded = 0x0D,
  kSeekTable = 0x0E,
};
constexpr std::uint32_t kRecordMagic = 0x0052494E;
constexpr std::uint32_t kCodecUncompressed = 'N' | ('O' << 8) | ('N' << 16) | ('E' << 24);
constexpr std::uint32_t kNodeDepth = 2, kNodeImage = 3;
constexpr std::uint32_t kFps = 30;
constexpr std::uint64_t kFrameMicroseconds = 1000000 / kFps;

/// Bytes of one record: fields are appended, the header is filled when it is written.
class Record {
 public:
  Record(std::uint32_t type, std::uint32_t node, std::uint64_t undo = 0)
      : type_(type), node_(node), undo_(undo) {}
  template <typename T>
  Record& put(const T& value) {
    const auto* bytes = reinterpret_cast<const char*>(&value);
    fields_.insert(fields_.end(), bytes, bytes + sizeof(T));
    return *this;
  }
  Record& putBytes(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const char*>(data);
    fields_.insert(fields_.end(), bytes, bytes + size);
    return *this;
  }
  /// A string field: its size with the terminating 0, then the characters and the 0.
  Record& putString(const std::string& text) {
    put(std::uint32_t(text.size() + 1));
    return putBytes(text.c_str(), text.size() + 1);
  }
  void write(std::ostream& out, const void* payload = nullptr, std::uint32_t payload_size = 0) {
    const std::uint32_t fields_size = std::uint32_t(28 + fields_.size());
    for (const std::uint32_t v : {kRecordMagic, type_, node_, fields_size, payload_size})
      out.write(reinterpret_cast<const char*>(&v), 4);
    out.write(reinterpret_cast<const char*>(&undo_), 8);
    out.write(fields_.data(), std::streamsize(fields_.size()));
    if (payload_size) out.write(static_cast<const char*>(payload), payload_size);
  }

 private:
  std::uint32_t type_, node_;
  std::uint64_t undo_;
  std::vector<char> fields_;
};

Record generalProperty(std::uint32_t node, const std::string& name, const void* data,
                       std::size_t size) {
  Record record(kGeneralProperty, node);
  record.putString(name).put(std::uint32_t(size)).putBytes(data, size);
  return record;
}

Record intProperty(std::uint32_t node, const std::string& name, std::uint64_t value) {
  Record typed(kIntProperty, node);
  typed.putString(name).put(std::uint32_t(sizeof value)).put(value);
  return typed;
}

Record nodeAdded(std::uint32_t type, std::uint32_t node, std::uint32_t frames,
                 std::uint64_t max_timestamp, std::uint64_t seek_table) {
  Record record(kNodeAdded, node);
  record.putString(type == kNodeDepth ? "Depth" : "Image")
      .put(type)
      .put(kCodecUncompressed)
      .put(frames)
      .put(std::uint64_t(0))
      .put(max_timestamp)
      .put(seek_table);
  return record;
}

struct Stream {
  Stream(std::uint32_t node_id, std::uint32_t node_type) : node(node_id), type(node_type) {}
  std::uint32_t node, type;
  std::uint64_t added_position = 0;
  std::vector<std::uint64_t> frame_positions, timestamps;
};

void writeStreamHeader(std::ostream& out, Stream& stream, int width, int height,
                       const PinholeCamera& camera, std::size_t frames) {
  stream.added_position = std::uint64_t(out.tellp());
  nodeAdded(stream.type, stream.node, std::uint32_t(frames), 0, 0).write(out);
  const bool depth = stream.type == kNodeDepth;
  char device[256] = "grabcut3d generated capture";
  generalProperty(stream.node, "oniOriginalDevice", device, sizeof device).write(out);
  intProperty(stream.node, "oniRequiredFrameSize", std::uint64_t(width) * height * (depth ? 2 : 3))
      .write(out);
  intProperty(stream.node, "xnIsGenerating", 1).write(out);
  if (depth) intProperty(stream.node, "xnDeviceMaxDepth", 10000).write(out);
  intProperty(stream.node, "xnSupportedMapOutputModesCount", 1).write(out);
  const std::uint32_t mode[3] = {std::uint32_t(width), std::uint32_t(height), kFps};
  generalProperty(stream.node, "xnSupportedMapOutputModes", mode, sizeof mode).write(out);
  generalProperty(stream.node, "xnMapOutputMode", mode, sizeof mode).write(out);
  // OpenNI 1's XnSupportedPixelFormats bit field: grayscale 16 (bit 3) or RGB24 (bit 0).
  const std::uint32_t supported = depth ? 0x8 : 0x1;
  generalProperty(stream.node, "xnSupportedPixelFormats", &supported, sizeof supported).write(out);
  intProperty(stream.node, "xnPixelFormat", depth ? 4 : 1).write(out);
  intProperty(stream.node, "oniPixelFormat", depth ? 100 : 200).write(out);  // 1 mm / RGB888
  const double fov[2] = {2.0 * std::atan(width / (2.0 * camera.fx)),
                         2.0 * std::atan(height / (2.0 * camera.fy))};
  generalProperty(stream.node, "xnFOV", fov, sizeof fov).write(out);
  // XnCropping {XnBool enabled; XnUInt16 x, y, width, height}, off: the player drops the frames
  // of a stream without a cropping property.
  const std::uint8_t cropping[12] = {};
  intProperty(stream.node, "Cropping", 1).write(out);
  generalProperty(stream.node, "xnCropping", cropping, sizeof cropping).write(out);
}

/// The start of the data, after every node's header: the player reads headers until the first
/// of these, so a node announced after it would not be found on opening.
void writeDataBegin(std::ostream& out, const Stream& stream, std::size_t frames) {
  Record(kNodeStateReady, stream.node).write(out);
  Record data_begin(kNodeDataBegin, stream.node);
  data_begin.put(std::uint32_t(frames)).put(std::uint64_t((frames - 1) * kFrameMicroseconds));
  data_begin.write(out);
}

}  // namespace

void writeOniRecording(const std::string& path, const std::vector<DepthColourFrame>& frames,
                       const PinholeCamera& camera) {
  if (frames.empty()) throw Error(path + ": no frame to record");
  const int width = frames.front().width, height = frames.front().height;
  const std::size_t pixels = std::size_t(width) * height;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (frames[k].width != width || frames[k].height != height ||
        frames[k].depth_mm.size() != pixels || frames[k].rgb.size() != 3 * pixels)
      throw Error(path + ": frame " + std::to_string(k) + " is not a " + std::to_string(width) +
                  " x " + std::to_string(height) + " depth and RGB frame like frame 0");
  }
  writeFileAtomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    std::vector<Stream> streams{{1, kNodeDepth}, {2, kNodeImage}};
    const std::uint64_t max_timestamp = (frames.size() - 1) * kFrameMicroseconds;
    // File header: "NI10", version 1.0.1.0, max timestamp, max node id.
    out.write("NI10", 4);
    const std::uint8_t version[8] = {1, 0, 1, 0, 0, 0, 0, 0};
    out.write(reinterpret_cast<const char*>(version), 8);
    out.write(reinterpret_cast<const char*>(&max_timestamp), 8);
    const std::uint32_t max_node = 2;
    out.write(reinterpret_cast<const char*>(&max_node), 4);
    for (Stream& stream : streams)
      writeStreamHeader(out, stream, width, height, camera, frames.size());
    for (const Stream& stream : streams) writeDataBegin(out, stream, frames.size());
    for (std::size_t k = 0; k < frames.size(); ++k) {
      for (Stream& stream : streams) {
        const std::uint64_t timestamp = k * kFrameMicroseconds;
        const std::uint64_t undo =
            stream.frame_positions.empty() ? 0 : stream.frame_positions.back();
        stream.frame_positions.push_back(std::uint64_t(out.tellp()));
        stream.timestamps.push_back(timestamp);
        Record data(kNewData, stream.node, undo);
        data.put(timestamp).put(std::uint32_t(k + 1));  // frame ids start at 1
        if (stream.type == kNodeDepth) {
          data.write(out, frames[k].depth_mm.data(), std::uint32_t(2 * pixels));
        } else {
          data.write(out, frames[k].rgb.data(), std::uint32_t(3 * pixels));
        }
      }
    }
    for (Stream& stream : streams) {
      Record(kNodeRemoved, stream.node, stream.added_position).write(out);
      const std::uint64_t seek_table = std::uint64_t(out.tellp());
      // Entries {timestamp, configuration id, position}, an empty one first (frames start at 1).
      std::vector<char> table;
      auto entry = [&](std::uint64_t timestamp, std::uint32_t configuration, std::uint64_t at) {
        const char* t = reinterpret_cast<const char*>(&timestamp);
        const char* c = reinterpret_cast<const char*>(&configuration);
        const char* p = reinterpret_cast<const char*>(&at);
        table.insert(table.end(), t, t + 8);
        table.insert(table.end(), c, c + 4);
        table.insert(table.end(), p, p + 8);
      };
      entry(0, 0, 0);
      for (std::size_t k = 0; k < frames.size(); ++k)
        entry(stream.timestamps[k], 0, stream.frame_positions[k]);
      Record(kSeekTable, stream.node).write(out, table.data(), std::uint32_t(table.size()));
      // The node record again, in place, now with its frame count and seek table.
      const auto end = out.tellp();
      out.seekp(std::streamoff(stream.added_position));
      nodeAdded(stream.type, stream.node, std::uint32_t(frames.size()), max_timestamp, seek_table)
          .write(out);
      out.seekp(end);
    }
    Record(kEnd, 0).write(out);
    if (!out) throw Error(path + ": cannot be written");
  });
}

void playOpenNI2(const std::string& source, const OpenNI2FrameCallback& each) {
  using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;
  const std::string name = source.empty() ? "openni2:" : source;
  const bool file = !source.empty() && std::filesystem::exists(source);
  if (!file && source.size() > 4 && source.substr(source.size() - 4) == ".oni")
    requireReadableFile(source);  // a recording that is not there: say so, not "no device"
  if (!file) {
    // Recordings played earlier in the process stay in OpenNI's device list: only the others
    // are devices.
    std::size_t devices = 0;
    const auto uris =
        pcl::io::openni2::OpenNI2DeviceManager::getInstance()->getConnectedDeviceURIs();
    for (const std::string& uri : *uris)
      devices += uri.size() < 4 || uri.substr(uri.size() - 4) != ".oni";
    if (devices == 0)
      throw Error(name + ": no OpenNI2 device is attached (connect a Kinect-class sensor, or " +
                  "give an .oni recording)");
  }
  // What the grabber's threads hand over. The callbacks share it, so a callback still under way
  // when playOpenNI2 returns finds it alive.
  struct Handover {
    std::mutex mutex;
    std::condition_variable arrived;
    std::map<std::uint32_t, pcl::PointCloud<pcl::PointXYZ>::Ptr> depths;
    std::map<std::uint32_t, std::vector<unsigned char>> colours;
    std::uint32_t next = 0;
    bool open = true;  // false once the frames are no longer wanted
    bool file = false;
    // A recording is played in a loop by the OniFile driver and may skip a frame on a pass, so
    // frames are kept by id, at most kAhead ahead of the next one to hand out; a frame missed
    // or dropped comes again on the next pass. Live frames are handed out as they come.
    bool wanted(std::uint32_t id, std::size_t held) const {
      constexpr std::uint32_t kAhead = 16;
      return open && (file ? id >= next && id < next + kAhead : held < kAhead);
    }
  };
  auto handover = std::make_shared<Handover>();
  handover->file = file;
  handover->next = file ? 1 : 0;  // recorded frame ids run from 1
  // The grabber is stopped at the end but never destroyed: destroying PCL's OpenNI2Grabber
  // after playing a recording aborts now and then inside OpenNI2Device::shutdown (a double free
  // in libOpenNI2 while the OniFile player thread runs, about one run in twenty here). A stopped
  // player idles (it reads nothing while no stream is started); the few kilobytes are kept.
  pcl::io::OpenNI2Grabber* grabber = nullptr;
  try {
    grabber = new pcl::io::OpenNI2Grabber(source);
  } catch (const pcl::IOException& error) {
    const std::string what = error.detailedMessage();
    if (!file && what.find("No devices connected") != std::string::npos)
      throw Error(name + ": no OpenNI2 device is attached (connect a Kinect-class sensor, or " +
                  "give an .oni recording)");
    throw Error(name + ": OpenNI2 cannot open it: " + what);
  }
  struct StopAtExit {
    pcl::io::OpenNI2Grabber* grabber;
    std::shared_ptr<Handover> handover;
    ~StopAtExit() {
      {
        std::lock_guard<std::mutex> lock(handover->mutex);
        handover->open = false;
      }
      try {
        grabber->stop();
      } catch (const pcl::PCLException&) {
        // Stopping is best effort: the frames are no longer read anyway.
      }
    }
  } stop_at_exit{grabber, handover};
  const auto device = grabber->getDevice();
  const std::size_t expected = file ? std::size_t(std::max(0, device->getDepthFrameCount())) : 0;
  const bool colour = device->hasColorSensor();
  // The points from PCL's depth conversion and the colours from the image stream, paired by
  // frame id (PCL's own RGB-D synchroniser holds the last pair of a recording back for good).
  // Images are copied at once: their buffers are OpenNI's.
  using Image = pcl::io::openni2::Image;
  std::function<void(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr&)> on_depth =
      [handover](const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud) {
        std::lock_guard<std::mutex> lock(handover->mutex);
        const std::uint32_t id = cloud->header.seq;
        if (!handover->wanted(id, handover->depths.size()) || handover->depths.count(id)) return;
        handover->depths[id] = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(*cloud);
        handover->arrived.notify_all();
      };
  std::function<void(const Image::Ptr&)> on_image = [handover](const Image::Ptr& image) {
    const std::uint32_t id = image->getFrameID();
    {
      std::lock_guard<std::mutex> lock(handover->mutex);
      if (!handover->wanted(id, handover->colours.size()) || handover->colours.count(id)) return;
    }
    std::vector<unsigned char> rgb(std::size_t(3) * image->getWidth() * image->getHeight());
    image->fillRGB(image->getWidth(), image->getHeight(), rgb.data());
    std::lock_guard<std::mutex> lock(handover->mutex);
    handover->colours[id] = std::move(rgb);
    handover->arrived.notify_all();
  };
  try {
    grabber->registerCallback(on_depth);
    if (colour) grabber->registerCallback(on_image);
    grabber->start();
  } catch (const pcl::PCLException& error) {
    throw Error(name + ": OpenNI2 cannot play it: " + error.detailedMessage());
  }
  // Long enough for a looping recording to come round again.
  const auto timeout = std::chrono::milliseconds(file ? 5000 + 2 * 1000 * expected / 30 : 30000);
  std::size_t frame = 0;
  bool timed_out = false;
  while (!file || frame < expected) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr depth;
    std::vector<unsigned char> rgb;
    {
      Handover& h = *handover;
      std::unique_lock<std::mutex> lock(h.mutex);
      auto ready = [&] { return file ? h.depths.count(h.next) > 0 : !h.depths.empty(); };
      if (!h.arrived.wait_for(lock, timeout, ready)) {
        timed_out = true;  // the stream has ended
        break;
      }
      const auto first = file ? h.depths.find(h.next) : h.depths.begin();
      const std::uint32_t id = first->first;
      depth = first->second;
      if (colour)
        h.arrived.wait_for(lock, std::chrono::seconds(1), [&] { return h.colours.count(id); });
      if (h.colours.count(id)) rgb = std::move(h.colours[id]);
      h.depths.erase(h.depths.begin(), h.depths.upper_bound(id));
      h.colours.erase(h.colours.begin(), h.colours.upper_bound(id));
      h.next = id + 1;
    }
    Cloud cloud;
    pcl::copyPointCloud(*depth, cloud);
    const bool coloured = rgb.size() == std::size_t(3) * cloud.size();
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      auto& p = cloud[i];
      p.a = 255;
      p.r = coloured ? rgb[3 * i] : 0, p.g = coloured ? rgb[3 * i + 1] : 0;
      p.b = coloured ? rgb[3 * i + 2] : 0;
    }
    PinholeCamera camera;
    camera.width = int(cloud.width), camera.height = int(cloud.height);
    camera.fx = camera.fy = device->getDepthFocalLength();
    camera.cx = (camera.width - 1) / 2.0, camera.cy = (camera.height - 1) / 2.0;
    if (!each(frame++, cloud, camera)) break;
  }
  if (timed_out && file && frame > 0)
    std::cerr << name << ": OpenNI2 delivered " << frame << " of " << expected << " frames\n";
  if (frame == 0) throw Error(name + ": OpenNI2 delivered no frame");
}

}  // namespace grabcut3d
