// grabcut3d generate: a synthetic scene with per-face ground truth and a prompt per object.

#include <sys/stat.h>

#include <iostream>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "grabcut3d/error.h"
#include "grabcut3d/io.h"
#include "grabcut3d/mesh_conversion.h"
#include "grabcut3d/prompt_io.h"
#include "grabcut3d/synthetic_scene.h"

namespace grabcut3d::cli {

namespace po = boost::program_options;

int runGenerate(const std::vector<std::string>& arguments) {
  SyntheticSceneSpec spec;
  std::string folder;
  bool no_wall = false;
  po::options_description options(
      "usage: grabcut3d generate --out DIR [--faces N] [--objects K] [--noise X] [--seed S]\n\n"
      "Writes DIR/scene.ply (binary PLY), DIR/scene.truth.txt (per face: 0 support, k object k),\n"
      "DIR/object_K.prompt.json (a loose box per object), DIR/object_K.tight.prompt.json and\n"
      "DIR/scene.json (what was generated). The same options give the same files.\n\noptions");
  options.add_options()("help,h", "show this help")("out", po::value(&folder)->required(),
                                                    "output folder (created if missing)")(
      "faces", po::value(&spec.target_faces)->default_value(spec.target_faces),
      "target face count")("objects", po::value(&spec.num_objects)->default_value(spec.num_objects),
                           "objects on the support")(
      "noise", po::value(&spec.noise)->default_value(spec.noise), "vertex noise, in voxels")(
      "seed", po::value(&spec.seed)->default_value(spec.seed), "random seed")(
      "box-margin", po::value(&spec.box_margin)->default_value(spec.box_margin),
      "loose box enlargement per side, as a fraction of the object's projection")(
      "no-wall", po::bool_switch(&no_wall), "no back wall");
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
  writeTextFileAtomically(folder + "/scene.json", manifest.dump(2) + "\n");
  std::cout << "scene: " << scene.mesh.numFaces() << " faces, " << scene.objects.size()
            << " objects, written to " << folder << "\n";
  return 0;
}

}  // namespace grabcut3d::cli
