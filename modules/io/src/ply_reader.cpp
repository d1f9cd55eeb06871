#include "grabcut3d/io/ply_reader.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::size_t sizeOf(PlyType type) {
  switch (type) {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
  }
  return 0;
}

bool parseType(const std::string& name, PlyType& type) {
  static const std::pair<const char*, PlyType> kNames[] = {
      {"char", PlyType::Int8},      {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},    {"short", PlyType::Int16},     {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16},  {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
      {"int32", PlyType::Int32},    {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32},  {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const auto& [text, value] : kNames) {
    if (name == text) {
      type = value;
      return true;
    }
  }
  return false;
}

struct Property {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;  // lists only
  PlyType type = PlyType::Float32;      // the scalar, or a list's items
};

struct Element {
  std::string name;
  std::int64_t count = 0;
  std::vector<Property> properties;
};

struct Header {
  std::string format;
  std::vector<Element> elements;
  std::size_t bytes = 0;  // the header's length, end_header line included
};

Header parseHeader(const std::string& path, std::istream& in) {
  Header header;
  std::string line;
  if (!std::getline(in, line) || (line != "ply" && line != "ply\r"))
    throw Error(path + ": not a PLY file (no 'ply' line)");
  header.bytes = line.size() + 1;
  bool ended = false;
  while (!ended && std::getline(in, line)) {
    header.bytes += line.size() + 1;
    if (header.bytes > (1u << 20))
      throw Error(path + ": PLY header longer than 1 MiB without an end_header line");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      words >> header.format;
    } else if (keyword == "element") {
      Element element;
      std::string count;
      words >> element.name >> count;
      // Digits only: a stream read takes "7E7" as 7 and "1e999" as the largest double (whose
      // conversion to an integer is undefined; found by fuzz_ply).
      const bool digits = !count.empty() && count.size() <= 18 &&
                          count.find_first_not_of("0123456789") == std::string::npos;
      if (count.empty())
        throw Error(path + ": PLY header: element '" + element.name + "' has no count");
      if (!digits)
        throw Error(path + ": PLY header: element '" + element.name + "' has the count '" + count +
                    "', expected a whole number below 10^18");
      element.count = std::stoll(count);
      header.elements.push_back(element);
    } else if (keyword == "property") {
      if (header.elements.empty())
        throw Error(path + ": PLY header: a property before any element");
      Property property;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> property.name;
        property.is_list = true;
        if (!parseType(count_type, property.count_type) || !parseType(item_type, property.type))
          throw Error(path + ": PLY header: list property '" + property.name +
                      "' has an unknown type");
      } else {
        words >> property.name;
        if (!parseType(type, property.type))
          throw Error(path + ": PLY header: property '" + property.name + "' has unknown type '" +
                      type + "'");
      }
      header.elements.back().properties.push_back(property);
    } else if (keyword == "end_header") {
      ended = true;
    }
  }
  if (!ended) throw Error(path + ": PLY header has no end_header");
  return header;
}

// The header's counts against the file size, before anything is sized by them: a header
// claiming two billion faces in a few bytes must fail with a message, not exhaust the memory.
// A binary item takes at least its scalars and its lists' counts; an ascii one a character and
// a separator per property (the last value may end the file without its separator).
void checkCountsAgainstSize(const std::string& path, const Header& header, double file_bytes) {
  const bool ascii = header.format == "ascii";
  double needed = static_cast<double>(header.bytes) - (ascii ? 1 : 0);
  std::string declared;
  for (const Element& element : header.elements) {
    double item_bytes = 0;
    for (const Property& property : element.properties)
      item_bytes +=
          ascii
              ? 2.0
              : static_cast<double>(sizeOf(property.is_list ? property.count_type : property.type));
    needed += item_bytes * static_cast<double>(element.count);
    declared += (declared.empty() ? "" : ", ") + std::to_string(element.count) + " " + element.name;
  }
  if (needed > file_bytes) {
    // Printed from the double: a byte count beyond long long (a header of many properties with
    // counts near 10^18) would make its conversion undefined.
    std::ostringstream text;
    text << std::fixed << std::setprecision(0) << path << ": the PLY header declares " << declared
         << ", which need at least " << needed << " bytes, but the file has " << file_bytes
         << " (truncated, or the header lies about its counts)";
    throw Error(text.str());
  }
}

double fileSize(std::istream& in) {
  in.clear();
  in.seekg(0, std::ios::end);
  return static_cast<double>(in.tellg());
}

// Reads the body through a reused buffer of 1 MiB, values in the file's byte order: a buffer of
// the whole file would be as much memory again to touch. `element` and `item` name what was
// being read, for the truncation message.
class Cursor {
 public:
  // `body_bytes`: what the file holds after the header.
  Cursor(const std::string& path, std::istream& in, bool swap, double body_bytes)
      : path_(path), in_(in), buffer_(1 << 20), swap_(swap), unread_bytes_(body_bytes) {}

  void need(std::size_t bytes, const Element& element, std::int64_t item) {
    if (end_ - begin_ >= bytes) return;
    // Before the buffer grows for it: a list of a billion items is no reason to allocate its
    // bytes when the file ends first (found by fuzz_ply: a float count of 8.7e8).
    if (static_cast<double>(bytes) > static_cast<double>(end_ - begin_) + unread_bytes_)
      truncated(element, item);
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
    if (buffer_.size() < bytes) buffer_.resize(bytes);
    in_.read(reinterpret_cast<char*>(buffer_.data() + end_),
             static_cast<std::streamsize>(buffer_.size() - end_));
    end_ += static_cast<std::size_t>(in_.gcount());
    unread_bytes_ -= static_cast<double>(in_.gcount());
    if (end_ < bytes) truncated(element, item);
  }
  const unsigned char* take(std::size_t bytes) {
    const unsigned char* at = buffer_.data() + begin_;
    begin_ += bytes;
    return at;
  }
  template <typename T>
  T read(const unsigned char* at) const {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, at, sizeof(T));
    if (swap_) {
      for (std::size_t k = 0; k < sizeof(T) / 2; ++k) std::swap(bytes[k], bytes[sizeof(T) - 1 - k]);
    }
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }
  // A value of `type` as a double (exact for every PLY integer and float type).
  double number(PlyType type, const unsigned char* at) const {
    switch (type) {
      case PlyType::Int8:
        return read<std::int8_t>(at);
      case PlyType::UInt8:
        return read<std::uint8_t>(at);
      case PlyType::Int16:
        return read<std::int16_t>(at);
      case PlyType::UInt16:
        return read<std::uint16_t>(at);
      case PlyType::Int32:
        return read<std::int32_t>(at);
      case PlyType::UInt32:
        return read<std::uint32_t>(at);
      case PlyType::Float32:
        return read<float>(at);
      case PlyType::Float64:
        return read<double>(at);
    }
    return 0;
  }
  // An index of `type` as PCL stores it (an integer cast to uint32).
  std::uint32_t index(PlyType type, const unsigned char* at) const {
    switch (type) {
      case PlyType::Int8:
        return static_cast<std::uint32_t>(read<std::int8_t>(at));
      case PlyType::UInt8:
        return read<std::uint8_t>(at);
      case PlyType::Int16:
        return static_cast<std::uint32_t>(read<std::int16_t>(at));
      case PlyType::UInt16:
        return read<std::uint16_t>(at);
      case PlyType::Int32:
        return static_cast<std::uint32_t>(read<std::int32_t>(at));
      case PlyType::UInt32:
        return read<std::uint32_t>(at);
      case PlyType::Float32:
        return floatIndex(read<float>(at));
      case PlyType::Float64:
        return floatIndex(read<double>(at));
    }
    return 0;
  }
  // A float index outside [0, 2^32) or NaN has no uint32 (its conversion is undefined; found by
  // fuzz_ply): it becomes the largest index, which the mesh checks then name as out of range.
  static std::uint32_t floatIndex(double value) {
    if (!(value >= 0.0 && value < 4294967296.0)) return 0xffffffffu;
    return static_cast<std::uint32_t>(value);
  }
  // A list's count, checked to be a whole number in [0, 2^32) (a float count type may hold
  // anything: range first, since converting a double beyond int64 is undefined; found by
  // fuzz_ply with 3e32).
  std::size_t listCount(const Property& property, const Element& element, std::int64_t item) {
    need(sizeOf(property.count_type), element, item);
    const double count = number(property.count_type, take(sizeOf(property.count_type)));
    if (!(count >= 0 && count < 4294967296.0) || count != std::floor(count)) {
      throw Error(path_ + ": PLY " + element.name + " " + std::to_string(item) + ": list '" +
                  property.name + "' has the count " + std::to_string(count));
    }
    return static_cast<std::size_t>(count);
  }
  // Reads past one property of one item.
  void skip(const Property& property, const Element& element, std::int64_t item) {
    std::size_t bytes = sizeOf(property.type);
    if (property.is_list) bytes *= listCount(property, element, item);
    need(bytes, element, item);
    take(bytes);
  }

 private:
  const std::string& path_;
  std::istream& in_;
  std::vector<unsigned char> buffer_;
  std::size_t begin_ = 0, end_ = 0;  // the unread bytes of buffer_
  [[noreturn]] void truncated(const Element& element, std::int64_t item) const {
    throw Error(path_ + ": truncated PLY: the " + element.name + " element ends after " +
                std::to_string(item) + " of its " + std::to_string(element.count) + " items");
  }

  bool swap_;
  double unread_bytes_;  // of the file, beyond the buffer
};

bool isHostLittleEndian() {
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

}  // namespace

PlyFormat readPlyFormat(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot be read");
  const Header header = parseHeader(path, in);
  checkCountsAgainstSize(path, header, fileSize(in));
  PlyFormat format;
  format.binary = header.format == "binary_little_endian" || header.format == "binary_big_endian";
  for (const Element& element : header.elements) {
    const double count = static_cast<double>(element.count);
    if (element.name == "face") format.memory_bytes += 48.0 * count;
    if (element.name != "vertex") continue;
    format.memory_bytes += 12.0 * count;
    for (const Property& property : element.properties)
      format.vertex_properties.push_back(property.name);
    const auto& p = element.properties;
    format.xyz_only = p.size() == 3 && p[0].name == "x" && p[1].name == "y" && p[2].name == "z" &&
                      !p[0].is_list && !p[1].is_list && !p[2].is_list &&
                      (p[0].type == PlyType::Float32 || p[0].type == PlyType::Float64) &&
                      p[1].type == p[0].type && p[2].type == p[0].type;
  }
  return format;
}

pcl::PolygonMesh readBinaryPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot be read");
  const Header header = parseHeader(path, in);
  const bool little = header.format == "binary_little_endian";
  if (!little && header.format != "binary_big_endian")
    throw Error(path + ": the direct PLY reader needs a binary file, this one is '" +
                header.format + "'");
  const double file_bytes = fileSize(in);
  checkCountsAgainstSize(path, header, file_bytes);
  in.clear();
  in.seekg(static_cast<std::streamoff>(header.bytes));
  Cursor cursor(path, in, little != isHostLittleEndian(), file_bytes - double(header.bytes));

  pcl::PolygonMesh mesh;
  bool have_vertices = false, have_faces = false;
  for (const Element& element : header.elements) {
    if (element.name == "vertex") {
      int axis_property[3] = {-1, -1, -1};
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        for (int axis = 0; axis < 3; ++axis) {
          if (property.name == std::string(1, "xyz"[axis]) && !property.is_list)
            axis_property[axis] = static_cast<int>(p);
        }
      }
      for (int axis = 0; axis < 3; ++axis) {
        if (axis_property[axis] < 0)
          throw Error(path + ": PLY vertex element has no scalar property " +
                      std::string(1, "xyz"[axis]));
      }
      const bool doubles = element.properties[axis_property[0]].type == PlyType::Float64;
      const std::size_t scalar = doubles ? sizeof(double) : sizeof(float);
      pcl::PCLPointCloud2& cloud = mesh.cloud;
      for (int axis = 0; axis < 3; ++axis) {
        pcl::PCLPointField field;
        field.name = std::string(1, "xyz"[axis]);
        field.offset = static_cast<std::uint32_t>(axis * scalar);
        field.datatype = doubles ? pcl::PCLPointField::FLOAT64 : pcl::PCLPointField::FLOAT32;
        field.count = 1;
        cloud.fields.push_back(field);
      }
      cloud.point_step = static_cast<std::uint32_t>(3 * scalar);
      cloud.width = static_cast<std::uint32_t>(element.count);
      cloud.height = 1;
      cloud.row_step = cloud.point_step * cloud.width;
      cloud.is_dense = true;
      cloud.is_bigendian = false;
      cloud.data.resize(static_cast<std::size_t>(element.count) * cloud.point_step);
      unsigned char* out = cloud.data.data();
      for (std::int64_t v = 0; v < element.count; ++v) {
        for (std::size_t p = 0; p < element.properties.size(); ++p) {
          const Property& property = element.properties[p];
          int axis = -1;
          for (int a = 0; a < 3; ++a) axis = static_cast<int>(p) == axis_property[a] ? a : axis;
          if (axis < 0) {
            cursor.skip(property, element, v);
            continue;
          }
          cursor.need(sizeOf(property.type), element, v);
          const double value = cursor.number(property.type, cursor.take(sizeOf(property.type)));
          if (doubles) {
            std::memcpy(out + axis * scalar, &value, sizeof value);
          } else {
            const float single = static_cast<float>(value);
            std::memcpy(out + axis * scalar, &single, sizeof single);
          }
        }
        out += cloud.point_step;
      }
      have_vertices = true;
    } else if (element.name == "face") {
      int list = -1;
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (property.is_list &&
            (property.name == "vertex_indices" || property.name == "vertex_index"))
          list = static_cast<int>(p);
      }
      if (list < 0) throw Error(path + ": PLY face element has no vertex_indices list");
      mesh.polygons.resize(static_cast<std::size_t>(element.count));
      for (std::int64_t f = 0; f < element.count; ++f) {
        for (std::size_t p = 0; p < element.properties.size(); ++p) {
          const Property& property = element.properties[p];
          if (static_cast<int>(p) != list) {
            cursor.skip(property, element, f);
            continue;
          }
          const std::size_t count = cursor.listCount(property, element, f);
          const std::size_t item = sizeOf(property.type);
          cursor.need(count * item, element, f);
          const unsigned char* at = cursor.take(count * item);
          pcl::Indices& vertices = mesh.polygons[f].vertices;
          vertices.resize(count);
          for (std::size_t k = 0; k < count; ++k)
            vertices[k] = static_cast<pcl::index_t>(cursor.index(property.type, at + k * item));
        }
      }
      have_faces = true;
    } else if (!element.properties.empty()) {
      // An element without properties takes no bytes, however many items it claims: no loop
      // over its count (a header claiming 7e10 of them kept an instrumented build busy for
      // minutes; found by fuzz_ply).
      for (std::int64_t item = 0; item < element.count; ++item) {
        for (const Property& property : element.properties) cursor.skip(property, element, item);
      }
    }
  }
  if (!have_vertices) throw Error(path + ": PLY file has no vertex element");
  if (!have_faces) throw Error(path + ": PLY file has no face element");
  return mesh;
}

}  // namespace grabcut3d
