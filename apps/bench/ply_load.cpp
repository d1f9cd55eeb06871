#include "ply_load.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include <pcl/io/ply_io.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/stopwatch.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/io/ply_reader.h"
#include "grabcut3d/mesh/mesh_conversion.h"
#include "grabcut3d/synthetic/synthetic_scene.h"
#include "measure.h"
#include "report.h"

namespace grabcut3d::bench {

namespace {

bool sameMesh(const pcl::PolygonMesh& a, const pcl::PolygonMesh& b) {
  if (a.cloud.fields.size() != b.cloud.fields.size()) return false;
  for (std::size_t k = 0; k < a.cloud.fields.size(); ++k) {
    const auto &x = a.cloud.fields[k], &y = b.cloud.fields[k];
    if (x.name != y.name || x.offset != y.offset || x.datatype != y.datatype || x.count != y.count)
      return false;
  }
  if (a.cloud.width != b.cloud.width || a.cloud.height != b.cloud.height ||
      a.cloud.point_step != b.cloud.point_step || a.cloud.data != b.cloud.data ||
      a.polygons.size() != b.polygons.size())
    return false;
  for (std::size_t f = 0; f < a.polygons.size(); ++f)
    if (a.polygons[f].vertices != b.polygons[f].vertices) return false;
  return true;
}

}  // namespace

bool benchPlyLoad(const std::vector<std::pair<std::string, std::int64_t>>& sizes, int repeat,
                  std::uint32_t seed, const std::string& out) {
  std::ostringstream md;
  md << "| faces | file MB | read() ms | pcl::PLYReader ms | readBinaryPly ms | PCL / direct | "
        "direct / read() | same mesh |\n| ---: | ---: | ---: | ---: | ---: | ---: | ---: | :---: "
        "|\n";
  bool all_same = true;
  for (const auto& [label, target] : sizes) {
    SyntheticSceneSpec spec;
    spec.target_faces = target;
    spec.seed = seed;
    const std::string path = out + "/ply_load_" + label + ".ply";
    std::int64_t faces = 0;
    {
      const SyntheticScene scene = generateSyntheticScene(spec);
      faces = scene.mesh.numFaces();
      saveMeshPLY(path, polygonMeshFromArrays(scene.mesh));
    }
    std::ifstream probe(path, std::ios::binary | std::ios::ate);
    const double megabytes = double(probe.tellg()) / 1e6;
    double raw = 1e300, pcl_seconds = 1e300, direct = 1e300;
    auto read_with_pcl = [&] {
      pcl::PolygonMesh mesh;
      pcl::PLYReader reader;
      if (reader.read(path, mesh) < 0) throw Error(path + ": PCL cannot read it");
      return mesh;
    };
    const bool same = sameMesh(read_with_pcl(), readBinaryPly(path));
    // Each timed read starts from the same state: the freed heap given back, so that both
    // readers pay for the memory they fill, and neither reuses pages the other touched.
    for (int r = 0; r < repeat; ++r) {
      releaseFreeMemory();
      {
        Stopwatch watch;
        std::ifstream in(path, std::ios::binary);
        std::vector<char> bytes(static_cast<std::size_t>(megabytes * 1e6 + 0.5));
        in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        raw = std::min(raw, watch.lap());
      }
      releaseFreeMemory();
      {
        Stopwatch watch;
        const pcl::PolygonMesh mesh = read_with_pcl();
        pcl_seconds = std::min(pcl_seconds, watch.lap());
      }
      releaseFreeMemory();
      {
        Stopwatch watch;
        const pcl::PolygonMesh mesh = readBinaryPly(path);
        direct = std::min(direct, watch.lap());
      }
    }
    std::remove(path.c_str());
    all_same = all_same && same;
    md << "| " << faces << " | " << fixed(megabytes, 1) << " | " << fixed(raw * 1e3, 1) << " | "
       << fixed(pcl_seconds * 1e3, 1) << " | " << fixed(direct * 1e3, 1) << " | "
       << fixed(pcl_seconds / direct, 1) << "× | " << fixed(direct / raw, 1) << "× | "
       << (same ? "yes" : "**no**") << " |\n";
    std::cerr << "ply load " << label << ": read " << raw * 1e3 << " ms, PCL " << pcl_seconds * 1e3
              << " ms, direct " << direct * 1e3 << " ms\n";
  }
  md << "\nMinimum of " << repeat
     << " repetitions, in this process, the file in the page cache (written just before), the "
        "freed heap returned to the system before each read (each reader pays for the memory it "
        "fills, the mesh's destruction is not timed): read() is one read of the whole file into "
        "fresh memory, the bound a parser can approach.\n";
  writeTextFileAtomically(out + "/ply_load.md", md.str());
  std::cout << "\n" << md.str() << std::flush;
  return all_same;
}

}  // namespace grabcut3d::bench
