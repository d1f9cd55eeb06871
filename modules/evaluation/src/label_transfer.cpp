#include "grabcut3d/evaluation/label_transfer.h"

#include <string>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

std::vector<std::uint8_t> vertexMaskFromFaces(const MeshArrays& mesh,
                                              const std::vector<std::uint8_t>& face_mask) {
  if (face_mask.size() != static_cast<std::size_t>(mesh.numFaces()))
    throw Error("vertex mask: " + std::to_string(face_mask.size()) + " face labels for " +
                std::to_string(mesh.numFaces()) + " faces");
  std::vector<std::int32_t> object(mesh.numPoints(), 0), total(mesh.numPoints(), 0);
  for (std::int32_t f = 0; f < mesh.numFaces(); ++f) {
    for (std::int64_t k = mesh.face_offsets[f]; k < mesh.face_offsets[f + 1]; ++k) {
      ++total[mesh.face_vertices[k]];
      object[mesh.face_vertices[k]] += face_mask[f] != 0;
    }
  }
  std::vector<std::uint8_t> mask(mesh.numPoints(), 0);
  for (std::int32_t v = 0; v < mesh.numPoints(); ++v)
    mask[v] = total[v] > 0 && 2 * object[v] >= total[v];
  return mask;
}

std::vector<std::uint8_t> faceMaskFromVertices(const MeshArrays& mesh,
                                               const std::vector<std::uint8_t>& vertex_mask) {
  if (vertex_mask.size() != static_cast<std::size_t>(mesh.numPoints()))
    throw Error("face mask: " + std::to_string(vertex_mask.size()) + " vertex labels for " +
                std::to_string(mesh.numPoints()) + " vertices");
  std::vector<std::uint8_t> mask(mesh.numFaces(), 0);
  for (std::int32_t f = 0; f < mesh.numFaces(); ++f) {
    std::int64_t object = 0;
    for (std::int64_t k = mesh.face_offsets[f]; k < mesh.face_offsets[f + 1]; ++k)
      object += vertex_mask[mesh.face_vertices[k]] != 0;
    mask[f] = 2 * object > mesh.face_offsets[f + 1] - mesh.face_offsets[f];
  }
  return mask;
}

std::vector<std::int32_t> assembleParts(const std::vector<std::vector<std::uint8_t>>& claims,
                                        std::size_t faces, std::int32_t unclaimed) {
  std::vector<std::int64_t> size(claims.size(), 0);
  for (std::size_t p = 0; p < claims.size(); ++p) {
    if (claims[p].size() != faces)
      throw Error("assemble parts: part " + std::to_string(p) + " has " +
                  std::to_string(claims[p].size()) + " face labels for " + std::to_string(faces) +
                  " faces");
    for (std::uint8_t c : claims[p]) size[p] += c != 0;
  }
  std::vector<std::int32_t> labels(faces, unclaimed);
  for (std::size_t f = 0; f < faces; ++f) {
    std::int64_t best = -1;
    for (std::size_t p = 0; p < claims.size(); ++p) {
      if (!claims[p][f] || (best >= 0 && size[p] >= size[best])) continue;
      best = static_cast<std::int64_t>(p);
    }
    if (best >= 0) labels[f] = static_cast<std::int32_t>(best);
  }
  return labels;
}

}  // namespace grabcut3d
