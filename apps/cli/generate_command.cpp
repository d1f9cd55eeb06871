// grabcut3d generate: a synthetic scene with per-face ground truth and a prompt per object.

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <iostream>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/cloud/cloud_io.h"
#include "grabcut3d/cloud/oni_recording.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/io/prompt_io.h"
#include "grabcut3d/mesh/mesh_conversion.h"
#include "grabcut3d/synthetic/synthetic_frame.h"
#include "grabcut3d/synthetic/synthetic_scene.h"

namespace grabcut3d::cli {

namespace po = boost::program_options;

int runGenerate(const std::vector<std::string>& arguments) {
  SyntheticSceneSpec spec;
  std::string folder;
  bool no_wall = false;
  int frames = 0;
  double frame_noise = 1.0, orbit_degrees = 4.0;
  bool oni = false;
  po::options_description options(
      "usage: grabcut3d generate --out DIR [--faces N] [--objects K] [--noise X] [--seed S]\n\n"
      "Writes DIR/scene.ply (binary PLY), DIR/scene.truth.txt (per face: 0 support, k object k),\n"
      "DIR/object_K.prompt.json (a loose box per object), DIR/object_K.tight.prompt.json and\n"
      "DIR/scene.json (what was generated). The same options give the same files.\n"
      "--frames N adds a depth-camera capture: DIR/frames/frame_000.pcd ... (organized 640 x 480\n"
      "XYZRGBA clouds in the camera's coordinates, millimetre depth with Kinect-like noise) seen\n"
      "from object 1's box camera turning about the object by --orbit degrees per frame, "
      "per-pixel\n"
      "truth DIR/frames/frame_000.truth.txt (0 none or support, k object k) and the box of\n"
      "object 1 in frame 0's pixels, DIR/frames/rect.txt (u0,v0,u1,v1); --oni records them as\n"
      "DIR/frames/capture.oni too.\n\noptions");
  options.add_options()("help,h", "show this help")("out", po::value(&folder)->required(),
                                                    "output folder (created if missing)")(
      "faces", po::value(&spec.target_faces)->default_value(spec.target_faces),
      "target face count")("objects", po::value(&spec.num_objects)->default_value(spec.num_objects),
                           "objects on the support")(
      "noise", po::value(&spec.noise)->default_value(spec.noise), "vertex noise, in voxels")(
      "seed", po::value(&spec.seed)->default_value(spec.seed), "random seed")(
      "box-margin", po::value(&spec.box_margin)->default_value(spec.box_margin),
      "loose box enlargement per side, as a fraction of the object's projection")(
      "no-wall", po::bool_switch(&no_wall), "no back wall")(
      "frames", po::value(&frames)->default_value(frames), "depth frames to render (0: none)")(
      "frame-noise", po::value(&frame_noise)->default_value(frame_noise),
      "depth noise of the frames, in units of the Kinect v1's")(
      "orbit", po::value(&orbit_degrees)->default_value(orbit_degrees),
      "camera turn between frames, degrees")(
      "oni", po::bool_switch(&oni), "also record the frames as DIR/frames/capture.oni (OpenNI2)");
  if (!parseArguments(options, arguments)) return 0;
  spec.back_wall = !no_wall;

  const SyntheticScene scene = generateSyntheticScene(spec);
  ::mkdir(folder.c_str(), 0755);
  struct stat info;
  if (::stat(folder.c_str(), &info) != 0 || !S_ISDIR(info.st_mode)) {
    throw Error(folder + ": cannot create the output folder");
  }
  saveMeshPLY(folder + "/scene.ply", polygonMeshFromArrays(scene.mesh));
  writeLabels(folder + "/scene.truth.txt", scene.face_labels);
  nlohmann::json manifest = {{"faces", scene.mesh.numFaces()},
                             {"vertices", scene.mesh.numPoints()},
                             {"voxel_size", scene.voxel_size},
                             {"spec",
                              {{"target_faces", spec.target_faces},
                               {"objects", spec.num_objects},
                               {"noise", spec.noise},
                               {"seed", spec.seed},
                               {"back_wall", spec.back_wall},
                               {"box_margin", spec.box_margin}}},
                             {"objects", nlohmann::json::array()}};
  for (const SyntheticObject& object : scene.objects) {
    const std::string stem = folder + "/object_" + std::to_string(object.label);
    writePrompt(stem + ".prompt.json", {object.loose_box});
    writePrompt(stem + ".tight.prompt.json", {object.tight_box});
    std::int64_t faces = 0;
    for (std::int32_t label : scene.face_labels) faces += label == object.label;
    manifest["objects"].push_back(
        {{"label", object.label},
         {"shape", object.shape},
         {"faces", faces},
         {"prompt", "object_" + std::to_string(object.label) + ".prompt.json"},
         {"tight_prompt", "object_" + std::to_string(object.label) + ".tight.prompt.json"}});
  }
  if (frames < 0 || frames > 10000) throw Error("--frames must lie in [0, 10000]");
  if (frames > 0) {
    const std::string frame_folder = folder + "/frames";
    ::mkdir(frame_folder.c_str(), 0755);
    const SyntheticObject& target = scene.objects.front();
    std::vector<DepthColourFrame> recording;
    for (int k = 0; k < frames; ++k) {
      const PinholeCamera camera =
          orbitCamera(target.loose_box.camera, target.centre, k * orbit_degrees * M_PI / 180.0);
      const SyntheticFrame frame = renderSyntheticFrame(scene, camera, frame_noise, spec.seed + k);
      char stem[32];
      std::snprintf(stem, sizeof stem, "/frame_%03d", k);
      savePCD(frame_folder + stem + ".pcd", syntheticFrameCloud(frame));
      std::vector<std::int32_t> truth(frame.labels);
      for (auto& label : truth) label = std::max(label, 0);
      writeLabels(frame_folder + stem + ".truth.txt", truth);
      if (oni) {
        DepthColourFrame& recorded = recording.emplace_back();
        recorded.width = camera.width, recorded.height = camera.height;
        recorded.depth_mm = frame.depth_mm;
        for (const auto& rgb : frame.rgb)
          recorded.rgb.insert(recorded.rgb.end(), rgb.begin(), rgb.end());
      }
    }
    if (oni) writeOniRecording(frame_folder + "/capture.oni", recording, target.loose_box.camera);
    const PixelRect& r = target.loose_box.rect;
    writeTextFileAtomically(frame_folder + "/rect.txt",
                            std::to_string(int(std::floor(r.u_min))) + "," +
                                std::to_string(int(std::floor(r.v_min))) + "," +
                                std::to_string(int(std::ceil(r.u_max))) + "," +
                                std::to_string(int(std::ceil(r.v_max))) + "\n");
    manifest["frames"] = {{"count", frames},
                          {"folder", "frames"},
                          {"object", target.label},
                          {"noise", frame_noise},
                          {"orbit_degrees", orbit_degrees}};
  }
  writeTextFileAtomically(folder + "/scene.json", manifest.dump(2) + "\n");
  std::cout << "scene: " << scene.mesh.numFaces() << " faces, " << scene.objects.size()
            << " objects, written to " << folder << "\n";
  return 0;
}

}  // namespace grabcut3d::cli
