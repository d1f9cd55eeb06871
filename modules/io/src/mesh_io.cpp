#include "grabcut3d/io/mesh_io.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <pcl/io/ply_io.h>
#include <pcl/io/vtk_lib_io.h>
#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkOBJReader.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/io/memory_budget.h"
#include "grabcut3d/io/off_reader.h"
#include "grabcut3d/io/ply_reader.h"

namespace grabcut3d {

namespace {

std::string lowerExtension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

std::string parentFolder(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// Keeps VTK's error text for our message instead of letting it reach the console.
struct VtkErrorCatcher {
  std::string message;
  vtkSmartPointer<vtkCallbackCommand> callback = vtkSmartPointer<vtkCallbackCommand>::New();

  explicit VtkErrorCatcher(vtkAlgorithm* reader) {
    callback->SetClientData(this);
    callback->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
      auto* self = static_cast<VtkErrorCatcher*>(client);
      if (self->message.empty() && data) self->message = static_cast<const char*>(data);
    });
    reader->AddObserver(vtkCommand::ErrorEvent, callback);
    reader->AddObserver(vtkCommand::WarningEvent, callback);
  }
};

template <typename Reader>
vtkSmartPointer<vtkPolyData> readWithVtk(const std::string& path) {
  auto reader = vtkSmartPointer<Reader>::New();
  VtkErrorCatcher errors(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  if (!errors.message.empty() || reader->GetErrorCode() != 0) {
    std::string text = errors.message;
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    throw Error(path + ": not a readable mesh" + (text.empty() ? "" : " (VTK: " + text + ")"));
  }
  return reader->GetOutput();
}

std::int64_t fileBytes(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 ? static_cast<std::int64_t>(info.st_size) : 0;
}

// A legacy VTK file's section counts (POINTS, then the cell sections of 4.x "POLYGONS n size"
// or 5.x "POLYGONS offsets connectivity" with OFFSETS / CONNECTIVITY arrays), checked against
// the file size as for PLY: ascii values take at least two characters, binary ones their type's
// size (cell indices at least 4 bytes). Attributes after the cells are left to VTK. Returns the
// lower bound of the memory the mesh takes: 12 bytes per point, 8 per cell index.
double checkLegacyVtkHeaderAgainstSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const double file_bytes = static_cast<double>(fileBytes(path));
  std::string line;
  bool binary = false;
  double memory = 0;
  auto fail = [&](const std::string& header_line, double needed) {
    throw Error(path + ": the VTK header line '" + header_line + "' needs at least " +
                std::to_string(static_cast<long long>(needed)) + " bytes, but the file has " +
                std::to_string(static_cast<long long>(file_bytes)) +
                " (truncated, or the header lies about its counts)");
  };
  auto type_bytes = [](const std::string& type) {
    if (type == "double" || type == "long" || type == "unsigned_long" || type == "vtktypeint64" ||
        type == "vtktypeuint64")
      return 8.0;
    if (type == "short" || type == "unsigned_short") return 2.0;
    if (type == "char" || type == "unsigned_char" || type == "bit") return 1.0;
    return 4.0;
  };
  // Skips `values` values of `bytes` each (binary) or reads lines up to the next keyword
  // (ascii); checks that they fit in the rest of the file first.
  std::string pending;
  auto skip = [&](const std::string& header_line, double values, double bytes) {
    const double position = static_cast<double>(in.tellg());
    const double needed = values * (binary ? bytes : 2.0) - (binary ? 0.0 : 1.0);
    if (position + needed > file_bytes) fail(header_line, position + needed);
    if (binary) {
      in.seekg(static_cast<std::streamoff>(values * bytes), std::ios::cur);
      return;
    }
    while (std::getline(in, pending)) {
      if (!pending.empty() && std::isalpha(static_cast<unsigned char>(pending[0]))) return;
    }
    pending.clear();
  };
  auto next_line = [&](std::string& out) {
    if (!pending.empty()) {
      out = pending;
      pending.clear();
      return true;
    }
    while (std::getline(in, out)) {
      if (!out.empty() && out.back() == '\r') out.pop_back();
      if (!out.empty()) return true;
    }
    return false;
  };
  for (int header_line = 0; header_line < 3 && std::getline(in, line); ++header_line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (header_line == 2) binary = line == "BINARY";
  }
  while (next_line(line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "DATASET") continue;
    if (keyword == "POINTS") {
      double count = -1;
      std::string type;
      words >> count >> type;
      if (!(count >= 0)) return memory;  // malformed: VTK says so
      memory += 12.0 * count;
      skip(line, 3.0 * count, type_bytes(type));
      if (binary) pending.clear();
      continue;
    }
    if (keyword == "VERTICES" || keyword == "LINES" || keyword == "POLYGONS" ||
        keyword == "TRIANGLE_STRIPS") {
      double cells = -1, size = -1;
      words >> cells >> size;
      if (!(cells >= 0) || !(size >= 0)) return memory;
      memory += 8.0 * size;
      std::string array;
      const std::streampos after = in.tellg();
      if (next_line(array) && array.rfind("OFFSETS", 0) == 0) {
        std::istringstream offsets_words(array);
        std::string word, type;
        offsets_words >> word >> type;
        skip(line + " / " + array, cells, type_bytes(type));
        if (next_line(array) && array.rfind("CONNECTIVITY", 0) == 0) {
          std::istringstream words_of(array);
          words_of >> word >> type;
          skip(line + " / " + array, size, type_bytes(type));
        }
        continue;
      }
      pending.clear();
      in.clear();
      in.seekg(after);
      skip(line, size, 4.0);
      continue;
    }
    break;  // attributes or an unknown section: VTK's reader judges the rest
  }
  return memory;
}

// A binary STL's 80-byte header and triangle count against the file size (50 bytes per
// triangle); a file starting with "solid" that does not match is taken as ascii. Returns the
// lower bound of its memory: 24 bytes per triangle.
double checkStlAgainstSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char header[84] = {};
  in.read(header, 84);
  const double file_bytes = static_cast<double>(fileBytes(path));
  if (in.gcount() < 84) return file_bytes / 4.0;  // too short for binary: ascii or nothing
  std::uint32_t triangles = 0;
  std::memcpy(&triangles, header + 80, 4);
  const double needed = 84.0 + 50.0 * double(triangles);
  if (needed == file_bytes) return 24.0 * double(triangles);
  if (std::string(header, 5) == "solid") return file_bytes / 4.0;
  throw Error(path + ": the binary STL header declares " + std::to_string(triangles) +
              " triangles, which need " + std::to_string(static_cast<long long>(needed)) +
              " bytes, but the file has " + std::to_string(static_cast<long long>(file_bytes)) +
              " (truncated, or not an STL file)");
}

}  // namespace

void requireReadableFile(const std::string& path) {
  struct stat info;
  if (::stat(path.c_str(), &info) != 0) {
    throw Error(path + ": " + std::strerror(errno));
  }
  if (S_ISDIR(info.st_mode)) throw Error(path + ": is a directory, expected a file");
  if (!S_ISREG(info.st_mode)) throw Error(path + ": is not a regular file");
  if (::access(path.c_str(), R_OK) != 0)
    throw Error(path + ": cannot be read (" + std::strerror(errno) + ")");
}

void requireWritableFilePath(const std::string& path) {
  const std::string folder = parentFolder(path);
  struct stat info;
  if (::stat(folder.c_str(), &info) != 0 || !S_ISDIR(info.st_mode)) {
    throw Error(path + ": the folder " + folder + " does not exist");
  }
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) {
    throw Error(path + ": is a directory, expected a file path to write");
  }
}

void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string&)>& write) {
  requireWritableFilePath(path);
  const std::string temporary = path + ".tmp-" + std::to_string(::getpid()) + lowerExtension(path);
  try {
    write(temporary);
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw Error(path + ": cannot be written (" + reason + ")");
  }
}

void writeTextFileAtomically(const std::string& path, const std::string& contents) {
  writeFileAtomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) throw Error(path + ": cannot be written (" + std::strerror(errno) + ")");
    out << contents;
    out.close();
    if (!out) throw Error(path + ": writing failed (" + std::strerror(errno) + ")");
  });
}

pcl::PolygonMesh loadMesh(const std::string& path) {
  const std::string extension = lowerExtension(path);
  static const char* const kKnown = ".ply, .obj, .off, .stl, .vtk, .vtp";
  if (extension != ".ply" && extension != ".obj" && extension != ".off" && extension != ".stl" &&
      extension != ".vtk" && extension != ".vtp") {
    throw Error(path + ": unknown mesh extension '" + extension + "', expected one of " + kKnown);
  }
  requireReadableFile(path);
  pcl::PolygonMesh mesh;
  // A lower bound of the memory the mesh takes once read, from the header's counts where the
  // format has them, else from the file size (text formats spend a few bytes per value).
  const double text_memory = static_cast<double>(fileBytes(path)) / 4.0;
  if (extension == ".ply") {
    const PlyFormat format = readPlyFormat(path);
    requireMemory(path + ": reading it", format.memory_bytes);
    // Binary x, y, z files (ours, and most scans without colour) through the direct reader:
    // the same mesh, 1.4x faster at 1M faces (grabcut3d_bench ply-load); anything with
    // more vertex properties (colours, normals) keeps PCL's reader, which carries them over.
    if (format.binary && format.xyz_only) {
      mesh = readBinaryPly(path);
    } else {
      pcl::PLYReader reader;
      if (reader.read(path, mesh) < 0) throw Error(path + ": not a readable PLY mesh");
    }
  } else if (extension == ".off") {
    requireMemory(path + ": reading it", text_memory);
    mesh = readOff(path);
  } else {
    if (extension == ".vtk")
      requireMemory(path + ": reading it", checkLegacyVtkHeaderAgainstSize(path));
    if (extension == ".stl") requireMemory(path + ": reading it", checkStlAgainstSize(path));
    if (extension == ".obj" || extension == ".vtp")
      requireMemory(path + ": reading it", text_memory);
    vtkSmartPointer<vtkPolyData> polydata;
    if (extension == ".obj") polydata = readWithVtk<vtkOBJReader>(path);
    if (extension == ".stl") polydata = readWithVtk<vtkSTLReader>(path);
    if (extension == ".vtk") polydata = readWithVtk<vtkPolyDataReader>(path);
    if (extension == ".vtp") polydata = readWithVtk<vtkXMLPolyDataReader>(path);
    if (!polydata) throw Error(path + ": holds no polydata");
    pcl::io::vtk2mesh(polydata, mesh);
  }
  if (mesh.polygons.empty())
    throw Error(path + ": has no faces (a mesh with polygons is expected)");
  return mesh;
}

void saveMeshPLY(const std::string& path, const pcl::PolygonMesh& mesh) {
  writeFileAtomically(path, [&](const std::string& temporary) {
    if (mesh.cloud.width * mesh.cloud.height == 0 && mesh.polygons.empty()) {
      // PCL refuses an empty cloud; an empty object (nothing found) is still a valid PLY.
      std::ofstream out(temporary, std::ios::binary);
      out << "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
             "property float y\nproperty float z\nelement face 0\n"
             "property list uchar int vertex_indices\nend_header\n";
      if (!out) throw Error(path + ": the PLY file cannot be written");
      return;
    }
    if (pcl::io::savePLYFileBinary(temporary, mesh) < 0) {
      throw Error(path + ": the PLY file cannot be written");
    }
  });
}

namespace {
template <typename T>
void writeLabelLines(const std::string& path, const std::vector<T>& labels) {
  std::string text;
  text.reserve(labels.size() * 2);
  for (T label : labels) {
    text += std::to_string(static_cast<long long>(label));
    text += '\n';
  }
  writeTextFileAtomically(path, text);
}
}  // namespace

void writeLabels(const std::string& path, const std::vector<std::uint8_t>& labels) {
  writeLabelLines(path, labels);
}

void writeLabels(const std::string& path, const std::vector<std::int32_t>& labels) {
  writeLabelLines(path, labels);
}

std::vector<std::int32_t> readLabels(const std::string& path, std::int64_t expected_count) {
  requireReadableFile(path);
  std::ifstream in(path);
  std::vector<std::int32_t> labels;
  std::string line;
  std::int64_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream fields(line);
    long long value;
    std::string rest;
    if (!(fields >> value) || (fields >> rest) ||
        value < std::numeric_limits<std::int32_t>::min() ||
        value > std::numeric_limits<std::int32_t>::max()) {
      throw Error(path + ":" + std::to_string(number) + ": expected one integer label, got '" +
                  line + "'");
    }
    labels.push_back(static_cast<std::int32_t>(value));
  }
  if (expected_count >= 0 && static_cast<std::int64_t>(labels.size()) != expected_count) {
    throw Error(path + ": has " + std::to_string(labels.size()) + " labels, expected " +
                std::to_string(expected_count) + " (one per face)");
  }
  return labels;
}

}  // namespace grabcut3d
