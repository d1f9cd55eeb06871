#pragma once

#include <string>
#include <vector>

#include <pcl/PolygonMesh.h>

namespace grabcut3d {

/// What a PLY file's header says, as far as the direct reader is concerned.
struct PlyFormat {
  bool binary = false;                         ///< binary_little_endian or binary_big_endian
  std::vector<std::string> vertex_properties;  ///< in file order
  /// The vertex element holds exactly x, y, z, all float or all double: readBinaryPly then
  /// gives the very mesh pcl::PLYReader gives.
  bool xyz_only = false;
  /// A lower bound of the memory the mesh takes once read: 12 bytes per vertex (x, y, z as
  /// floats) and 48 per face (a pcl::Vertices of three indices and its heap block).
  double memory_bytes = 0;
};

/// Parses the header of `path` (ascii or binary) and checks its counts against the file size.
/// Throws Error naming the file for a missing or malformed header, a count that is not a whole
/// number, or counts the file is too short to hold (before anything is sized by them).
PlyFormat readPlyFormat(const std::string& path);

/// Reads a binary PLY mesh (either endianness) directly, without PCL's per-property callbacks:
/// the vertex element's x, y, z (float or double; the cloud gets FLOAT32 or FLOAT64 fields x, y,
/// z at offsets 0, s, 2s) and the face element's vertex index list ("vertex_indices" or
/// "vertex_index"; any integer count and index types). Every other property and element is
/// read past and dropped. Throws Error naming the file and the element for an ascii file, a
/// truncated file, a negative list count or a missing x, y, z or face list.
pcl::PolygonMesh readBinaryPly(const std::string& path);

}  // namespace grabcut3d
