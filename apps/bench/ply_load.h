// grabcut3d_bench ply-load: pcl::PLYReader against grabcut3d::readBinaryPly on binary PLY
// files of generated scenes (issue 5: loading should be limited by the disk, not the parser).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace grabcut3d::bench {

/// For each face count: writes the scene (seed `seed`) as binary PLY into `out`, then times,
/// `repeat` times each (minimum reported): one read() of the whole file (the I/O reference),
/// pcl::PLYReader::read and readBinaryPly, and checks that both readers give the same mesh.
/// Prints a markdown table and writes it to out/ply_load.md; the files are removed afterwards.
/// Returns false if the readers disagree.
bool benchPlyLoad(const std::vector<std::pair<std::string, std::int64_t>>& sizes, int repeat,
                  std::uint32_t seed, const std::string& out);

}  // namespace grabcut3d::bench
