// grabcut3d: the command-line tool. `grabcut3d COMMAND --help` describes each command.

#include <iostream>
#include <string>
#include <vector>

#include <boost/program_options/errors.hpp>
#include <boost/program_options/parsers.hpp>

#include "commands.h"
#include "grabcut3d/algorithm/error.h"

namespace {

constexpr const char* kUsage =
    "usage: grabcut3d COMMAND [OPTIONS]\n"
    "\n"
    "Extract one object from a 3D scene mesh with a box drawn around it (3D GrabCut).\n"
    "\n"
    "commands:\n"
    "  segment    segment a mesh with the boxes of a prompt file\n"
    "  generate   write a synthetic scene with ground truth and one prompt per object\n"
    "  render     draw a scene, its segmentation and its boxes into a PNG (needs X or xvfb-run)\n"
    "  capture    extract the object in a box from a depth capture (.oni, OpenNI2 device, .pcd)\n"
    "\n"
    "Run 'grabcut3d COMMAND --help' for the options of a command.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string command = argv[1];
  const std::vector<std::string> arguments(argv + 2, argv + argc);
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  try {
    if (command == "segment") return grabcut3d::cli::runSegment(arguments);
    if (command == "generate") return grabcut3d::cli::runGenerate(arguments);
    if (command == "render") return grabcut3d::cli::runRender(arguments);
    if (command == "capture") return grabcut3d::cli::runCapture(arguments);
    std::cerr << "grabcut3d: unknown command '" << command << "'\n\n" << kUsage;
    return 2;
  } catch (const grabcut3d::Error& error) {
    std::cerr << "grabcut3d " << command << ": " << error.what() << "\n";
    return 2;
  } catch (const boost::program_options::error& error) {
    std::cerr << "grabcut3d " << command << ": " << error.what() << " (see --help)\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "grabcut3d " << command << ": out of memory\n";
    return 3;
  }
}
