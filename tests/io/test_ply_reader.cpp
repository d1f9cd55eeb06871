// The direct binary PLY reader: the very mesh pcl::PLYReader gives for x, y, z files, both byte
// orders, other properties and elements read past, and clear errors for broken files.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include <pcl/io/ply_io.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/io/ply_reader.h"
#include "grabcut3d/mesh/mesh_conversion.h"
#include "grabcut3d/synthetic/synthetic_scene.h"

namespace grabcut3d {
namespace {

std::string temporaryPath(const std::string& name) {
  return ::testing::TempDir() + "/grabcut3d_ply_reader_" + name;
}

pcl::PolygonMesh readWithPcl(const std::string& path) {
  pcl::PolygonMesh mesh;
  pcl::PLYReader reader;
  EXPECT_GE(reader.read(path, mesh), 0);
  return mesh;
}

void expectSameMesh(const pcl::PolygonMesh& a, const pcl::PolygonMesh& b) {
  ASSERT_EQ(a.cloud.fields.size(), b.cloud.fields.size());
  for (std::size_t k = 0; k < a.cloud.fields.size(); ++k) {
    EXPECT_EQ(a.cloud.fields[k].name, b.cloud.fields[k].name);
    EXPECT_EQ(a.cloud.fields[k].offset, b.cloud.fields[k].offset);
    EXPECT_EQ(a.cloud.fields[k].datatype, b.cloud.fields[k].datatype);
    EXPECT_EQ(a.cloud.fields[k].count, b.cloud.fields[k].count);
  }
  EXPECT_EQ(a.cloud.width, b.cloud.width);
  EXPECT_EQ(a.cloud.height, b.cloud.height);
  EXPECT_EQ(a.cloud.point_step, b.cloud.point_step);
  EXPECT_EQ(a.cloud.row_step, b.cloud.row_step);
  EXPECT_EQ(a.cloud.is_bigendian, b.cloud.is_bigendian);
  EXPECT_EQ(a.cloud.data, b.cloud.data);
  ASSERT_EQ(a.polygons.size(), b.polygons.size());
  for (std::size_t f = 0; f < a.polygons.size(); ++f)
    ASSERT_EQ(a.polygons[f].vertices, b.polygons[f].vertices) << "face " << f;
}

// A little-endian PLY of `vertices` float x, y, z vertices and one face whose index list has the
// types `list_types` (count type, item type), then `body` after the header.
void writeFaceListPly(const std::string& path, int vertices, const std::string& list_types,
                      const std::string& body) {
  std::ofstream(path, std::ios::binary)
      << "ply\nformat binary_little_endian 1.0\nelement vertex " << vertices
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
         "property list "
      << list_types << " vertex_indices\nend_header\n"
      << body;
}

// The bytes of `value` as they lie in memory (this host is little-endian, as the tests' files).
template <typename T>
std::string bytesOf(const T& value) {
  return std::string(reinterpret_cast<const char*>(&value), sizeof value);
}

// A PLY written byte by byte: `vertex_type` float or double, optional extra properties and
// element, either byte order.
void writePly(const std::string& path, const std::string& vertex_type, bool big_endian, bool extras,
              std::size_t truncate_by = 0) {
  const float points[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.5f}};
  const int faces[3][5] = {{3, 0, 1, 2}, {3, 1, 3, 2}, {4, 0, 1, 3, 2}};
  std::string header = "ply\nformat binary_" + std::string(big_endian ? "big" : "little") +
                       "_endian 1.0\ncomment test\nelement vertex 4\n";
  for (const char* axis : {"x", "y", "z"}) header += "property " + vertex_type + " " + axis + "\n";
  if (extras) header += "property uchar red\nproperty list uchar float texture\n";
  header += "element face 3\n";
  if (extras) header += "property short material\n";
  header += "property list uchar int vertex_indices\n";
  if (extras) header += "element edge 1\nproperty int vertex1\nproperty int vertex2\n";
  header += "end_header\n";
  std::string body;
  auto put = [&](const void* value, std::size_t size) {
    std::string bytes(static_cast<const char*>(value), size);
    if (big_endian) std::reverse(bytes.begin(), bytes.end());
    body += bytes;
  };
  for (const auto& point : points) {
    for (float coordinate : point) {
      if (vertex_type == "double") {
        const double value = coordinate;
        put(&value, sizeof value);
      } else {
        put(&coordinate, sizeof coordinate);
      }
    }
    if (extras) {
      const unsigned char red = 200, texture_count = 2;
      const float texture[2] = {0.5f, 0.25f};
      put(&red, 1);
      put(&texture_count, 1);
      put(&texture[0], 4);
      put(&texture[1], 4);
    }
  }
  for (const auto& face : faces) {
    if (extras) {
      const std::int16_t material = 7;
      put(&material, 2);
    }
    const unsigned char count = static_cast<unsigned char>(face[0]);
    put(&count, 1);
    for (int k = 1; k <= face[0]; ++k) put(&face[k], 4);
  }
  if (extras) {
    const int edge[2] = {0, 1};
    put(&edge[0], 4);
    put(&edge[1], 4);
  }
  body.resize(body.size() - truncate_by);
  std::ofstream(path, std::ios::binary) << header << body;
}

TEST(PlyReader, GivesPclsMeshForAGeneratedScene) {
  const SyntheticScene scene = generateSyntheticScene(SyntheticSceneSpec{20000, 3, 0.0, true, 4});
  const std::string path = temporaryPath("scene.ply");
  saveMeshPLY(path, polygonMeshFromArrays(scene.mesh));
  const PlyFormat format = readPlyFormat(path);
  EXPECT_TRUE(format.binary);
  EXPECT_TRUE(format.xyz_only);
  expectSameMesh(readBinaryPly(path), readWithPcl(path));
  expectSameMesh(loadMesh(path), readWithPcl(path));
}

TEST(PlyReader, BothByteOrdersFloatAndDouble) {
  for (const char* type : {"float", "double"}) {
    for (bool big_endian : {false, true}) {
      const std::string path = temporaryPath(std::string(type) + (big_endian ? "_be" : "_le"));
      writePly(path + ".ply", type, big_endian, false);
      expectSameMesh(readBinaryPly(path + ".ply"), readWithPcl(path + ".ply"));
    }
  }
}

TEST(PlyReader, OtherPropertiesAndElementsAreSkipped) {
  const std::string path = temporaryPath("extras.ply");
  writePly(path, "float", true, true);
  const PlyFormat format = readPlyFormat(path);
  EXPECT_FALSE(format.xyz_only);
  EXPECT_EQ(format.vertex_properties.size(), 5u);
  const pcl::PolygonMesh mesh = readBinaryPly(path);
  writePly(path + ".plain.ply", "float", true, false);
  expectSameMesh(mesh, readBinaryPly(path + ".plain.ply"));
  EXPECT_EQ(mesh.polygons.back().vertices, (pcl::Indices{0, 1, 3, 2}));
}

TEST(PlyReader, BrokenFilesAreNamed) {
  // The message of the Error that `read` throws for `path`.
  auto errorOf = [](auto read, const std::string& path) {
    try {
      read(path);
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  auto message = [&](const std::string& path) { return errorOf(readBinaryPly, path); };
  auto messageOfFormat = [&](const std::string& path) { return errorOf(readPlyFormat, path); };
  const std::string truncated = temporaryPath("truncated.ply");
  writePly(truncated, "float", false, false, 3);
  EXPECT_NE(message(truncated).find(truncated + ": truncated PLY: the face element ends after 2 "
                                                "of its 3 items"),
            std::string::npos)
      << message(truncated);
  writePly(truncated, "float", false, false, 40);
  EXPECT_NE(message(truncated).find("the face element"), std::string::npos);
  // Cut into the vertices, the file is too short for the counts themselves: refused up front.
  writePly(truncated, "float", false, false, 60);
  EXPECT_NE(
      message(truncated).find("the PLY header declares 4 vertex, 3 face, which need at least"),
      std::string::npos)
      << message(truncated);

  const std::string negative = temporaryPath("negative.ply");
  writeFaceListPly(negative, 0, "int int", bytesOf(std::int32_t{-1}));
  EXPECT_NE(message(negative).find("list 'vertex_indices' has the count -1"), std::string::npos)
      << message(negative);
  // A float count far beyond any integer type (found by fuzz_ply: its conversion was undefined).
  const std::string huge_count = temporaryPath("huge_count.ply");
  writeFaceListPly(huge_count, 0, "float int", bytesOf(3e32f));
  EXPECT_NE(message(huge_count).find("list 'vertex_indices' has the count"), std::string::npos)
      << message(huge_count);
  // Float indices that are NaN or beyond uint32 become the largest index, for the mesh checks
  // to name (found by fuzz_ply: their conversion was undefined).
  const std::string float_indices = temporaryPath("float_indices.ply");
  const float indices[3] = {std::nanf(""), -1.0f, 2.0f};
  writeFaceListPly(float_indices, 3, "uchar float",
                   std::string(36, '\0') + char(3) + bytesOf(indices));
  const pcl::PolygonMesh odd_indices = readBinaryPly(float_indices);
  ASSERT_EQ(odd_indices.polygons.size(), 1u);
  const auto& odd = odd_indices.polygons[0].vertices;
  ASSERT_EQ(odd.size(), 3u);
  EXPECT_EQ(static_cast<std::uint32_t>(odd[0]), 0xffffffffu);
  EXPECT_EQ(static_cast<std::uint32_t>(odd[1]), 0xffffffffu);
  EXPECT_EQ(static_cast<std::uint32_t>(odd[2]), 2u);

  // A count the type allows but the file cannot hold is refused before the read buffer grows
  // for it (found by fuzz_ply: 8.7e8 four-byte indices made a 3.5 GB allocation).
  const std::string long_list = temporaryPath("long_list.ply");
  writeFaceListPly(long_list, 0, "uint int", bytesOf(865309568u) + std::string(64, '\0'));
  EXPECT_NE(message(long_list).find(long_list + ": truncated PLY: the face element ends after 0 "
                                                "of its 1 items"),
            std::string::npos)
      << message(long_list);

  // Counts the file cannot hold are refused before anything is sized by them; an element
  // without properties takes no bytes, whatever its count (found by fuzz_ply: a count of 7e10
  // kept an instrumented build looping).
  const std::string lies = temporaryPath("lies.ply");
  std::ofstream(lies, std::ios::binary)
      << "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
         "property float y\nproperty float z\nelement face 2000000000\n"
         "property list uchar int vertex_indices\nend_header\n"
      << std::string(36, '\0');
  EXPECT_NE(message(lies).find("the PLY header declares 3 vertex, 2000000000 face, which need at "
                               "least 2000000214 bytes, but the file has 214"),
            std::string::npos)
      << message(lies);
  EXPECT_NE(messageOfFormat(lies).find("2000000000 face"), std::string::npos);
  // Counts are whole numbers: a stream read would take "7E7" as 7 and "1e999" as the largest
  // double, whose conversion was undefined (found by fuzz_ply).
  for (const std::string count : {"7E77777", "1e999", "-3", "2.5", "99999999999999999999"}) {
    const std::string odd = temporaryPath("odd_count.ply");
    std::ofstream(odd, std::ios::binary)
        << "ply\nformat binary_little_endian 1.0\nelement vertex " << count
        << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    EXPECT_NE(messageOfFormat(odd).find("element 'vertex' has the count '" + count +
                                        "', expected a whole number"),
              std::string::npos)
        << messageOfFormat(odd);
    EXPECT_NE(message(odd).find("expected a whole number"), std::string::npos) << message(odd);
  }
  const std::string no_count = temporaryPath("no_count.ply");
  std::ofstream(no_count, std::ios::binary)
      << "ply\nformat binary_little_endian 1.0\nelement vertex\nend_header\n";
  EXPECT_NE(messageOfFormat(no_count).find("element 'vertex' has no count"), std::string::npos)
      << messageOfFormat(no_count);
  const std::string endless = temporaryPath("endless_header.ply");
  std::ofstream(endless, std::ios::binary) << "ply\nformat binary_little_endian 1.0\n"
                                           << std::string(1 << 20, 'c') << "\nend_header\n";
  EXPECT_NE(messageOfFormat(endless).find("PLY header longer than 1 MiB"), std::string::npos)
      << messageOfFormat(endless).substr(0, 200);
  // A byte count beyond long long is printed, not converted (that conversion was undefined).
  const std::string vast = temporaryPath("vast.ply");
  std::ofstream(vast, std::ios::binary)
      << "ply\nformat binary_little_endian 1.0\nelement vertex 999999999999999999\n"
         "property double x\nproperty double y\nproperty double z\nend_header\n";
  EXPECT_NE(messageOfFormat(vast).find("which need at least 24000000000000000000 bytes"),
            std::string::npos)
      << messageOfFormat(vast);
  const std::string empty_element = temporaryPath("empty_element.ply");
  {
    std::string text =
        "ply\nformat binary_little_endian 1.0\nelement marker 77777777777\nelement vertex 3\n"
        "property float x\nproperty float y\nproperty float z\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n";
    text.append(36, '\0');
    const unsigned char face[13] = {3, 0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0};
    text.append(reinterpret_cast<const char*>(face), sizeof face);
    std::ofstream(empty_element, std::ios::binary) << text;
  }
  EXPECT_EQ(readBinaryPly(empty_element).polygons.size(), 1u);

  const std::string ascii = temporaryPath("ascii.ply");
  std::ofstream(ascii) << "ply\nformat ascii 1.0\nelement vertex 0\nend_header\n";
  EXPECT_NE(message(ascii).find("needs a binary file"), std::string::npos);
  std::ofstream(ascii) << "ply\nformat binary_little_endian 1.0\nelement vertex 0\n";
  EXPECT_NE(message(ascii).find("no end_header"), std::string::npos);
}

}  // namespace
}  // namespace grabcut3d
