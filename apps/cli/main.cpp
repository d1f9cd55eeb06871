// grabcut3d: the command-line tool. `grabcut3d COMMAND --help` describes each command.

#include "commands.h"

int main(int argc, char** argv) {
  using namespace grabcut3d::cli;
  return grabcut3d::apps::runCommands(
      "grabcut3d",
      "Extract one object from a 3D scene mesh with a box drawn around it (3D GrabCut).",
      {{"segment", "segment a mesh with the boxes of a prompt file", runSegment},
       {"generate", "write a synthetic scene with ground truth and one prompt per object",
        runGenerate},
       {"render", "draw a scene, its segmentation and its boxes into a PNG (needs X or xvfb-run)",
        runRender},
       {"capture", "extract the object in a box from a depth capture (.oni, OpenNI2 device, .pcd)",
        runCapture}},
      argc, argv);
}
