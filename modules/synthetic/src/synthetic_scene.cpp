#include "grabcut3d/synthetic/synthetic_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <unordered_map>

#include <Eigen/Geometry>

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

// Support and object dimensions (metres).
constexpr double kSlabThickness = 0.03;
constexpr double kWallThickness = 0.03;
constexpr double kWallAboveObjects = 0.05;
constexpr double kObjectSink = 0.005;  // boxes, cylinders, cups start this far inside the slab
constexpr double kCupWall = 0.006;
constexpr double kCupBottom = 0.008;
constexpr double kTableSideMargin = 0.15;
constexpr double kTableFrontMargin = 0.18;
constexpr double kWallGap = 0.10;
constexpr double kMinTableWidth = 0.6;
constexpr double kMinTableDepth = 0.45;

// Marching cubes: values are clamped to +-kBand voxels away from the objects (this changes
// no crossing of a 1-Lipschitz field) and kept kEpsilon voxels away from zero, so that no
// vertex lands on a grid point (no coincident vertices, no zero-area triangles).
constexpr double kBand = 2.0;
constexpr double kEpsilon = 0.01;
constexpr std::int64_t kMaxTileVoxels = 8 * 1024 * 1024;

// Resolution calibration.
constexpr double kFacesPerArea = 2.4;  // faces ~ kFacesPerArea * area / voxel^2, first guess
constexpr std::int64_t kProbeFaces = 150000;

// Camera.
constexpr double kImageFraction = 1.0 / 3.0;  // object diameter / image height
constexpr double kPlacementExtraMargin = 0.05;
constexpr double kMinVisibleFraction = 0.6;  // of the camera-facing surface, not hidden
constexpr std::size_t kSightSamples = 256;

//---------------------------------------------------------------------------------------------
// Random numbers from the raw mt19937 stream (its output is fixed by the standard, unlike that
// of the <random> distributions), so scenes do not depend on the standard library's
// distribution algorithms.
class Random {
 public:
  explicit Random(std::uint32_t seed) : engine_(seed) {}
  double uniform() { return (static_cast<double>(engine_()) + 0.5) / 4294967296.0; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int index(int n) { return std::min(n - 1, static_cast<int>(uniform() * n)); }
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double radius = std::sqrt(-2.0 * std::log(uniform()));
    const double angle = 2.0 * kPi * uniform();
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  std::mt19937 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

//---------------------------------------------------------------------------------------------
// Signed distance functions (negative inside), all 1-Lipschitz.

double boxSdf(const Eigen::Vector3d& local, const Eigen::Vector3d& half) {
  const Eigen::Vector3d d = local.cwiseAbs() - half;
  return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
}

double alignedBoxSdf(const Eigen::Vector3d& p, const Eigen::AlignedBox3d& box) {
  return boxSdf(p - box.center(), 0.5 * box.sizes());
}

double cylinderSdf(double dx, double dy, double z, double radius, double z0, double z1) {
  const double dr = std::hypot(dx, dy) - radius;
  const double dz = std::abs(z - 0.5 * (z0 + z1)) - 0.5 * (z1 - z0);
  return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
}

enum class Shape { kBox, kCylinder, kSphere, kCup, kCapsule };

const char* shapeName(Shape shape) {
  switch (shape) {
    case Shape::kBox:
      return "box";
    case Shape::kCylinder:
      return "cylinder";
    case Shape::kSphere:
      return "sphere";
    case Shape::kCup:
      return "cup";
    case Shape::kCapsule:
      return "capsule";
  }
  return "?";
}

// One object. The fields set at placement do not depend on the voxel size; the cup's cavity
// does (its wall and bottom are kept at least two voxels thick).
struct Primitive {
  Shape shape = Shape::kBox;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double angle = 0.0;  // about +z (box, capsule)
  double cos_angle = 1.0, sin_angle = 0.0;
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  // box
  double radius = 0.0;                             // cylinder, sphere, cup, capsule
  double z0 = 0.0, z1 = 0.0;                       // cylinder, cup: vertical extent
  double half_length = 0.0;                        // capsule: half of its axis segment
  double inner_radius = 0.0, inner_z0 = 0.0;       // cup cavity (none if radius 0)
  double footprint = 0.0;                          // radius of a circle holding it in xy

  void setCavity(double voxel) {
    if (shape != Shape::kCup) return;
    const double wall = std::max(kCupWall, 2.0 * voxel);
    const double bottom = std::max(kCupBottom, 2.0 * voxel);
    inner_radius = radius - wall > 0.3 * radius ? radius - wall : 0.0;
    inner_z0 = std::min(bottom, z1 - 2.0 * voxel);
  }

  double sdf(const Eigen::Vector3d& p) const {
    const double dx = p.x() - centre.x(), dy = p.y() - centre.y();
    switch (shape) {
      case Shape::kBox: {
        const double c = cos_angle, s = sin_angle;
        return boxSdf({c * dx + s * dy, -s * dx + c * dy, p.z() - centre.z()}, half);
      }
      case Shape::kCylinder:
        return cylinderSdf(dx, dy, p.z(), radius, z0, z1);
      case Shape::kSphere:
        return (p - centre).norm() - radius;
      case Shape::kCup: {
        const double outer = cylinderSdf(dx, dy, p.z(), radius, z0, z1);
        if (inner_radius <= 0.0) return outer;
        // The cavity runs past the rim, so the cup is open at the top.
        const double inner = cylinderSdf(dx, dy, p.z(), inner_radius, inner_z0, z1 + 1.0);
        return std::max(outer, -inner);
      }
      case Shape::kCapsule: {
        const double c = cos_angle, s = sin_angle;
        const double along = std::clamp(c * dx + s * dy, -half_length, half_length);
        const Eigen::Vector3d nearest(centre.x() + along * c, centre.y() + along * s, centre.z());
        return (p - nearest).norm() - radius;
      }
    }
    return std::numeric_limits<double>::infinity();
  }

  // A box holding the solid.
  Eigen::AlignedBox3d bounds() const {
    Eigen::Vector3d extent = Eigen::Vector3d::Zero();
    switch (shape) {
      case Shape::kBox: {
        const double c = std::abs(std::cos(angle)), s = std::abs(std::sin(angle));
        extent = {c * half.x() + s * half.y(), s * half.x() + c * half.y(), half.z()};
        break;
      }
      case Shape::kCylinder:
      case Shape::kCup:
        return Eigen::AlignedBox3d(Eigen::Vector3d(centre.x() - radius, centre.y() - radius, z0),
                                   Eigen::Vector3d(centre.x() + radius, centre.y() + radius, z1));
      case Shape::kSphere:
        extent = Eigen::Vector3d::Constant(radius);
        break;
      case Shape::kCapsule: {
        const double c = std::abs(std::cos(angle)), s = std::abs(std::sin(angle));
        extent = {c * half_length + radius, s * half_length + radius, radius};
        break;
      }
    }
    return Eigen::AlignedBox3d(centre - extent, centre + extent);
  }
};

// The solids at one voxel size.
struct Solids {
  Eigen::AlignedBox3d slab;
  std::optional<Eigen::AlignedBox3d> wall;
  std::vector<Primitive> objects;

  double supportSdf(const Eigen::Vector3d& p) const {
    const double floor = alignedBoxSdf(p, slab);
    return wall ? std::min(floor, alignedBoxSdf(p, *wall)) : floor;
  }
  Eigen::AlignedBox3d bounds() const {
    Eigen::AlignedBox3d all = slab;
    if (wall) all.extend(*wall);
    for (const Primitive& object : objects) all.extend(object.bounds());
    return all;
  }
};

// The scene before a voxel size is chosen.
struct Layout {
  std::vector<Primitive> objects;
  Eigen::AlignedBox2d table;  // xy extent of the slab, wall included
  bool back_wall = false;
  double objects_top = 0.0;

  Solids at(double voxel) const {
    Solids solids;
    const double thickness = std::max(kSlabThickness, 2.5 * voxel);
    solids.slab = Eigen::AlignedBox3d(Eigen::Vector3d(table.min().x(), table.min().y(), -thickness),
                                      Eigen::Vector3d(table.max().x(), table.max().y(), 0.0));
    if (back_wall) {
      const double wall = std::max(kWallThickness, 2.5 * voxel);
      solids.wall = Eigen::AlignedBox3d(
          Eigen::Vector3d(table.min().x(), table.max().y() - wall, -thickness),
          Eigen::Vector3d(table.max().x(), table.max().y(), objects_top + kWallAboveObjects));
    }
    solids.objects = objects;
    for (Primitive& object : solids.objects) object.setCavity(voxel);
    return solids;
  }
};

//---------------------------------------------------------------------------------------------
// Marching cubes over a grid cut into slabs along y.

struct Grid {
  Eigen::Vector3d origin;
  double spacing = 0.0;
  std::array<int, 3> dims{};
};

Grid makeGrid(const Solids& solids, double voxel) {
  const Eigen::AlignedBox3d bounds = solids.bounds();
  const double margin = (kBand + 1.0) * voxel;
  Grid grid;
  grid.spacing = voxel;
  grid.origin = bounds.min() - Eigen::Vector3d::Constant(margin);
  const Eigen::Vector3d size = bounds.sizes() + Eigen::Vector3d::Constant(2.0 * margin);
  for (int a = 0; a < 3; ++a) {
    const double cells = std::ceil(size[a] / voxel);
    if (cells > 1.0e5) throw Error("synthetic scene: voxel grid too large");
    grid.dims[a] = static_cast<int>(cells) + 1;
  }
  return grid;
}

// The field on grid points [0, nx) x [j0, j1] x [0, nz), x fastest, as vtkImageData stores it.
void sampleField(const Solids& solids, const Grid& grid, int j0, int j1, float* values) {
  const int nx = grid.dims[0], nz = grid.dims[2];
  const int rows = j1 - j0 + 1;
  const double h = grid.spacing, band = kBand * h;
  const Eigen::Vector3d slab_centre = solids.slab.center(), slab_half = 0.5 * solids.slab.sizes();
  Eigen::Vector3d wall_centre = Eigen::Vector3d::Zero(), wall_half = Eigen::Vector3d::Zero();
  if (solids.wall) {
    wall_centre = solids.wall->center();
    wall_half = 0.5 * solids.wall->sizes();
  }
  auto index = [&](int i, int j, int k) {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(nx) *
               (static_cast<std::size_t>(j - j0) + static_cast<std::size_t>(rows) * k);
  };
  // Support: two axis-aligned boxes, with the y and z parts of their distance hoisted. A row
  // whose y-z offset from both boxes exceeds the band is clamped whole (most rows: the air).
  for (int k = 0; k < nz; ++k) {
    const double z = grid.origin.z() + k * h;
    for (int j = j0; j <= j1; ++j) {
      const double y = grid.origin.y() + j * h;
      float* row = values + index(0, j, k);
      const double sy = std::abs(y - slab_centre.y()) - slab_half.y();
      const double sz = std::abs(z - slab_centre.z()) - slab_half.z();
      const double slab_yz = std::pow(std::max(sy, 0.0), 2) + std::pow(std::max(sz, 0.0), 2);
      double wy = 0.0, wz = 0.0, wall_yz = std::numeric_limits<double>::infinity();
      if (solids.wall) {
        wy = std::abs(y - wall_centre.y()) - wall_half.y();
        wz = std::abs(z - wall_centre.z()) - wall_half.z();
        wall_yz = std::pow(std::max(wy, 0.0), 2) + std::pow(std::max(wz, 0.0), 2);
      }
      if (slab_yz >= band * band && wall_yz >= band * band) {
        std::fill(row, row + nx, static_cast<float>(band));
        continue;
      }
      for (int i = 0; i < nx; ++i) {
        const double x = grid.origin.x() + i * h;
        const double sx = std::abs(x - slab_centre.x()) - slab_half.x();
        double d = std::sqrt(std::pow(std::max(sx, 0.0), 2) + slab_yz) +
                   std::min(std::max({sx, sy, sz}), 0.0);
        if (solids.wall) {
          const double wx = std::abs(x - wall_centre.x()) - wall_half.x();
          d = std::min(d, std::sqrt(std::pow(std::max(wx, 0.0), 2) + wall_yz) +
                              std::min(std::max({wx, wy, wz}), 0.0));
        }
        row[i] = static_cast<float>(std::clamp(d, -band, band));
      }
    }
  }
  // Objects: only inside their bounds grown by the band (beyond it their distance exceeds the
  // band, so the minimum with the clamped support is unchanged).
  for (const Primitive& object : solids.objects) {
    const Eigen::AlignedBox3d b = object.bounds();
    std::array<int, 3> lo{}, hi{};
    for (int a = 0; a < 3; ++a) {
      lo[a] = static_cast<int>(std::floor((b.min()[a] - band - grid.origin[a]) / h));
      hi[a] = static_cast<int>(std::ceil((b.max()[a] + band - grid.origin[a]) / h));
      lo[a] = std::max(lo[a], 0);
      hi[a] = std::min(hi[a], grid.dims[a] - 1);
    }
    lo[1] = std::max(lo[1], j0);
    hi[1] = std::min(hi[1], j1);
    for (int k = lo[2]; k <= hi[2]; ++k) {
      for (int j = lo[1]; j <= hi[1]; ++j) {
        float* row = values + index(0, j, k);
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const Eigen::Vector3d p = grid.origin + h * Eigen::Vector3d(i, j, k);
          row[i] = std::min(row[i], static_cast<float>(object.sdf(p)));
        }
      }
    }
  }
  const float epsilon = static_cast<float>(kEpsilon * h);
  const std::size_t count = static_cast<std::size_t>(nx) * rows * nz;
  for (std::size_t n = 0; n < count; ++n) {
    if (std::abs(values[n]) < epsilon) values[n] = values[n] < 0.0f ? -epsilon : epsilon;
  }
}

// Room for `more` elements, growing geometrically (an exact reserve per slab would copy the
// whole mesh once per slab).
template <class Vector>
void reserveGeometric(Vector& vector, std::int64_t more) {
  const std::size_t needed = vector.size() + static_cast<std::size_t>(more);
  if (needed > vector.capacity()) vector.reserve(std::max(needed, vector.capacity() * 3 / 2));
}

std::uint64_t planeKey(float x, float z) {
  std::uint32_t bx = 0, bz = 0;
  std::memcpy(&bx, &x, sizeof bx);
  std::memcpy(&bz, &z, sizeof bz);
  return (static_cast<std::uint64_t>(bx) << 32) | bz;
}

// Runs vtkFlyingEdges3D slab by slab. With a mesh, appends the triangles, welding the vertices
// on the planes two slabs share (both slabs compute them from the same samples with the same
// arithmetic, so they are bitwise equal); without one, only counts triangles.
std::int64_t extractSurface(const Solids& solids, double voxel, MeshArrays* mesh) {
  const Grid grid = makeGrid(solids, voxel);
  const int nx = grid.dims[0], ny = grid.dims[1], nz = grid.dims[2];
  const std::int64_t plane = static_cast<std::int64_t>(nx) * nz;
  const int rows_per_tile = static_cast<int>(std::max<std::int64_t>(1, kMaxTileVoxels / plane - 1));
  // One field buffer for every slab (allocating each afresh costs more in page faults than
  // sampling the field).
  const std::unique_ptr<float[]> field(
      new float[static_cast<std::size_t>(plane) * std::min(ny, rows_per_tile + 1)]);
  std::int64_t triangles = 0;
  std::unordered_map<std::uint64_t, std::int32_t> shared_below, shared_above;
  std::vector<std::int32_t> global;
  for (int j0 = 0; j0 < ny - 1;) {
    const int j1 = std::min(ny - 1, j0 + rows_per_tile);
    vtkSmartPointer<vtkPolyData> surface;
    {
      const vtkIdType count = static_cast<vtkIdType>(plane) * (j1 - j0 + 1);
      sampleField(solids, grid, j0, j1, field.get());
      vtkNew<vtkFloatArray> scalars;
      scalars->SetArray(field.get(), count, /*save=*/1);  // VTK reads, never frees, the buffer
      vtkNew<vtkImageData> image;
      image->SetExtent(0, nx - 1, j0, j1, 0, nz - 1);
      image->SetOrigin(grid.origin.data());
      image->SetSpacing(voxel, voxel, voxel);
      image->GetPointData()->SetScalars(scalars);
      vtkNew<vtkFlyingEdges3D> contour;
      contour->SetInputData(image);
      contour->SetValue(0, 0.0);
      contour->ComputeNormalsOff();
      contour->ComputeGradientsOff();
      contour->ComputeScalarsOff();
      contour->InterpolateAttributesOff();
      contour->Update();
      surface = contour->GetOutput();
    }  // the image and the filter's working arrays are released here
    triangles += surface->GetNumberOfPolys();
    if (mesh && surface->GetNumberOfPolys() > 0) {
      vtkPoints* points = surface->GetPoints();
      const vtkIdType num_points = points->GetNumberOfPoints();
      global.assign(static_cast<std::size_t>(num_points), -1);
      shared_above.clear();
      reserveGeometric(mesh->points, num_points);
      for (vtkIdType p = 0; p < num_points; ++p) {
        double x[3];
        points->GetPoint(p, x);
        const float fx = static_cast<float>(x[0]), fy = static_cast<float>(x[1]),
                    fz = static_cast<float>(x[2]);
        const double row = (fy - grid.origin.y()) / voxel;
        const bool on_lower = j0 > 0 && std::abs(row - j0) < 1e-3;
        const bool on_upper = j1 < ny - 1 && std::abs(row - j1) < 1e-3;
        if (on_lower) {
          const auto found = shared_below.find(planeKey(fx, fz));
          if (found == shared_below.end()) {
            throw Error("synthetic scene: internal error: a vertex on the seam at grid row " +
                        std::to_string(j0) + " has no twin in the previous slab");
          }
          global[p] = found->second;
          continue;
        }
        global[p] = mesh->numPoints();
        mesh->points.emplace_back(fx, fy, fz);
        if (on_upper) shared_above.emplace(planeKey(fx, fz), global[p]);
      }
      reserveGeometric(mesh->face_vertices, 3 * surface->GetNumberOfPolys());
      reserveGeometric(mesh->face_offsets, surface->GetNumberOfPolys());
      auto cells = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
      for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell()) {
        vtkIdType size = 0;
        const vtkIdType* ids = nullptr;
        cells->GetCurrentCell(size, ids);
        if (size != 3) throw Error("synthetic scene: marching cubes produced a non-triangle");
        for (int c = 0; c < 3; ++c) mesh->face_vertices.push_back(global[ids[c]]);
        mesh->face_offsets.push_back(static_cast<std::int64_t>(mesh->face_vertices.size()));
      }
      std::swap(shared_below, shared_above);
    }
    j0 = j1;
  }
  return triangles;
}

// Face centroids come from the core's faceCentroid, the very function the graph builder uses,
// so prompts built from them hold the graph's node positions to the last bit.

//---------------------------------------------------------------------------------------------
// Cameras and boxes.

PinholeCamera lookAt(const Eigen::Vector3d& target, double distance, double azimuth,
                     double elevation) {
  // Azimuth 0 is straight in front (the -y side), positive towards +x.
  const Eigen::Vector3d eye =
      target + distance * Eigen::Vector3d(std::sin(azimuth) * std::cos(elevation),
                                          -std::cos(azimuth) * std::cos(elevation),
                                          std::sin(elevation));
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  PinholeCamera camera;  // 640 x 480, fx = fy = 525, cx = 319.5, cy = 239.5
  Eigen::Matrix3d rotation;
  rotation.row(0) = right.transpose();
  rotation.row(1) = down.transpose();
  rotation.row(2) = forward.transpose();
  camera.world_to_camera.setIdentity();
  camera.world_to_camera.topLeftCorner<3, 3>() = rotation;
  camera.world_to_camera.topRightCorner<3, 1>() = -rotation * eye;
  return camera;
}

PixelRect boundingRect(const PinholeCamera& camera, const std::vector<Eigen::Vector3d>& points) {
  PixelRect rect{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                 -std::numeric_limits<double>::infinity(),
                 -std::numeric_limits<double>::infinity()};
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector2d pixel = camera.project(camera.toCamera(p));
    rect.u_min = std::min(rect.u_min, pixel.x());
    rect.u_max = std::max(rect.u_max, pixel.x());
    rect.v_min = std::min(rect.v_min, pixel.y());
    rect.v_max = std::max(rect.v_max, pixel.y());
  }
  return rect;
}

PixelRect enlarge(const PixelRect& rect, double margin) {
  const double du = margin * (rect.u_max - rect.u_min), dv = margin * (rect.v_max - rect.v_min);
  return {rect.u_min - du, rect.v_min - dv, rect.u_max + du, rect.v_max + dv};
}

bool holdsAll(const BoxPrompt& box, const std::vector<Eigen::Vector3d>& points) {
  for (const Eigen::Vector3d& p : points) {
    if (!box.contains(p)) return false;
  }
  return true;
}

// The views tried for an object, in order: its own azimuth, then steps of 15 degrees to
// either side, staying on the front side (at most 75 degrees from straight ahead).
std::vector<double> candidateAzimuths(double base) {
  std::vector<double> azimuths{base};
  for (int step = 1; step <= 10; ++step) {
    for (double azimuth : {base + step * 15.0 * kDegree, base - step * 15.0 * kDegree}) {
      if (std::abs(azimuth) <= 75.0 * kDegree) azimuths.push_back(azimuth);
    }
  }
  return azimuths;
}

struct View {
  double elevation = 0.0;
  double base_azimuth = 0.0;
  double distance = 0.0;
};

// Number of other objects lying wholly in object `self`'s loose box seen from `azimuth`.
int objectsSwallowed(const std::vector<std::vector<Eigen::Vector3d>>& points, std::size_t self,
                     const Eigen::Vector3d& centre, const View& view, double azimuth, double margin,
                     BoxPrompt* loose = nullptr, BoxPrompt* tight = nullptr) {
  BoxPrompt box;
  box.camera = lookAt(centre, view.distance, azimuth, view.elevation);
  const PixelRect rect = boundingRect(box.camera, points[self]);
  if (tight) {
    *tight = box;
    tight->rect = rect;
  }
  box.rect = enlarge(rect, margin);
  if (loose) *loose = box;
  int swallowed = 0;
  for (std::size_t other = 0; other < points.size(); ++other) {
    if (other != self && holdsAll(box, points[other])) ++swallowed;
  }
  return swallowed;
}

// Fraction of the object's camera-facing sight samples that no other object hides from
// `eye` (rays are sphere-traced through the occluders whose bounding sphere they cross).
double visibleFraction(const std::vector<Primitive>& objects, std::size_t self,
                       const std::vector<Eigen::Vector3d>& points,
                       const std::vector<Eigen::Vector3d>& normals, const Eigen::Vector3d& eye) {
  int facing = 0, visible = 0;
  for (std::size_t s = 0; s < points.size(); ++s) {
    const Eigen::Vector3d to_eye = eye - points[s];
    if (normals[s].dot(to_eye) <= 0.0) continue;
    ++facing;
    const double length = to_eye.norm();
    const Eigen::Vector3d direction = to_eye / length;
    bool hidden = false;
    for (std::size_t other = 0; other < objects.size() && !hidden; ++other) {
      if (other == self) continue;
      const Primitive& occluder = objects[other];
      const Eigen::AlignedBox3d b = occluder.bounds();
      const Eigen::Vector3d offset = points[s] - b.center();
      const double radius = 0.5 * b.sizes().norm();
      const double along = -offset.dot(direction);
      const double miss2 = offset.squaredNorm() - along * along;
      if (miss2 > radius * radius) continue;
      const double half_chord = std::sqrt(radius * radius - miss2);
      double t = std::max(0.0, along - half_chord);
      const double t_end = std::min(length, along + half_chord);
      while (t < t_end) {
        const double d = occluder.sdf(points[s] + t * direction);
        if (d < 1e-4) {
          hidden = true;
          break;
        }
        t += d;
      }
    }
    if (!hidden) ++visible;
  }
  return facing > 0 ? static_cast<double>(visible) / facing : 0.0;
}

// What an object needs of its view, best first: no other object wholly in the loose box and
// the object mostly unoccluded (2), no other object wholly in the box (1), neither (0).
struct Sight {
  std::vector<Eigen::Vector3d> points;   // all surface samples (world)
  std::vector<Eigen::Vector3d> visible;  // a subset of them, for the occlusion test
  std::vector<Eigen::Vector3d> normals;  // of the subset
};

int viewLevel(const std::vector<std::vector<Eigen::Vector3d>>& points,
              const std::vector<Primitive>& objects, const std::vector<Sight>& sights,
              std::size_t self, const View& view, double azimuth, double margin,
              BoxPrompt* loose = nullptr, BoxPrompt* tight = nullptr) {
  const Eigen::Vector3d& centre = objects[self].centre;
  if (objectsSwallowed(points, self, centre, view, azimuth, margin, loose, tight) > 0) return 0;
  const PinholeCamera camera = lookAt(centre, view.distance, azimuth, view.elevation);
  const double seen =
      visibleFraction(objects, self, sights[self].visible, sights[self].normals, camera.centre());
  return seen >= kMinVisibleFraction ? 2 : 1;
}

//---------------------------------------------------------------------------------------------
// Placement.

// Points on the object's surface above the table: a small grid around it, snapped onto the
// zero set along the gradient. They stand in for the face centroids while placing.
Sight surfaceSamples(const Primitive& object) {
  Primitive solid = object;
  solid.setCavity(0.0);
  auto gradient = [&](const Eigen::Vector3d& p) {
    const double d = solid.sdf(p), step = 1e-6;
    Eigen::Vector3d g;
    for (int a = 0; a < 3; ++a) {
      Eigen::Vector3d q = p;
      q[a] += step;
      g[a] = (solid.sdf(q) - d) / step;
    }
    return g;
  };
  const Eigen::AlignedBox3d b = solid.bounds();
  const double cell = b.sizes().maxCoeff() / 16.0;
  Sight sight;
  const Eigen::Vector3d lo = b.min() - Eigen::Vector3d::Constant(cell);
  const Eigen::Array3i steps = ((b.sizes().array() + 2.0 * cell) / cell).ceil().cast<int>();
  for (int k = 0; k <= steps.z(); ++k) {
    for (int j = 0; j <= steps.y(); ++j) {
      for (int i = 0; i <= steps.x(); ++i) {
        Eigen::Vector3d p = lo + cell * Eigen::Vector3d(i, j, k);
        if (std::abs(solid.sdf(p)) > cell) continue;
        for (int iteration = 0; iteration < 3; ++iteration) {
          const Eigen::Vector3d g = gradient(p);
          if (g.norm() < 1e-9) break;
          p -= solid.sdf(p) * g.normalized();
        }
        if (p.z() >= 0.0 && std::abs(solid.sdf(p)) < 1e-3 * cell) sight.points.push_back(p);
      }
    }
  }
  const std::size_t stride = std::max<std::size_t>(1, sight.points.size() / kSightSamples);
  for (std::size_t n = 0; n < sight.points.size(); n += stride) {
    sight.visible.push_back(sight.points[n]);
    sight.normals.push_back(gradient(sight.points[n]).normalized());
  }
  return sight;
}

Primitive drawObject(Shape shape, Random& random) {
  Primitive object;
  object.shape = shape;
  switch (shape) {
    case Shape::kBox: {
      object.half = {random.uniform(0.025, 0.075), random.uniform(0.025, 0.075),
                     0.5 * random.uniform(0.05, 0.15)};
      object.angle = random.uniform(0.0, 0.5 * kPi);
      object.cos_angle = std::cos(object.angle);
      object.sin_angle = std::sin(object.angle);
      object.centre.z() = object.half.z() - kObjectSink;
      object.footprint = std::hypot(object.half.x(), object.half.y());
      break;
    }
    case Shape::kCylinder:
    case Shape::kCup: {
      const bool cup = shape == Shape::kCup;
      object.radius = cup ? random.uniform(0.035, 0.05) : random.uniform(0.025, 0.05);
      const double height = cup ? random.uniform(0.07, 0.12) : random.uniform(0.06, 0.15);
      object.z0 = -kObjectSink;
      object.z1 = height;
      object.centre.z() = 0.5 * (object.z0 + object.z1);
      object.footprint = object.radius;
      break;
    }
    case Shape::kSphere: {
      object.radius = random.uniform(0.03, 0.06);
      object.centre.z() = object.radius * (1.0 - random.uniform(0.15, 0.25));
      object.footprint = object.radius;
      break;
    }
    case Shape::kCapsule: {
      object.radius = random.uniform(0.025, 0.04);
      object.half_length = 0.5 * random.uniform(0.09, 0.15) - object.radius;
      object.angle = random.uniform(0.0, kPi);
      object.cos_angle = std::cos(object.angle);
      object.sin_angle = std::sin(object.angle);
      object.centre.z() = object.radius * (1.0 - random.uniform(0.15, 0.25));
      object.footprint = object.half_length + object.radius;
      break;
    }
  }
  return object;
}

struct Placement {
  Layout layout;
  std::vector<View> views;
  std::vector<Sight> sights;  // surface samples at the final positions
  std::vector<double> radii;  // about the centre, of the surface above the table
};

double imageDistance(double radius) {
  const PinholeCamera camera;
  return 2.0 * radius * camera.fy / (kImageFraction * camera.height);
}

// The worst, over the objects, of the best level among each object's candidate views.
int sceneLevel(const std::vector<Primitive>& objects, const std::vector<Sight>& sights,
               const std::vector<View>& views, double margin) {
  std::vector<std::vector<Eigen::Vector3d>> points;
  for (const Sight& sight : sights) points.push_back(sight.points);
  int worst = 2;
  for (std::size_t self = 0; self < objects.size() && worst > 0; ++self) {
    int best = 0;
    for (double azimuth : candidateAzimuths(views[self].base_azimuth)) {
      best = std::max(best, viewLevel(points, objects, sights, self, views[self], azimuth, margin));
      if (best == 2) break;
    }
    worst = std::min(worst, best);
  }
  return worst;
}

Placement placeObjects(const SyntheticSceneSpec& spec, Random& random) {
  // Shapes: a shuffle of the five kinds first, so small scenes are varied, then any.
  std::vector<Shape> kinds{Shape::kBox, Shape::kCylinder, Shape::kSphere, Shape::kCup,
                           Shape::kCapsule};
  for (int i = static_cast<int>(kinds.size()) - 1; i > 0; --i) {
    std::swap(kinds[i], kinds[random.index(i + 1)]);
  }
  Placement placement;
  std::vector<Primitive>& objects = placement.layout.objects;
  const double check_margin = spec.box_margin + kPlacementExtraMargin;
  for (int k = 0; k < spec.num_objects; ++k) {
    const Shape shape = k < 5 ? kinds[k] : kinds[random.index(5)];
    Primitive object = drawObject(shape, random);
    View view;
    view.elevation = random.uniform(30.0, 45.0) * kDegree;
    view.base_azimuth = random.uniform(-35.0, 35.0) * kDegree;
    const Sight local = surfaceSamples(object);  // at xy = 0
    double radius = 0.0;
    for (const Eigen::Vector3d& p : local.points) {
      radius = std::max(radius, (p - object.centre).norm());
    }
    view.distance = imageDistance(radius);
    auto sightAt = [&](const Eigen::Vector2d& xy) {
      Sight moved = local;
      for (Eigen::Vector3d& p : moved.points) p.head<2>() += xy;
      for (Eigen::Vector3d& p : moved.visible) p.head<2>() += xy;
      return moved;
    };

    // Candidate positions: beside a placed object, at a gap of 0.2-0.45 of the new object's
    // size, clear of all others. The best view level wins (every object keeps a view that
    // swallows no other object and sees it mostly unoccluded), then compactness (nearest the
    // cluster's centre), among the first few candidates reaching the top level.
    const double size = 2.0 * object.footprint;
    Eigen::Vector2d cluster_centre = Eigen::Vector2d::Zero();
    for (const Primitive& placed : objects) cluster_centre += placed.centre.head<2>();
    if (!objects.empty()) cluster_centre /= static_cast<double>(objects.size());
    std::optional<Eigen::Vector2d> best;
    int best_level = -1;
    double best_spread = std::numeric_limits<double>::infinity();
    int top_level_found = 0;
    for (int attempt = 0; k > 0 && attempt < 300 && top_level_found < 6; ++attempt) {
      const Primitive& parent = objects[random.index(k)];
      const double direction = random.uniform(0.0, 2.0 * kPi);
      const double gap = random.uniform(0.2, 0.45) * size;
      const Eigen::Vector2d xy =
          parent.centre.head<2>() + (parent.footprint + object.footprint + gap) *
                                        Eigen::Vector2d(std::cos(direction), std::sin(direction));
      bool apart = true;
      for (const Primitive& placed : objects) {
        const double clearance =
            (xy - placed.centre.head<2>()).norm() - placed.footprint - object.footprint;
        const double needed = std::max(0.015, 0.2 * std::min(size, 2.0 * placed.footprint));
        if (clearance < needed) apart = false;
      }
      if (!apart) continue;
      std::vector<Primitive> trial = objects;
      trial.push_back(object);
      trial.back().centre.head<2>() = xy;
      std::vector<View> trial_views = placement.views;
      trial_views.push_back(view);
      std::vector<Sight> trial_sights = placement.sights;
      trial_sights.push_back(sightAt(xy));
      const int level = sceneLevel(trial, trial_sights, trial_views, check_margin);
      const double spread = (xy - cluster_centre).norm();
      if (level > best_level || (level == best_level && spread < best_spread)) {
        best_level = level;
        best_spread = spread;
        best = xy;
      }
      if (level == 2) ++top_level_found;
    }
    Eigen::Vector2d chosen = Eigen::Vector2d::Zero();
    if (best) {
      chosen = *best;
    } else if (k > 0) {
      // No clear position found (not seen in practice): beside the whole cluster.
      double right = -std::numeric_limits<double>::infinity();
      for (const Primitive& placed : objects) {
        right = std::max(right, placed.centre.x() + placed.footprint);
      }
      chosen = Eigen::Vector2d(right + 0.3 * size + object.footprint, 0.0);
    }
    object.centre.head<2>() = chosen;
    objects.push_back(object);
    placement.views.push_back(view);
    placement.radii.push_back(radius);
    placement.sights.push_back(sightAt(chosen));
  }

  // Centre the cluster on the origin and build the table around it.
  Eigen::AlignedBox2d cluster;
  for (const Primitive& object : objects) {
    const Eigen::AlignedBox3d b = object.bounds();
    cluster.extend(b.min().head<2>());
    cluster.extend(b.max().head<2>());
  }
  const Eigen::Vector2d shift = -cluster.center();
  double top = 0.0;
  for (Primitive& object : objects) {
    object.centre.head<2>() += shift;
    top = std::max(top, object.bounds().max().z());
  }
  for (Sight& sight : placement.sights) {
    for (Eigen::Vector3d& p : sight.points) p.head<2>() += shift;
    for (Eigen::Vector3d& p : sight.visible) p.head<2>() += shift;
  }
  cluster.translate(shift);
  Layout& layout = placement.layout;
  layout.back_wall = spec.back_wall;
  layout.objects_top = top;
  const double half_width = std::max(0.5 * kMinTableWidth, cluster.max().x() + kTableSideMargin);
  double front = cluster.min().y() - kTableFrontMargin;
  const double back = cluster.max().y() + kWallGap + (spec.back_wall ? kWallThickness : 0.0);
  front = std::min(front, back - kMinTableDepth);
  layout.table =
      Eigen::AlignedBox2d(Eigen::Vector2d(-half_width, front), Eigen::Vector2d(half_width, back));
  return placement;
}

double estimatedArea(const Layout& layout) {
  const Solids solids = layout.at(0.0);
  const Eigen::Vector3d s = solids.slab.sizes();
  double area = 2.0 * (s.x() * s.y() + s.x() * s.z() + s.y() * s.z());
  if (solids.wall) {
    const Eigen::Vector3d w = solids.wall->sizes();
    area += 2.0 * w.x() * w.z() + 2.0 * w.y() * w.z();
  }
  for (const Primitive& object : solids.objects) {
    const Eigen::Vector3d b = object.bounds().sizes();
    area += 0.8 * 2.0 * (b.x() * b.y() + b.x() * b.z() + b.y() * b.z());
  }
  return area;
}

void validate(const SyntheticSceneSpec& spec) {
  auto fail = [](const std::string& field, const std::string& expected, const std::string& got) {
    throw Error("synthetic scene spec: " + field + " must be " + expected + ", got " + got);
  };
  if (spec.target_faces < 4000 || spec.target_faces > 20000000) {
    fail("target_faces", "in [4000, 20000000]", std::to_string(spec.target_faces));
  }
  if (spec.num_objects < 1 || spec.num_objects > 8) {
    fail("num_objects", "in [1, 8]", std::to_string(spec.num_objects));
  }
  if (!(std::isfinite(spec.noise) && spec.noise >= 0.0 && spec.noise <= 2.0)) {
    fail("noise", "finite and in [0, 2] voxels", std::to_string(spec.noise));
  }
  if (!(std::isfinite(spec.box_margin) && spec.box_margin >= 0.0 && spec.box_margin <= 1.0)) {
    fail("box_margin", "finite and in [0, 1]", std::to_string(spec.box_margin));
  }
}

}  // namespace

SyntheticScene generateSyntheticScene(const SyntheticSceneSpec& spec) {
  validate(spec);
  Random random(spec.seed);
  const Placement placement = placeObjects(spec, random);
  const Layout& layout = placement.layout;
  const double target = static_cast<double>(spec.target_faces);

  // Resolution: faces ~ C / voxel^2. Large targets are calibrated on counting-only runs
  // (at ~150k faces, then at a tenth of the target above 3M); small ones by re-running.
  double voxel = std::sqrt(kFacesPerArea * estimatedArea(layout) / target);
  if (spec.target_faces > kProbeFaces) {
    double probe = voxel * std::sqrt(target / kProbeFaces);
    double faces = static_cast<double>(extractSurface(layout.at(probe), probe, nullptr));
    voxel = probe * std::sqrt(faces / target);
    if (spec.target_faces > 20 * kProbeFaces) {
      probe = voxel * std::sqrt(10.0);
      faces = static_cast<double>(extractSurface(layout.at(probe), probe, nullptr));
      voxel = probe * std::sqrt(faces / target);
    }
  }
  SyntheticScene scene;
  for (int run = 0;; ++run) {
    scene.mesh = MeshArrays();
    // Calibrated runs land within a few percent of the target: reserve for it up front.
    const std::size_t expected = static_cast<std::size_t>(1.08 * target);
    scene.mesh.face_vertices.reserve(3 * expected);
    scene.mesh.face_offsets.reserve(expected + 1);
    scene.mesh.points.reserve(expected / 2 + 1024);
    const double faces = static_cast<double>(extractSurface(layout.at(voxel), voxel, &scene.mesh));
    if (spec.target_faces > kProbeFaces || std::abs(faces / target - 1.0) < 0.05 || run == 4) {
      break;
    }
    voxel *= std::sqrt(faces / target);
  }
  scene.voxel_size = voxel;
  const Solids solids = layout.at(voxel);
  MeshArrays& mesh = scene.mesh;
  const std::int32_t num_faces = mesh.numFaces();
  if (num_faces == 0) throw Error("synthetic scene: marching cubes produced no surface");

  // Outward orientation: the enclosed volume must come out positive.
  double volume = 0.0;
  for (std::int32_t f = 0; f < num_faces; ++f) {
    const std::int32_t* v = &mesh.face_vertices[3 * static_cast<std::size_t>(f)];
    const Eigen::Vector3d a = mesh.points[v[0]].cast<double>(),
                          b = mesh.points[v[1]].cast<double>(),
                          c = mesh.points[v[2]].cast<double>();
    volume += a.dot(b.cross(c));
  }
  if (volume < 0.0) {
    for (std::int32_t f = 0; f < num_faces; ++f) {
      std::swap(mesh.face_vertices[3 * static_cast<std::size_t>(f) + 1],
                mesh.face_vertices[3 * static_cast<std::size_t>(f) + 2]);
    }
  }

  // Labels, on the noise-free surface: the solid nearest (by signed distance) to the face
  // centroid wins, ties to the support. Marching cubes cuts a crease with a chamfer about one
  // voxel wide, and the nearest-solid rule would split that chamfer down its middle, between
  // coplanar faces. So a face within kCreaseBand voxels of both an object and the support goes
  // to the one whose surface normal it is closer to (ties to the support): the label boundary
  // then runs along a fold of the chamfer, which is concave like the crease it approximates.
  // Objects farther than a few voxels from a centroid cannot win and are skipped.
  constexpr double kCreaseBand = 1.5;
  std::vector<Eigen::AlignedBox3d> reach;
  for (const Primitive& object : solids.objects) {
    Eigen::AlignedBox3d b = object.bounds();
    const Eigen::Vector3d grow = Eigen::Vector3d::Constant(4.0 * voxel);
    reach.emplace_back(b.min() - grow, b.max() + grow);
  }
  auto gradient = [step = 0.01 * voxel](auto&& sdf, const Eigen::Vector3d& p) {
    Eigen::Vector3d g;
    for (int a = 0; a < 3; ++a) {
      Eigen::Vector3d forward = p, backward = p;
      forward[a] += step;
      backward[a] -= step;
      g[a] = sdf(forward) - sdf(backward);
    }
    return Eigen::Vector3d(g.normalized());
  };
  scene.face_labels.assign(static_cast<std::size_t>(num_faces), 0);
  for (std::int32_t f = 0; f < num_faces; ++f) {
    const Eigen::Vector3d c = faceCentroid(mesh, f);
    const double support = solids.supportSdf(c);
    double nearest = std::numeric_limits<double>::infinity();
    std::size_t winner = 0;
    for (std::size_t k = 0; k < solids.objects.size(); ++k) {
      if (!reach[k].contains(c)) continue;
      const double d = solids.objects[k].sdf(c);
      if (d < nearest) {
        nearest = d;
        winner = k;
      }
    }
    if (!(nearest < std::numeric_limits<double>::infinity())) continue;
    bool object_wins = nearest < support;
    if (support < kCreaseBand * voxel && nearest < kCreaseBand * voxel) {
      const std::int32_t* v = &mesh.face_vertices[3 * static_cast<std::size_t>(f)];
      const Eigen::Vector3d a = mesh.points[v[0]].cast<double>();
      const Eigen::Vector3d normal =
          (mesh.points[v[1]].cast<double>() - a).cross(mesh.points[v[2]].cast<double>() - a);
      const Primitive& object = solids.objects[winner];
      const Eigen::Vector3d towards_object =
          gradient([&](const Eigen::Vector3d& p) { return object.sdf(p); }, c) -
          gradient([&](const Eigen::Vector3d& p) { return solids.supportSdf(p); }, c);
      object_wins = normal.dot(towards_object) > 0.0;
    }
    if (object_wins) scene.face_labels[f] = static_cast<std::int32_t>(winner + 1);
  }

  // Noise along the area-weighted vertex normals.
  if (spec.noise > 0.0) {
    Random noise_random(spec.seed ^ 0x9e3779b9u);
    std::vector<Eigen::Vector3f> normals(mesh.points.size(), Eigen::Vector3f::Zero());
    for (std::int32_t f = 0; f < num_faces; ++f) {
      const std::int32_t* v = &mesh.face_vertices[3 * static_cast<std::size_t>(f)];
      const Eigen::Vector3f n =
          (mesh.points[v[1]] - mesh.points[v[0]]).cross(mesh.points[v[2]] - mesh.points[v[0]]);
      for (int c = 0; c < 3; ++c) normals[v[c]] += n;
    }
    for (std::size_t p = 0; p < mesh.points.size(); ++p) {
      const double offset = spec.noise * voxel * noise_random.normal();
      const float length = normals[p].norm();
      if (length > 0.0f) mesh.points[p] += static_cast<float>(offset) * (normals[p] / length);
    }
  }

  // Prompts, from the final centroids. Each object takes the first of its candidate views
  // whose loose box swallows no other object and which sees the object mostly unoccluded;
  // failing that, the first that swallows no other object; failing that (not seen in
  // practice), its own azimuth.
  const std::size_t num_objects = solids.objects.size();
  std::vector<std::vector<Eigen::Vector3d>> centroids(num_objects);
  for (std::int32_t f = 0; f < num_faces; ++f) {
    const std::int32_t label = scene.face_labels[f];
    if (label > 0) centroids[label - 1].push_back(faceCentroid(mesh, f));
  }
  for (std::size_t k = 0; k < num_objects; ++k) {
    if (centroids[k].empty()) {
      throw Error("synthetic scene: object " + std::to_string(k + 1) +
                  " got no faces (target_faces too small for its size)");
    }
  }
  for (std::size_t k = 0; k < num_objects; ++k) {
    const Primitive& object = solids.objects[k];
    const View& view = placement.views[k];
    SyntheticObject result;
    result.label = static_cast<int>(k + 1);
    result.shape = shapeName(object.shape);
    result.centre = object.centre;
    result.radius = placement.radii[k];
    int best_level = -1;
    for (double azimuth : candidateAzimuths(view.base_azimuth)) {
      BoxPrompt loose, tight;
      const int level = viewLevel(centroids, solids.objects, placement.sights, k, view, azimuth,
                                  spec.box_margin, &loose, &tight);
      if (level > best_level) {
        best_level = level;
        result.loose_box = loose;
        result.tight_box = tight;
      }
      if (level == 2) break;
    }
    scene.objects.push_back(result);
  }
  return scene;
}

}  // namespace grabcut3d
