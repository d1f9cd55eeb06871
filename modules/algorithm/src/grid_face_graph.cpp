#include "grabcut3d/algorithm/grid_face_graph.h"

#include <string>

#include "grabcut3d/algorithm/detail/polygon_geometry.h"
#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

namespace {

// The sides of a quad, as slots of the side table; kDiagonal has two slots (its two faces).
enum Side : int { kTop = 0, kBottom = 1, kLeft = 2, kRight = 3, kDiagonal = 4 };
constexpr int kSlots = 6;

// Per triangle kind: its three sides, in the order of its corners' edges.
constexpr Side kSidesOf[4][3] = {
    {kDiagonal, kRight, kTop},     // (i, dr, r)
    {kLeft, kBottom, kDiagonal},   // (i, d, dr)
    {kLeft, kDiagonal, kTop},      // (i, d, r)
    {kDiagonal, kBottom, kRight},  // (r, d, dr)
};

}  // namespace

std::int32_t GridMesh::corner(std::int32_t f, int k) const {
  const std::int32_t i = face_quad[f], r = i + 1, d = i + width, dr = d + 1;
  switch (face_kind[f]) {
    case GridTriangle::kRightCutUpper:
      return k == 0 ? i : k == 1 ? dr : r;
    case GridTriangle::kRightCutLower:
      return k == 0 ? i : k == 1 ? d : dr;
    case GridTriangle::kLeftCutUpper:
      return k == 0 ? i : k == 1 ? d : r;
    case GridTriangle::kLeftCutLower:
      return k == 0 ? r : k == 1 ? d : dr;
  }
  return i;
}

MeshArrays toMeshArrays(const GridMesh& grid) {
  MeshArrays mesh;
  mesh.points = grid.points;
  mesh.face_vertices.reserve(3 * grid.face_quad.size());
  mesh.face_offsets.reserve(grid.face_quad.size() + 1);
  for (std::int32_t f = 0; f < grid.numFaces(); ++f)
    mesh.addFace({grid.corner(f, 0), grid.corner(f, 1), grid.corner(f, 2)});
  return mesh;
}

void GridFaceGraphBuilder::build(const GridMesh& grid, SurfaceGraph& graph) {
  const std::int32_t width = grid.width, height = grid.height;
  if (width < 2 || height < 2 ||
      grid.points.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw Error("grid face graph: " + std::to_string(grid.points.size()) + " points for a " +
                std::to_string(width) + " x " + std::to_string(height) + " grid");
  if (grid.face_kind.size() != grid.face_quad.size())
    throw Error("grid face graph: " + std::to_string(grid.face_kind.size()) + " face kinds for " +
                std::to_string(grid.face_quad.size()) + " faces");
  const std::int32_t num_faces = grid.numFaces();
  const std::size_t table_size = static_cast<std::size_t>(width) * height * kSlots;
  if (side_owner_.size() < table_size) side_owner_.assign(table_size, -1);

  graph.positions.resize(static_cast<std::size_t>(num_faces));
  graph.normals.resize(static_cast<std::size_t>(num_faces));
  graph.areas.resize(static_cast<std::size_t>(num_faces));
  graph.colours.clear();
  // The table is left all -1 by every build, also one that throws half-way.
  auto clear_table = [&](std::int32_t faces_claimed) {
    for (std::int32_t f = 0; f < faces_claimed; ++f) {
      std::int32_t* slots = side_owner_.data() + std::size_t(grid.face_quad[f]) * kSlots;
      for (int s = 0; s < kSlots; ++s) slots[s] = -1;
    }
  };
  for (std::int32_t f = 0; f < num_faces; ++f) {
    const std::int32_t quad = grid.face_quad[f];
    const int kind = static_cast<int>(grid.face_kind[f]);
    if (quad < 0 || quad % width == width - 1 || quad / width >= height - 1 || kind < 0 ||
        kind > 3) {
      clear_table(f);
      throw Error("grid face graph: face " + std::to_string(f) + " (quad " + std::to_string(quad) +
                  ", kind " + std::to_string(kind) + ") is outside the " + std::to_string(width) +
                  " x " + std::to_string(height) + " grid");
    }
    detail::polygonGeometry(
        3,
        [&](std::int64_t k) -> Eigen::Vector3d {
          return grid.points[grid.corner(f, int(k))].cast<double>();
        },
        graph.positions[f], graph.normals[f], graph.areas[f]);
    std::int32_t* slots = side_owner_.data() + std::size_t(quad) * kSlots;
    for (Side side : kSidesOf[kind]) {
      int slot = side;
      if (side == kDiagonal && slots[kDiagonal] >= 0) slot = kDiagonal + 1;
      if (slots[slot] >= 0) {
        clear_table(f + 1);
        throw Error("grid face graph: faces " + std::to_string(slots[slot]) + " and " +
                    std::to_string(f) + " claim the same side of quad " + std::to_string(quad));
      }
      slots[slot] = f;
    }
  }

  // The face across side `side` of face f's quad, -1 when none.
  auto across = [&](std::int32_t f, Side side) -> std::int32_t {
    const std::int32_t quad = grid.face_quad[f];
    const std::int32_t x = quad % width, y = quad / width;
    const std::int32_t* table = side_owner_.data();
    switch (side) {
      case kTop:
        return y > 0 ? table[std::size_t(quad - width) * kSlots + kBottom] : -1;
      case kBottom:
        return y + 2 < height ? table[std::size_t(quad + width) * kSlots + kTop] : -1;
      case kLeft:
        return x > 0 ? table[std::size_t(quad - 1) * kSlots + kRight] : -1;
      case kRight:
        return x + 2 < width ? table[std::size_t(quad + 1) * kSlots + kLeft] : -1;
      case kDiagonal: {
        const std::int32_t* slots = table + std::size_t(quad) * kSlots;
        return slots[kDiagonal] == f ? slots[kDiagonal + 1] : slots[kDiagonal];
      }
    }
    return -1;
  };
  // The two grid pixels of a side of the quad with upper-left pixel i, for the kind of face
  // (the diagonal depends on the cut).
  auto side_pixels = [&](std::int32_t i, Side side, int kind, std::int32_t& a, std::int32_t& b) {
    const std::int32_t r = i + 1, d = i + width, dr = d + 1;
    switch (side) {
      case kTop:
        a = i, b = r;
        return;
      case kBottom:
        a = d, b = dr;
        return;
      case kLeft:
        a = i, b = d;
        return;
      case kRight:
        a = r, b = dr;
        return;
      case kDiagonal:
        if (kind <= 1)
          a = i, b = dr;
        else
          a = r, b = d;
        return;
    }
  };

  std::vector<std::int64_t>& offsets = graph.offsets;
  offsets.assign(static_cast<std::size_t>(num_faces) + 1, 0);
  for (std::int32_t f = 0; f < num_faces; ++f) {
    std::int64_t degree = 0;
    for (Side side : kSidesOf[static_cast<int>(grid.face_kind[f])]) degree += across(f, side) >= 0;
    offsets[f + 1] = offsets[f] + degree;
  }
  graph.neighbors.resize(static_cast<std::size_t>(offsets.back()));
  graph.geodesic.resize(static_cast<std::size_t>(offsets.back()));
  for (std::int32_t f = 0; f < num_faces; ++f) {
    const int kind = static_cast<int>(grid.face_kind[f]);
    std::int64_t at = offsets[f];
    for (Side side : kSidesOf[kind]) {
      const std::int32_t g = across(f, side);
      if (g < 0) continue;
      std::int32_t a = 0, b = 0;
      side_pixels(grid.face_quad[f], side, kind, a, b);
      // As buildFaceGraph: the midpoint in double, the lower node's half first (both halves
      // and the sum are symmetric in the two faces, so either end computes the same bits).
      const Eigen::Vector3d midpoint =
          0.5 * (grid.points[a].cast<double>() + grid.points[b].cast<double>());
      const std::int32_t low = std::min(f, g), high = std::max(f, g);
      graph.neighbors[at] = g;
      graph.geodesic[at++] =
          (graph.positions[low] - midpoint).norm() + (midpoint - graph.positions[high]).norm();
    }
    // At most three links: sorted by neighbour in place.
    for (std::int64_t k = offsets[f] + 1; k < at; ++k) {
      for (std::int64_t j = k; j > offsets[f] && graph.neighbors[j - 1] > graph.neighbors[j]; --j) {
        std::swap(graph.neighbors[j - 1], graph.neighbors[j]);
        std::swap(graph.geodesic[j - 1], graph.geodesic[j]);
      }
    }
  }
  clear_table(num_faces);
}

}  // namespace grabcut3d
