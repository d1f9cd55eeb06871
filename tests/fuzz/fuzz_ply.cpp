// Fuzz target: the PLY path we own. The bytes are written to a file and loaded by loadMesh,
// which checks the header against the file size and the memory, reads the format
// (readPlyFormat) and reads binary x, y, z files with readBinaryPly. Files that loadMesh would
// hand to PCL's parser (ascii, more vertex properties) are left out: that code is not ours.
// Every input must load and pass the mesh checks, or throw grabcut3d::Error; a crash, another
// exception, a sanitizer report or an allocation beyond libFuzzer's -rss_limit_mb is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/io/ply_reader.h"
#include "grabcut3d/mesh/mesh_conversion.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = [] {
    const char* folder = std::getenv("TMPDIR");
    return std::string(folder && *folder ? folder : "/tmp") + "/grabcut3d_fuzz_ply_" +
           std::to_string(::getpid()) + ".ply";
  }();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const grabcut3d::PlyFormat format = grabcut3d::readPlyFormat(path);
    if (format.binary && format.xyz_only) {
      // The loader keeps what the file says (as PCL's reader does: a corner may name a vertex
      // that does not exist); the mesh checks every later stage makes must then name it.
      const pcl::PolygonMesh mesh = grabcut3d::loadMesh(path);
      grabcut3d::faceCentroids(grabcut3d::meshArraysFromPolygonMesh(mesh));
    }
  } catch (const grabcut3d::Error&) {
  }
  std::remove(path.c_str());
  return 0;
}
