#include "grabcut3d/cloud/oni_recording.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include <OpenNI.h>
#include <pcl/common/io.h>
#include <pcl/io/openni2/openni2_device_manager.h>
#include <pcl/io/openni2_grabber.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/cloud/frame_pairing.h"
#include "grabcut3d/io/mesh_io.h"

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
    return putBytes(&value, sizeof(T));
  }
  Record& putBytes(const void* data, std::size_t size) {
    // resize + memcpy, not insert: GCC 12 warns falsely (-Wnonnull) on vector<char>::insert.
    const std::size_t at = fields_.size();
    fields_.resize(at + size);
    std::memcpy(fields_.data() + at, data, size);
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
  const bool colour = !frames.front().rgb.empty();
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (frames[k].width != width || frames[k].height != height ||
        frames[k].depth_mm.size() != pixels || frames[k].rgb.size() != (colour ? 3 * pixels : 0))
      throw Error(path + ": frame " + std::to_string(k) + " is not a " + std::to_string(width) +
                  " x " + std::to_string(height) + (colour ? " depth and RGB" : " depth-only") +
                  " frame like frame 0");
  }
  writeFileAtomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    std::vector<Stream> streams{{1, kNodeDepth}};
    if (colour) streams.emplace_back(2, kNodeImage);
    const std::uint64_t max_timestamp = (frames.size() - 1) * kFrameMicroseconds;
    // File header: "NI10", version 1.0.1.0, max timestamp, max node id.
    out.write("NI10", 4);
    const std::uint8_t version[8] = {1, 0, 1, 0, 0, 0, 0, 0};
    out.write(reinterpret_cast<const char*>(version), 8);
    out.write(reinterpret_cast<const char*>(&max_timestamp), 8);
    const std::uint32_t max_node = std::uint32_t(streams.size());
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

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;

Error noDevice(const std::string& name) {
  // "openni2:" names itself with its colon; a device URI gets one.
  const std::string named = !name.empty() && name.back() == ':' ? name : name + ":";
  return Error(named + " no OpenNI2 device is attached (connect a Kinect-class sensor, or give " +
               "an .oni recording)");
}

/// OpenNI's last error, without the tabs and line ends it wraps it in.
std::string openniError() {
  std::string text = openni::OpenNI::getExtendedError();
  std::replace(text.begin(), text.end(), '\t', ' ');
  std::replace(text.begin(), text.end(), '\n', ' ');
  const auto first = text.find_first_not_of(' '), last = text.find_last_not_of(' ');
  return first == std::string::npos ? "no reason given" : text.substr(first, last - first + 1);
}

/// The camera PCL's OpenNI2 grabber back-projects with: one focal length for both axes and the
/// principal point at the image centre.
PinholeCamera depthCamera(int width, int height, double focal_length) {
  PinholeCamera camera;
  camera.width = width, camera.height = height;
  camera.fx = camera.fy = focal_length;
  camera.cx = (width - 1) / 2.0, camera.cy = (height - 1) / 2.0;
  return camera;
}

/// Colours the points from RGB888 `rgb` (one triple per point), or black where it is empty.
void paint(Cloud& cloud, const std::vector<unsigned char>& rgb) {
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    auto& p = cloud[i];
    p.a = 255;
    p.r = rgb.empty() ? 0 : rgb[3 * i], p.g = rgb.empty() ? 0 : rgb[3 * i + 1];
    p.b = rgb.empty() ? 0 : rgb[3 * i + 2];
  }
}

/// An organized cloud from depth in units of `metres_per_unit` (0: no return) and RGB888 colours
/// (black where `rgb` is empty), with the arithmetic of pcl::io::OpenNI2Grabber's conversion so
/// that the points are the ones the grabber gives.
Cloud organizedCloud(const std::uint16_t* depth, const std::vector<unsigned char>& rgb,
                     float metres_per_unit, const PinholeCamera& camera) {
  Cloud cloud(std::uint32_t(camera.width), std::uint32_t(camera.height));
  cloud.is_dense = false;
  const float inverse_focal = 1.0f / float(camera.fx);
  const float cx = float(camera.cx), cy = float(camera.cy);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0, i = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u, ++i) {
      auto& p = cloud[std::size_t(i)];
      if (depth[i] == 0) {
        p.x = p.y = p.z = nan;
      } else {
        p.z = float(depth[i]) * metres_per_unit;
        p.x = (float(u) - cx) * p.z * inverse_focal;
        p.y = (float(v) - cy) * p.z * inverse_focal;
      }
    }
  }
  paint(cloud, rgb);
  return cloud;
}

/// A recording, read with OpenNI2 itself in the OniFile driver's manual playback mode: the player
/// reads the next record only when asked, so every frame is read once, in order, as fast as the
/// caller takes them, and nothing is read while the caller works. PCL's grabber plays a
/// recording in real time and in a loop on the driver's threads; the loop rewrites the stream
/// properties on every pass, and reads of them from other threads (the grabber reads the focal
/// length for each frame) do not take the lock the writes hold: helgrind shows the races, and a
/// CI run crashed on the second frame of a recording.
void playRecording(const std::string& path, const OpenNI2FrameCallback& each,
                   OpenNI2Playback& options) {
  if (openni::OpenNI::initialize() != openni::STATUS_OK)
    throw Error(path + ": OpenNI2 cannot start: " + openniError());
  struct Playback {
    openni::Device device;
    openni::VideoStream depth, colour;
    ~Playback() {
      depth.stop(), colour.stop();
      depth.destroy(), colour.destroy();
      device.close();
    }
  } playback;
  if (playback.device.open(path.c_str()) != openni::STATUS_OK)
    throw Error(path + ": OpenNI2 cannot open it: " + openniError());
  openni::PlaybackControl* control = playback.device.getPlaybackControl();
  if (control == nullptr) throw Error(path + ": OpenNI2 opened it, but not as a recording");
  // Repeat on, although every frame is read once: with it off, OniFile's player thread crashes
  // now and then at the end of the file (the recording tests' process, run 30 times: 4 and 7
  // crashes in two tries; 80 runs with it on: none). A frame index that goes back means the
  // player started over: the recording held fewer frames than it says.
  control->setRepeatEnabled(true);
  control->setSpeed(-1.0f);  // manual: one record per request
  openni::VideoStream &depth = playback.depth, &colour = playback.colour;
  if (!playback.device.hasSensor(openni::SENSOR_DEPTH) ||
      depth.create(playback.device, openni::SENSOR_DEPTH) != openni::STATUS_OK)
    throw Error(path + ": the recording has no depth stream");
  const openni::VideoMode mode = depth.getVideoMode();
  const int width = mode.getResolutionX(), height = mode.getResolutionY();
  float metres_per_unit = 0.001f;
  if (mode.getPixelFormat() == openni::PIXEL_FORMAT_DEPTH_100_UM)
    metres_per_unit = 0.0001f;
  else if (mode.getPixelFormat() != openni::PIXEL_FORMAT_DEPTH_1_MM)
    throw Error(path + ": depth pixel format " + std::to_string(int(mode.getPixelFormat())) +
                "; expected depth in 1 mm or 100 um steps");
  // PCL's OpenNI2Device::getDepthFocalLength, in its float arithmetic.
  const float focal_length =
      float(width) / (2.0f * std::tan(depth.getHorizontalFieldOfView() / 2.0f));
  if (width <= 0 || height <= 0 || !std::isfinite(focal_length) || focal_length <= 0)
    throw Error(path + ": the depth stream has no usable size or field of view (" +
                std::to_string(width) + " x " + std::to_string(height) + ")");
  const PinholeCamera camera = depthCamera(width, height, focal_length);
  const int depth_frames = control->getNumberOfFrames(depth);
  // Colour only where it matches the depth pixel for pixel (a registered recording).
  bool has_colour = playback.device.hasSensor(openni::SENSOR_COLOR) &&
                    colour.create(playback.device, openni::SENSOR_COLOR) == openni::STATUS_OK;
  if (has_colour) {
    const openni::VideoMode colour_mode = colour.getVideoMode();
    has_colour = colour_mode.getResolutionX() == width && colour_mode.getResolutionY() == height &&
                 colour_mode.getPixelFormat() == openni::PIXEL_FORMAT_RGB888;
    if (!has_colour) {
      std::cerr << path << ": the colour stream (" << colour_mode.getResolutionX() << " x "
                << colour_mode.getResolutionY() << ") is not RGB888 at the depth's " << width
                << " x " << height << ": the points are black\n";
      colour.destroy();
    }
  }
  const int colour_frames = has_colour ? control->getNumberOfFrames(colour) : 0;
  if (depth.start() != openni::STATUS_OK || (has_colour && colour.start() != openni::STATUS_OK))
    throw Error(path + ": OpenNI2 cannot play it: " + openniError());

  // Records come in time order, depth and colour interleaved: each depth frame goes with the
  // colour frame nearest in time, so one of each is held.
  NearestFramePairing pairing;
  std::vector<std::uint16_t> pending_depth;
  std::uint64_t pending_time = 0;
  std::vector<unsigned char> last_colour;
  int depth_read = 0, colour_read = 0, last_index[2] = {-1, -1};
  std::size_t handed = 0;
  bool wanted = true;
  // Real time: depth frame k is due at its timestamp after the first frame's, on the clock
  // started when the first is handed over.
  const double frame_period = 1.0 / std::max(1, mode.getFps());
  std::chrono::steady_clock::time_point clock_start;
  std::uint64_t first_time = 0;
  auto hand = [&](const std::vector<unsigned char>& rgb) {
    const std::size_t index = options.frames_delivered++;
    if (options.real_time) {
      if (index == 0) {
        clock_start = std::chrono::steady_clock::now();
        first_time = pending_time;
      }
      const double due = 1e-6 * double(pending_time - first_time);
      const double now =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
      if (now >= due + frame_period) {
        ++options.frames_skipped;  // the next frame has come: this one is gone
        return;
      }
      if (now < due) std::this_thread::sleep_for(std::chrono::duration<double>(due - now));
    }
    Cloud cloud = organizedCloud(pending_depth.data(), rgb, metres_per_unit, camera);
    cloud.header.seq = std::uint32_t(index);
    cloud.header.stamp = pending_time;
    ++handed;
    wanted = each(index, cloud, camera);
  };
  openni::VideoStream* streams[2] = {&depth, &colour};
  while (wanted && (depth_read < depth_frames || pairing.waiting())) {
    if (pairing.waiting() && colour_read >= colour_frames) {
      pairing.end();
      hand(last_colour);  // no colour frame is left to come
      continue;
    }
    int ready = -1;
    if (openni::OpenNI::waitForAnyStream(streams, has_colour ? 2 : 1, &ready, 5000) !=
        openni::STATUS_OK)
      break;  // the recording holds fewer frames than it says
    const bool is_depth = ready == 0;
    auto frameError = [&](const std::string& what) {
      return Error(path + ": " + (is_depth ? "depth" : "colour") + " frame " +
                   std::to_string(is_depth ? depth_read : colour_read) + ": " + what);
    };
    openni::VideoFrameRef frame;
    if (streams[ready]->readFrame(&frame) != openni::STATUS_OK || !frame.isValid())
      throw frameError("OpenNI2 cannot read it");
    if (frame.getFrameIndex() <= last_index[ready]) break;  // the player started over
    last_index[ready] = frame.getFrameIndex();
    if (frame.getWidth() != width || frame.getHeight() != height)
      throw frameError(std::to_string(frame.getWidth()) + " x " +
                       std::to_string(frame.getHeight()) + ", not the stream's " +
                       std::to_string(width) + " x " + std::to_string(height));
    const std::size_t row_bytes = std::size_t(is_depth ? 2 : 3) * width;
    const std::size_t stride = std::size_t(frame.getStrideInBytes());
    if (stride < row_bytes || std::size_t(frame.getDataSize()) < stride * (height - 1) + row_bytes)
      throw frameError("its data is shorter than its size says");
    // Row by row: OpenNI's rows may be padded.
    auto copyRows = [&](void* destination) {
      const auto* from = static_cast<const unsigned char*>(frame.getData());
      auto* to = static_cast<unsigned char*>(destination);
      for (int v = 0; v < height; ++v)
        std::memcpy(to + row_bytes * v, from + stride * v, row_bytes);
    };
    if (is_depth) {
      ++depth_read;
      if (pairing.primary(frame.getTimestamp())) hand(last_colour);  // none came between
      if (!wanted) break;
      pending_depth.resize(std::size_t(width) * height);
      copyRows(pending_depth.data());
      pending_time = frame.getTimestamp();
    } else {
      std::vector<unsigned char> rgb(row_bytes * height);
      copyRows(rgb.data());
      if (const auto paired = pairing.secondary(frame.getTimestamp()))
        hand(paired->secondary == colour_read ? rgb : last_colour);
      ++colour_read;
      last_colour = std::move(rgb);
    }
  }
  if (wanted && pairing.end()) hand(last_colour);
  if (wanted && options.frames_delivered < std::size_t(depth_frames))
    std::cerr << path << ": OpenNI2 delivered " << options.frames_delivered << " of "
              << depth_frames << " frames\n";
  if (handed == 0) throw Error(path + ": OpenNI2 delivered no frame");
}

/// A live device through pcl::io::OpenNI2Grabber: its threads hand the frames over as they
/// come, at most kAhead waiting, while the caller works on one.
void playDevice(const std::string& source, const OpenNI2FrameCallback& each,
                OpenNI2Playback& options) {
  const std::string name = source.empty() ? "openni2:" : source;
  // Recordings played earlier in the process stay in OpenNI's device list: only the others are
  // devices.
  std::size_t devices = 0;
  const auto uris = pcl::io::openni2::OpenNI2DeviceManager::getInstance()->getConnectedDeviceURIs();
  for (const std::string& uri : *uris)
    devices += uri.size() < 4 || uri.substr(uri.size() - 4) != ".oni";
  if (devices == 0) throw noDevice(name);
  // What the grabber's threads hand over. The callbacks share it, so a callback still under way
  // when playDevice returns finds it alive.
  struct Handover {
    std::mutex mutex;
    std::condition_variable arrived;
    std::map<std::uint32_t, pcl::PointCloud<pcl::PointXYZ>::Ptr> depths;
    std::map<std::uint32_t, std::vector<unsigned char>> colours;
    bool open = true;  // false once the frames are no longer wanted
    bool wanted(std::size_t held) const {
      constexpr std::size_t kAhead = 16;
      return open && held < kAhead;
    }
  };
  auto handover = std::make_shared<Handover>();
  // The grabber is stopped at the end but never destroyed: destroying PCL's OpenNI2Grabber
  // aborts now and then inside OpenNI2Device::shutdown (a double free in libOpenNI2, seen with
  // recordings, about one run in twenty). A stopped grabber idles; the few kilobytes are kept.
  pcl::io::OpenNI2Grabber* grabber = nullptr;
  try {
    grabber = new pcl::io::OpenNI2Grabber(source);
  } catch (const pcl::IOException& error) {
    const std::string what = error.detailedMessage();
    if (what.find("No devices connected") != std::string::npos) throw noDevice(name);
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
  const bool colour = device->hasColorSensor();
  // Read before the streams start, not from this thread while the driver's threads run.
  const double focal_length = device->getDepthFocalLength();
  // The points from PCL's depth conversion and the colours from the image stream, paired by
  // frame id. Images are copied at once: their buffers are OpenNI's.
  using Image = pcl::io::openni2::Image;
  std::function<void(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr&)> on_depth =
      [handover](const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud) {
        std::lock_guard<std::mutex> lock(handover->mutex);
        if (!handover->wanted(handover->depths.size())) return;
        handover->depths[cloud->header.seq] =
            std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(*cloud);
        handover->arrived.notify_all();
      };
  std::function<void(const Image::Ptr&)> on_image = [handover](const Image::Ptr& image) {
    {
      std::lock_guard<std::mutex> lock(handover->mutex);
      if (!handover->wanted(handover->colours.size())) return;
    }
    std::vector<unsigned char> rgb(std::size_t(3) * image->getWidth() * image->getHeight());
    image->fillRGB(image->getWidth(), image->getHeight(), rgb.data());
    std::lock_guard<std::mutex> lock(handover->mutex);
    handover->colours[image->getFrameID()] = std::move(rgb);
    handover->arrived.notify_all();
  };
  try {
    grabber->registerCallback(on_depth);
    if (colour) grabber->registerCallback(on_image);
    grabber->start();
  } catch (const pcl::PCLException& error) {
    throw Error(name + ": OpenNI2 cannot play it: " + error.detailedMessage());
  }
  std::size_t frame = 0;
  for (;;) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr depth;
    std::vector<unsigned char> rgb;
    {
      Handover& h = *handover;
      std::unique_lock<std::mutex> lock(h.mutex);
      if (!h.arrived.wait_for(lock, std::chrono::seconds(30), [&] { return !h.depths.empty(); }))
        break;  // the device has stopped sending
      // In real time the newest frame; the older ones are skipped.
      const auto taken = options.real_time ? std::prev(h.depths.end()) : h.depths.begin();
      const std::size_t older = std::size_t(std::distance(h.depths.begin(), taken));
      options.frames_skipped += older;
      options.frames_delivered += older + 1;
      frame += older;
      const std::uint32_t id = taken->first;
      depth = taken->second;
      if (colour)
        h.arrived.wait_for(lock, std::chrono::seconds(1), [&] { return h.colours.count(id); });
      if (h.colours.count(id)) rgb = std::move(h.colours[id]);
      h.depths.erase(h.depths.begin(), h.depths.upper_bound(id));
      h.colours.erase(h.colours.begin(), h.colours.upper_bound(id));
    }
    const PinholeCamera camera = depthCamera(int(depth->width), int(depth->height), focal_length);
    if (rgb.size() != std::size_t(3) * depth->size()) rgb.clear();
    Cloud cloud;
    pcl::copyPointCloud(*depth, cloud);
    paint(cloud, rgb);
    if (!each(frame++, cloud, camera)) break;
  }
  if (frame == 0) throw Error(name + ": OpenNI2 delivered no frame");
}

}  // namespace

void playOpenNI2(const std::string& source, const OpenNI2FrameCallback& each,
                 OpenNI2Playback* playback) {
  OpenNI2Playback as_fast_as_taken;
  OpenNI2Playback& options = playback ? *playback : as_fast_as_taken;
  options.frames_delivered = options.frames_skipped = 0;
  if (!source.empty() && std::filesystem::exists(source))
    return playRecording(source, each, options);
  if (source.size() > 4 && source.substr(source.size() - 4) == ".oni")
    requireReadableFile(source);  // a recording that is not there: say so, not "no device"
  playDevice(source, each, options);
}

}  // namespace grabcut3d
